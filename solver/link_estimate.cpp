#include "solver/link_estimate.h"

#include <algorithm>
#include <cmath>
#include <tuple>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <glm/gtc/constants.hpp>

#include "solver/form_factor.h"

namespace thrifty::solver {
namespace {

constexpr float kWiden = 0.1f;   // docs/solver.md S2: widen the sampled range by 10%
constexpr float kInset = 1e-3f;  // fraction of the way from a boundary point to the receiver's centroid

// True if every corner of the box lies on or behind the plane through `p` with normal `n`.
bool box_behind_plane(glm::vec3 lo, glm::vec3 hi, glm::vec3 p, glm::vec3 n) {
  glm::vec3 far(n.x > 0 ? hi.x : lo.x, n.y > 0 ? hi.y : lo.y, n.z > 0 ? hi.z : lo.z);
  return glm::dot(n, far - p) <= 0.0f;
}

// A single-sided surface can exchange light only with what lies in front of it.
bool hidden_behind(const Node& surface, const Node& other) {
  if (surface.kind != NodeKind::surface) return false;
  return box_behind_plane(other.box_lo, other.box_hi, surface.corner[0], surface.normal);
}

// The seven points of the degree-3 rule on a triangle (corners, edge midpoints, centroid) and their weights.
constexpr float kWeight[7] = {1.0f / 20, 1.0f / 20, 1.0f / 20, 2.0f / 15, 2.0f / 15, 2.0f / 15, 9.0f / 20};
constexpr int kMaxQuadratureDepth = 4;     // at most 4^4 pieces of the receiver
constexpr float kQuadratureTolerance = 2e-3f;  // spread of F over a piece, times its share of the receiver

// The form factor from sender q at points of the receiver triangle c (with normal n), integrated over c.
struct ReceiverQuadrature {
  const glm::vec3* q;
  glm::vec3 n;
  glm::vec3 centroid;  ///< of the whole receiver: boundary points are pulled towards it
  float lo = 1.0f, hi = 0.0f;

  // The form factor jumps to 0 exactly on the sender's plane (a shared edge); its limit from inside the
  // receiver is what the quadrature needs, so points on the receiver's boundary are pulled a hair inside.
  float at(glm::vec3 p, bool boundary) {
    if (boundary) p += kInset * (centroid - p);
    float f = point_to_triangle_form_factor(p, n, q[0], q[1], q[2]);
    lo = std::min(lo, f);
    hi = std::max(hi, f);
    return f;
  }

