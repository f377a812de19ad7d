#include "solver/link_estimate.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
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
  if (surface.kind != NodeKind::surface || surface.double_sided) return false;
  return box_behind_plane(other.box_lo, other.box_hi, surface.corner[0], surface.normal);
}

// Paper 2 / docs/solver.md S2 [D]: seven analytic point-to-triangle form factors over the receiver.
LinkEstimate surface_to_surface(const Node& r, const Node& s) {
  LinkEstimate e;
  glm::vec3 q[3] = {s.corner[0], s.corner[1], s.corner[2]};
  if (s.double_sided && glm::dot(s.normal, r.centroid - s.centroid) < 0.0f) {
    std::swap(q[1], q[2]);  // the sender's back faces the receiver
    e.sender_back = true;
  }
  const glm::vec3 n = facing_normal(r, s.centroid);
  // The form factor jumps to 0 exactly on the sender's plane (a shared edge); its limit from inside the
  // receiver is what the quadrature needs, so the boundary points are pulled a hair towards the centroid.
  const glm::vec3 c = r.centroid;
  auto inside = [c](glm::vec3 p) { return p + kInset * (c - p); };
  const glm::vec3 points[7] = {inside(r.corner[0]),
                               inside(r.corner[1]),
                               inside(r.corner[2]),
                               inside(0.5f * (r.corner[0] + r.corner[1])),
                               inside(0.5f * (r.corner[1] + r.corner[2])),
                               inside(0.5f * (r.corner[2] + r.corner[0])),
                               c};
  constexpr float kWeight[7] = {1.0f / 20, 1.0f / 20, 1.0f / 20, 2.0f / 15, 2.0f / 15, 2.0f / 15, 9.0f / 20};
  float lo = 1.0f, hi = 0.0f, mean = 0.0f;
  for (int i = 0; i < 7; ++i) {
    float f = point_to_triangle_form_factor(points[i], n, q[0], q[1], q[2]);
    lo = std::min(lo, f);
    hi = std::max(hi, f);
    mean += kWeight[i] * f;
  }
  e.F = std::clamp(mean, 0.0f, 1.0f);
  e.Fmin = (1.0f - kWiden) * lo;
  e.Fmax = std::min(1.0f, (1.0f + kWiden) * hi);
  return e;
}

// Cosine bounds of one end (docs/solver.md S2 [R-m]): th is the angle between the cone axis and the direction
// to the other end, phi the cone half-angle, beta the angular radius of the two spheres.
void cosine_bounds(float th, float phi, float beta, float& cmin, float& cmax) {
  constexpr float kPi = glm::pi<float>();
  cmax = std::cos(std::min(kPi / 2, std::max(0.0f, th - phi - beta)));
  cmin = std::max(0.0f, std::cos(std::min(kPi, th + phi + beta)));
}

// Angle between a node's normal (cone axis) and `dir`; a double-sided surface turns its nearer side to dir.
float cone_angle_to(const Node& node, const NodeExtra& extra, glm::vec3 dir) {
  glm::vec3 axis = node.kind == NodeKind::surface ? node.normal : extra.cone_axis;
  if (node.kind == NodeKind::cluster && extra.cone_angle >= glm::pi<float>()) return 0.0f;  // any direction
  float th = std::acos(std::clamp(glm::dot(axis, dir), -1.0f, 1.0f));
  if (node.kind == NodeKind::surface && node.double_sided) th = std::min(th, glm::pi<float>() - th);
  return th;
}

float cone_phi(const Node& node, const NodeExtra& extra) {
  return node.kind == NodeKind::surface ? 0.0f : extra.cone_angle;
}

// Paper 2 / docs/solver.md S1: isotropic cluster approximation, with the sphere + cone bound for Fmin / Fmax.
LinkEstimate with_cluster(const Node& r, const NodeExtra& er, const Node& s, const NodeExtra& es) {
  LinkEstimate e;
  glm::vec3 d = s.centroid - r.centroid;
  float dist = glm::length(d);
  if (!(dist > 0.0f)) {
    e.Fmax = 1.0f;
    return e;
  }
  glm::vec3 dir = d / dist;
  // Sender: a surface shows A cos+ (|cos| if double-sided); a cluster shows A / 4 on average, or, when its
  // normal cone is narrower than a hemisphere (a flat light), its area vector's projection (exact when every
  // member faces the receiver).
  float sender = 0.25f * s.area;
  if (s.kind == NodeKind::cluster && es.cone_angle < 0.5f * glm::pi<float>())
    sender = es.area_vector * std::max(0.0f, -glm::dot(es.cone_axis, dir));
  if (s.kind == NodeKind::surface) {
    float c = -glm::dot(s.normal, dir);
    if (c < 0.0f && s.double_sided) e.sender_back = true;
    sender = s.area * (s.double_sided ? std::fabs(c) : std::max(0.0f, c));
  }
  // Receiver: a surface takes cos+; a cluster averages cos+ over all orientations, 1/4.
  float receiver = 0.25f;
  if (r.kind == NodeKind::surface) {
    float c = glm::dot(r.normal, dir);
    receiver = r.double_sided ? std::fabs(c) : std::max(0.0f, c);
  }
  e.F = std::min(1.0f, sender * receiver / (glm::pi<float>() * dist * dist));
  float rr = r.radius + s.radius;
  if (dist <= rr) {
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

glm::vec3 facing_normal(const Node& node, glm::vec3 toward) {
  if (node.double_sided && glm::dot(node.normal, toward - node.centroid) < 0.0f) return -node.normal;
  return node.normal;
}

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
  return with_cluster(rn, state.extra[r], sn, state.extra[s]);
}

}  // namespace thrifty::solver