  // Mean F over triangle t, `share` its fraction of the receiver's area; `edge[i]` says whether edge (i, i+1) lies
  // on the receiver's boundary; `known` holds F at its corners and then at its edge midpoints 0.5 (t[i] + t[i+1]).
  // Pieces whose seven values spread widely are split in four: the seven-point rule alone gave two faces 2 mm
  // apart F = 0.69 where the truth is 0.98 (F is about 1 inside and falls to 1/4 at the corners within a few gaps
  // of the edge). A piece's corners and edge midpoints are points of its parent (three of them from the parent's
  // seven, the others midpoints the parent evaluates once for the children that share them), so each split
  // evaluates 13 new points instead of 28 (up to 16 along the receiver's boundary), and the values, and F, are
  // those of evaluating every piece afresh.
  float mean(const glm::vec3 (&t)[3], const bool (&edge)[3], const float (&known)[6], float share, int depth) {
    float f[7];
    std::copy(known, known + 6, f);
    f[6] = at((t[0] + t[1] + t[2]) / 3.0f, false);
    float spread = *std::max_element(f, f + 7) - *std::min_element(f, f + 7);
    if (depth >= kMaxQuadratureDepth || spread * share <= kQuadratureTolerance) {
      float sum = 0.0f;
      for (int i = 0; i < 7; ++i) sum += kWeight[i] * f[i];
      return sum;
    }
    // The midpoint split of hierarchy.cpp: three corner children and the centre one. F at the midpoints of the
    // six half edges of the boundary (h[2 i], h[2 i + 1] on edge i, from t[i]) and of the three inner edges
    // (m[0] m[2], m[0] m[1], m[1] m[2]); 0.5 (a + b) is 0.5 (b + a), so a midpoint shared by two children is
    // the same point either way.
    const glm::vec3 m[3] = {0.5f * (t[0] + t[1]), 0.5f * (t[1] + t[2]), 0.5f * (t[2] + t[0])};
    const glm::vec3 h_at[6] = {t[0], m[0], t[1], m[1], t[2], m[2]}, h_to[6] = {m[0], t[1], m[1], t[2], m[2], t[0]};
    float h[6], inner[3];
    for (int i = 0; i < 6; ++i) h[i] = at(0.5f * (h_at[i] + h_to[i]), edge[i / 2]);
    const glm::vec3 inner_at[3] = {m[0], m[0], m[1]}, inner_to[3] = {m[2], m[1], m[2]};
    for (int i = 0; i < 3; ++i) inner[i] = at(0.5f * (inner_at[i] + inner_to[i]), false);
    const glm::vec3 c0[3] = {t[0], m[0], m[2]}, c1[3] = {m[0], t[1], m[1]}, c2[3] = {m[2], m[1], t[2]},
                    c3[3] = {m[1], m[2], m[0]};
    const bool e0[3] = {edge[0], false, edge[2]}, e1[3] = {edge[0], edge[1], false},
               e2[3] = {false, edge[1], edge[2]}, e3[3] = {false, false, false};
    // The centre child's corners count as inner points (e3), so they are not pulled inside even where a midpoint
    // lies on the receiver's boundary; there its value is evaluated again, unpulled, as the rule always had it.
    float centre[3];
    for (int i = 0; i < 3; ++i) centre[i] = edge[i] ? at(m[i], false) : f[3 + i];
    const float k0[6] = {f[0], f[3], f[5], h[0], inner[0], h[5]}, k1[6] = {f[3], f[1], f[4], h[1], h[2], inner[1]},
                k2[6] = {f[5], f[4], f[2], inner[2], h[3], h[4]},
                k3[6] = {centre[1], centre[2], centre[0], inner[2], inner[0], inner[1]};
    const float s = 0.25f * share;
    float sum = 0.0f;
    for (const auto& [c, e, k] : {std::tuple{&c0, &e0, &k0}, std::tuple{&c1, &e1, &k1}, std::tuple{&c2, &e2, &k2},
                                  std::tuple{&c3, &e3, &k3}})
      sum += mean(*c, *e, *k, s, depth + 1);  // in this order: the sum of the four calls as it always was
    return 0.25f * sum;
  }

  // Mean F over the whole receiver t.
  float integrate(const glm::vec3 (&t)[3]) {
    const bool edge[3] = {true, true, true};
    const glm::vec3 m[3] = {0.5f * (t[0] + t[1]), 0.5f * (t[1] + t[2]), 0.5f * (t[2] + t[0])};
    const glm::vec3 point[6] = {t[0], t[1], t[2], m[0], m[1], m[2]};
    float known[6];
    for (int i = 0; i < 6; ++i) known[i] = at(point[i], true);
    return mean(t, edge, known, 1.0f, 0);
  }
};

// Two facing, parallel triangles closer than this fraction of the smaller one's radius: a back panel 1 mm from
// the wall, two books 2 mm apart.
constexpr float kFacingGap = 0.05f;
constexpr float kParallel = 0.9999f;
constexpr float kContactGap = 1e-4f;  // of the smaller one's size: a gap this small is a contact

// Area of the part of convex polygon `poly` (2D, counter-clockwise) on the left of the directed line a -> b.
int clip_left(const glm::vec2* in, int n, glm::vec2 a, glm::vec2 b, glm::vec2* out) {
  auto side = [a, b](glm::vec2 p) { return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x); };
  int count = 0;
  for (int i = 0; i < n; ++i) {
    glm::vec2 p = in[i], q = in[(i + 1) % n];
    float sp = side(p), sq = side(q);
    if (sp >= 0.0f) out[count++] = p;
    if ((sp >= 0.0f) != (sq >= 0.0f)) out[count++] = p + (sp / (sp - sq)) * (q - p);
  }
  return count;
}

float polygon_area(const glm::vec2* p, int n) {
  float twice = 0.0f;
  for (int i = 0; i < n; ++i) twice += p[i].x * p[(i + 1) % n].y - p[(i + 1) % n].x * p[i].y;
  return 0.5f * std::fabs(twice);
}

// The area-averaged form factor between two facing parallel triangles a gap g apart, g small against both: the
// share of the receiver that the sender covers, seen along the normal. Over a straight sender edge the point form
// factor runs 1/2 (1 + delta / sqrt(delta^2 + g^2)) across it (delta the offset from the edge), odd about 1/2, so
// its integral across the edge is that of a step at the edge: the covered share is exact up to terms in g^2 at
// the corners. Point samples cannot find it: with g = 1 mm they all lie over the sender or all beside it.
bool facing_parallel(const Node& r, const glm::vec3 (&q)[3], LinkEstimate& e) {
  const glm::vec3 n = r.normal;
  glm::vec3 ns = glm::cross(q[1] - q[0], q[2] - q[0]);
  float len = glm::length(ns);
  if (!(len > 0.0f) || glm::dot(n, ns) / len > -kParallel) return false;
  float gap = 0.0f;
  for (const glm::vec3& p : q) gap = std::max(gap, std::fabs(glm::dot(n, p - r.corner[0])));
  const float sender_radius = std::max({glm::length(q[0] - q[1]), glm::length(q[1] - q[2]), glm::length(q[2] - q[0])});
  const float receiver_radius = std::max({glm::length(r.corner[0] - r.corner[1]), glm::length(r.corner[1] - r.corner[2]),
                                          glm::length(r.corner[2] - r.corner[0])});
  const float size = 0.5f * std::min(sender_radius, receiver_radius);
  if (!(gap < kFacingGap * size)) return false;
  // Faces in contact (a box's bottom on the floor) exchange nothing anyone sees: no link.
  if (gap <= kContactGap * size) {
    e = {};
    return true;
  }
  // A frame in the receiver's plane, in which its corners run counter-clockwise.
  const glm::vec3 u = glm::normalize(r.corner[1] - r.corner[0]), v = glm::cross(n, u);
  auto flat = [&](glm::vec3 p) { return glm::vec2(glm::dot(p - r.corner[0], u), glm::dot(p - r.corner[0], v)); };
  glm::vec2 poly[12], next[12], s2[3] = {flat(q[0]), flat(q[1]), flat(q[2])};
  int count = 3;
  for (int i = 0; i < 3; ++i) poly[i] = flat(r.corner[i]);
  // The sender faces the other way, so its projected corners run clockwise: clip on the right of its edges.
  for (int i = 0; i < 3 && count > 0; ++i) {
    count = clip_left(poly, count, s2[(i + 1) % 3], s2[i], next);
    std::copy(next, next + count, poly);
  }
  const float share = count >= 3 ? polygon_area(poly, count) / r.area : 0.0f;
  e.F = std::clamp(share, 0.0f, 1.0f);
  // Where the cover is partial, the point form factor runs from 0 to 1 over the receiver.
  e.Fmin = e.F >= 1.0f - 1e-4f ? (1.0f - kWiden) * e.F : 0.0f;
  e.Fmax = e.F > 0.0f ? 1.0f : 0.0f;
  return true;
}

// Paper 2 / docs/solver.md S2: the analytic point-to-triangle form factor integrated over the receiver.
LinkEstimate surface_to_surface(const Node& r, const Node& s) {
  LinkEstimate e;
  const glm::vec3 q[3] = {s.corner[0], s.corner[1], s.corner[2]};
  if (facing_parallel(r, q, e)) return e;
  ReceiverQuadrature quadrature{q, r.normal, r.centroid};
  const glm::vec3 t[3] = {r.corner[0], r.corner[1], r.corner[2]};
  e.F = std::clamp(quadrature.integrate(t), 0.0f, 1.0f);
  e.Fmin = (1.0f - kWiden) * quadrature.lo;
  e.Fmax = std::min(1.0f, (1.0f + kWiden) * quadrature.hi);
  return e;
}

// Cosine bounds of one end (docs/solver.md S2 [R-m]): th is the angle between the cone axis and the direction
// to the other end, phi the cone half-angle, beta the angular radius of the two spheres.
void cosine_bounds(float th, float phi, float beta, float& cmin, float& cmax) {
  constexpr float kPi = glm::pi<float>();
  cmax = std::cos(std::min(kPi / 2, std::max(0.0f, th - phi - beta)));
  cmin = std::max(0.0f, std::cos(std::min(kPi, th + phi + beta)));
}

// Angle between a node's normal (cone axis) and `dir`.
float cone_angle_to(const Node& node, const NodeExtra& extra, glm::vec3 dir) {
  glm::vec3 axis = node.kind == NodeKind::surface ? node.normal : extra.cone_axis;
  if (node.kind == NodeKind::cluster && extra.cone_angle >= glm::pi<float>()) return 0.0f;  // any direction
  float th = std::acos(std::clamp(glm::dot(axis, dir), -1.0f, 1.0f));
  return th;
}

float cone_phi(const Node& node, const NodeExtra& extra) {
  return node.kind == NodeKind::surface ? 0.0f : extra.cone_angle;
}

// Paper 2 / docs/solver.md S1: isotropic cluster approximation, with the sphere + cone bound for Fmin / Fmax.
LinkEstimate with_cluster(const Node& r, const NodeExtra& er, const Node& s, const NodeExtra& es,
                          const std::array<glm::vec3, 6>* s_facing) {
  LinkEstimate e;
  glm::vec3 d = s.centroid - r.centroid;
  float dist = glm::length(d);
  if (!(dist > 0.0f)) {
    e.Fmax = 1.0f;
    return e;
  }
  glm::vec3 dir = d / dist;
  // Sender: a surface shows A cos+; a cluster the projected area of its members that face the receiver, from its
  // six facing area vectors (facing_area). The isotropic A / 4 is that area's mean over directions for a closed
  // convex object, but a flat box lamp seen from below shows twice it (docs/solver.md S6, "Clusters as senders").
  float sender = s_facing != nullptr ? facing_area(*s_facing, -dir) : 0.25f * s.area;
  if (s.kind == NodeKind::surface) {
    float c = -glm::dot(s.normal, dir);
    sender = s.area * std::max(0.0f, c);
  }
  // Receiver: a surface takes cos+; a cluster averages cos+ over all orientations, 1/4.
  float receiver = 0.25f;
  if (r.kind == NodeKind::surface) {
    float c = glm::dot(r.normal, dir);
    receiver = std::max(0.0f, c);
  }
  e.F = std::min(1.0f, sender * receiver / (glm::pi<float>() * dist * dist));
  float rr = r.radius + s.radius;
  if (dist <= rr) {
    // Overlapping ends: the isotropic estimate means nothing. A cluster receiver pushes what it takes to its
    // members along the direction from the sender's centroid, weighted by 1 / distance^2 to it, which diverges
    // for members beside that centroid; such a link carries nothing until refinement splits it.
    if (r.kind == NodeKind::cluster) e.F = 0.0f;
    e.Fmin = 0.0f;
    e.Fmax = 1.0f;
    return e;
  }
  float beta = std::asin(std::min(1.0f, rr / dist));
  float cmin_r, cmax_r, cmin_s, cmax_s;
  cosine_bounds(cone_angle_to(r, er, dir), cone_phi(r, er), beta, cmin_r, cmax_r);
  cosine_bounds(cone_angle_to(s, es, -dir), cone_phi(s, es), beta, cmin_s, cmax_s);
  float dmin = dist - rr, dmax = dist + rr;
  e.Fmax = std::min(1.0f, s.area * cmax_r * cmax_s / (glm::pi<float>() * dmin * dmin));
  e.Fmin = std::min(e.Fmax, s.area * cmin_r * cmin_s / (glm::pi<float>() * dmax * dmax));
  return e;
}

}  // namespace

LinkEstimate estimate_link(const SolverState& state, NodeId r, NodeId s) {
  const std::vector<Node>& nodes = state.solution.nodes;
  if (r == s) {
    LinkEstimate self;
    self.Fmax = nodes[r].kind == NodeKind::cluster ? 1.0f : 0.0f;  // a flat triangle cannot see itself
    return self;
  }
  const Node& rn = nodes[r];
  const Node& sn = nodes[s];
  if (hidden_behind(rn, sn) || hidden_behind(sn, rn)) return {};
  if (rn.kind == NodeKind::surface && sn.kind == NodeKind::surface) return surface_to_surface(rn, sn);
  const bool built = sn.kind == NodeKind::cluster && s < state.facing.size();
  return with_cluster(rn, state.extra[r], sn, state.extra[s], built ? &state.facing[s] : nullptr);
}

}  // namespace thrifty::solver
