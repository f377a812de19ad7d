#include "gather/final_gather/leaf_links.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include "gather/final_gather/sender_geometry.h"
#include "lang/numerics/luminance.h"

namespace thrifty::gather {
namespace {

constexpr float kWiden = 0.1f;      // docs/gather.md G1: the seven-point range widened by 10%
constexpr float kMinCosR = 0.1f;    // docs/gather.md G4: clamp cos a_r >= 0.1

bool is_black(glm::vec3 c) { return !(c.x > 0.0f || c.y > 0.0f || c.z > 0.0f); }

// docs/gather.md G1: Fmax - Fmin from the form factor at corners, edge midpoints and centroid, widened by 10%.
// A cluster's F may exceed 1 (sender_form_factor weights its parts by their radiosity), so only a triangle's
// upper end is clamped to 1.
// `at_centroid` is the form factor already computed at the centroid.
float form_factor_spread(const solver::Solution& solution, solver::NodeId id, const LeafReceiver& r,
                         float at_centroid) {
  const glm::vec3 points[6] = {r.corner[0], r.corner[1], r.corner[2], 0.5f * (r.corner[0] + r.corner[1]),
                               0.5f * (r.corner[1] + r.corner[2]), 0.5f * (r.corner[2] + r.corner[0])};
  float lo = at_centroid, hi = at_centroid;
  for (const glm::vec3& p : points) {
    float f = sender_form_factor(solution, id, p, r.normal);
    lo = std::min(lo, f);
    hi = std::max(hi, f);
  }
  float top = (1.0f + kWiden) * hi;
  if (solution.nodes[id].kind == solver::NodeKind::surface) top = std::min(1.0f, top);
  return std::max(0.0f, top - (1.0f - kWiden) * lo);
}

// Paper eq. 4: the visibility swing a partial link may cause inside t, cut to h_t / P by a wide penumbra.
float visibility_factor(const solver::Link& link, const solver::Node& s, const LeafReceiver& r) {
  if (!link.partial) return 0.0f;
  if (!link.has_blocker) return 1.0f;
  float P = penumbra_width(s, link.blocker, r.centroid, r.normal);
  return P > r.longest_edge ? r.longest_edge / P : 1.0f;
}

// The convex hull of the balls (cA, rA) and (cB, rB): the union over tau in [0, 1] of the balls centred at
// lerp(cA, cB, tau) with radius lerp(rA, rB, tau). A ball (c, rc) meets it iff
// min_tau |c - lerp(cA, cB, tau)| - lerp(rA, rB, tau) <= rc; the function is convex in tau, its minimum
// closed-form. What depends only on the two end balls is computed once per shaft: a shaft walk asks it for every
// node it visits (this test was a quarter of thrifty's time on the office).
class BallHull {
 public:
  BallHull(glm::vec3 cA, float rA, glm::vec3 cB, float rB) : cA_(cA), rA_(rA), dr_(rB - rA) {
    const glm::vec3 D = cB - cA;
    L_ = glm::length(D);
    degenerate_ = !(L_ > 1e-6f * (rA + rB));
    reach_ = std::max(rA, rB);
    if (degenerate_) return;
    axis_ = D / L_;
    k_ = dr_ / L_;
    if (std::fabs(k_) < 1.0f) slope_ = k_ / std::sqrt(1.0f - k_ * k_);
  }

  bool meets(glm::vec3 c, float rc) const {
    const glm::vec3 u = c - cA_;
    if (degenerate_) return glm::length(u) <= reach_ + rc;
    const float a = glm::dot(u, axis_);
    const float h2 = std::max(0.0f, glm::dot(u, u) - a * a);
    auto f = [&](float tau) {
      const float along = a - tau * L_;
      return std::sqrt(along * along + h2) - (rA_ + tau * dr_);
    };
    if (std::fabs(k_) >= 1.0f) return std::min(f(0.0f), f(1.0f)) <= rc;
    const float tau = (a + slope_ * std::sqrt(h2)) / L_;
    return f(std::clamp(tau, 0.0f, 1.0f)) <= rc;
  }

 private:
  glm::vec3 cA_, axis_{0.0f};
  float rA_, dr_, L_ = 0.0f, k_ = 0.0f, slope_ = 0.0f, reach_ = 0.0f;
  bool degenerate_ = true;
};

// The point shader's shaft from a point x to a triangle sender s is their tetrahedron, which meets_point_shaft
// tests exactly for each candidate triangle. Its three side faces (through x and an edge of s) are asked first,
// of whole clusters too: a box beyond a face by more than the margin has every triangle in it beyond that face,
// and the face is one of meets_point_shaft's separating axes, whose margin (1e-5 of the coordinates' size, at most
// the scene's reach) is a quarter of this one; so a subtree is skipped only if meets_point_shaft would refuse
// every triangle in it, and the answers stay the same. (The fourth face, the sender's plane, is may_block's.)
class TetrahedronSides {
 public:
  TetrahedronSides() = default;
  TetrahedronSides(const solver::Solution& solution, glm::vec3 x, const solver::Node& s) {
    const solver::Node& root = solution.nodes[solution.root];
    margin_ = 4e-5f * (glm::length(root.centroid) + root.radius + 1.0f);
    const glm::vec3 points[4] = {x, s.corner[0], s.corner[1], s.corner[2]};
    for (int i = 0; i < 3; ++i) {
      glm::vec3 n = glm::cross(s.corner[(i + 1) % 3] - s.corner[i], x - s.corner[i]);
      const float len = glm::length(n);
      if (!(len > 0.0f)) continue;
      n /= len;
      float lo = std::numeric_limits<float>::max(), hi = -lo;
      for (const glm::vec3& p : points) lo = std::min(lo, glm::dot(n, p)), hi = std::max(hi, glm::dot(n, p));
      n_[count_] = n, lo_[count_] = lo, hi_[count_] = hi;
      ++count_;
    }
  }

  // Whether the box [lo, hi] lies wholly beyond one of the faces.
  bool separates(glm::vec3 lo, glm::vec3 hi) const {
    const glm::vec3 mid = 0.5f * (lo + hi), half = 0.5f * (hi - lo);
    for (int k = 0; k < count_; ++k) {
      const glm::vec3& n = n_[k];
      const float c = glm::dot(n, mid);
      const float e = std::fabs(n.x) * half.x + std::fabs(n.y) * half.y + std::fabs(n.z) * half.z;
      if (c - e > hi_[k] + margin_ || c + e < lo_[k] - margin_) return true;
    }
    return false;
  }

  // Whether the triangle p lies wholly beyond one of the faces.
  bool separates(const glm::vec3 (&p)[3]) const {
    for (int k = 0; k < count_; ++k) {
      const glm::vec3& n = n_[k];
      const float a = glm::dot(n, p[0]), b = glm::dot(n, p[1]), c = glm::dot(n, p[2]);
      if (std::min({a, b, c}) > hi_[k] + margin_ || std::max({a, b, c}) < lo_[k] - margin_) return true;
    }
    return false;
  }

 private:
  glm::vec3 n_[3];
  float lo_[3] = {}, hi_[3] = {};
  int count_ = 0;
  float margin_ = 0.0f;
};

// The smallest altitude of triangle q: twice its area over its longest edge (the narrowest shadow its own width
// can cast).
float smallest_altitude(const solver::Node& q) {
  const float edge = std::max({glm::length(q.corner[1] - q.corner[0]), glm::length(q.corner[2] - q.corner[1]),
                               glm::length(q.corner[0] - q.corner[2])});
  return edge > 0.0f ? 2.0f * q.area / edge : 0.0f;
}

// Largest signed distance of a box from the plane (n, through p0).
float box_front(glm::vec3 lo, glm::vec3 hi, glm::vec3 n, glm::vec3 p0) {
  glm::vec3 mid = 0.5f * (lo + hi), half = 0.5f * (hi - lo);
  return glm::dot(n, mid - p0) + std::fabs(n.x) * half.x + std::fabs(n.y) * half.y + std::fabs(n.z) * half.z;
}

// Separating-axis test of two convex point sets: true if some axis of `axes` separates them by more than a
// margin (touching counts as meeting, so the answer stays conservative).
bool separated(std::span<const glm::vec3> a, std::span<const glm::vec3> b, std::span<const glm::vec3> axes) {
  for (const glm::vec3& n : axes) {
    const float len = glm::length(n);
    if (!(len > 0.0f)) continue;
    float a_lo = std::numeric_limits<float>::max(), a_hi = -a_lo, b_lo = a_lo, b_hi = -a_lo, scale = 0.0f;
    for (const glm::vec3& p : a) {
      float d = glm::dot(n, p) / len;
      a_lo = std::min(a_lo, d), a_hi = std::max(a_hi, d), scale = std::max(scale, std::fabs(d));
    }
    for (const glm::vec3& p : b) {
      float d = glm::dot(n, p) / len;
      b_lo = std::min(b_lo, d), b_hi = std::max(b_hi, d), scale = std::max(scale, std::fabs(d));
    }
    const float margin = 1e-5f * (scale + 1.0f);
    if (a_hi < b_lo - margin || b_hi < a_lo - margin) return true;
  }
  return false;
}

// Whether triangle q meets the tetrahedron spanned by point x and the sender triangle s (every segment from x to
// s lies in it): the separating-axis test over the faces of both and the cross products of their edges.
bool meets_point_shaft(glm::vec3 x, const solver::Node& s, const solver::Node& q) {
  const glm::vec3 tet[4] = {x, s.corner[0], s.corner[1], s.corner[2]};
  const glm::vec3 tri[3] = {q.corner[0], q.corner[1], q.corner[2]};
  const glm::vec3 tet_edges[6] = {tet[1] - tet[0], tet[2] - tet[0], tet[3] - tet[0],
                                  tet[2] - tet[1], tet[3] - tet[2], tet[1] - tet[3]};
  const glm::vec3 tri_edges[3] = {tri[1] - tri[0], tri[2] - tri[1], tri[0] - tri[2]};
  glm::vec3 axes[5 + 18];
  int n = 0;
  axes[n++] = glm::cross(tet[2] - tet[1], tet[3] - tet[1]);
  axes[n++] = glm::cross(tet[1] - tet[0], tet[2] - tet[0]);
  axes[n++] = glm::cross(tet[2] - tet[0], tet[3] - tet[0]);
  axes[n++] = glm::cross(tet[3] - tet[0], tet[1] - tet[0]);
  axes[n++] = glm::cross(tri_edges[0], tri_edges[1]);
  for (const glm::vec3& e : tet_edges)
    for (const glm::vec3& f : tri_edges) axes[n++] = glm::cross(e, f);
  return !separated(tet, tri, std::span<const glm::vec3>(axes, n));
}

// The walk of a shaft test down the cluster hierarchy: whether some triangle it reaches (through clusters `opens`
// accepts, never the sender's own parts) passes `triangle_blocks`.
// The hint first: a blocker found for a neighbouring receiver often blocks this shaft too. It counts only if the
// walk below would reach it (every cluster above it opened, none of them the sender) and it blocks, so the answer
// is the walk's whatever the hint: the walk answers whether some reachable triangle blocks.
// With `hint_only`, only the hint is tried (false: it does not block, the walk was not made).
// With `index`, a cluster's fields are read from its compact copy (ShaftIndex::nodes): the same values, so the
// same answers; `opens` takes either a solver::Node or a ShaftIndex::WalkNode.
template <class Opens, class Blocks>
bool walk_shaft(const solver::Solution& solution, solver::NodeId sid, Opens&& opens, Blocks&& triangle_blocks,
                solver::NodeId* hint, bool hint_only = false, const ShaftIndex* index = nullptr) {
  if (hint && *hint < solution.nodes.size() && *hint != sid) {
    const solver::NodeId q = *hint;
    const solver::Node& n = solution.nodes[q];
    bool reached = n.kind == solver::NodeKind::surface && n.parent != solver::kNoNode &&
                   solution.nodes[n.parent].kind == solver::NodeKind::cluster;
    for (solver::NodeId a = n.parent; reached && a != solver::kNoNode; a = solution.nodes[a].parent)
      reached = a != sid && opens(solution.nodes[a], a);
    if (reached && triangle_blocks(n, q)) return true;
  }
  if (hint_only) return false;
  auto found = [&](solver::NodeId q) {
    if (hint) *hint = q;
    return true;
  };
  thread_local std::vector<solver::NodeId> stack;  // called per point by the shader: no allocation per call
  stack.assign(1, solution.root);
  if (index && index->nodes.size() == solution.nodes.size()) {
    while (!stack.empty()) {
      const solver::NodeId id = stack.back();
      stack.pop_back();
      if (id == sid) continue;  // the sender's own parts (a convex light does not shadow itself)
      const ShaftIndex::WalkNode& n = index->nodes[id];
      if (!n.cluster) {
        if (triangle_blocks(solution.nodes[id], id)) return found(id);
        continue;
      }
      if (!opens(n, id)) continue;
      if (n.members) {
        for (std::uint32_t k = 0; k < n.count; ++k) {
          const solver::NodeId q = solution.triangle_root[solution.cluster_members[n.first + k]];
          if (q != sid && triangle_blocks(solution.nodes[q], q)) return found(q);
        }
        continue;
      }
      for (std::uint32_t k = 0; k < n.count; ++k) stack.push_back(n.first + k);
    }
    return false;
  }
  while (!stack.empty()) {
    const solver::NodeId id = stack.back();
    stack.pop_back();
    if (id == sid) continue;  // the sender's own parts (a convex light does not shadow itself)
    const solver::Node& n = solution.nodes[id];
    if (n.kind == solver::NodeKind::surface) {
      if (triangle_blocks(n, id)) return found(id);
      continue;
    }
    if (!opens(n, id)) continue;
    if (n.child_count == 0) {
      for (std::uint32_t k = 0; k < n.member_count; ++k) {
        const solver::NodeId q = solution.triangle_root[solution.cluster_members[n.first_member + k]];
        if (q != sid && triangle_blocks(solution.nodes[q], q)) return found(q);
      }
      continue;
    }
    for (std::uint32_t k = 0; k < n.child_count; ++k) stack.push_back(n.first_child + k);
  }
  return false;
}

// The push's narrow-only shaft test for several coplanar receivers at once (siblings of one HR node, all with the
// same normal): every test of shaft_occupied relaxed so that it refuses a node or a triangle only if it refuses
// it for each receiver (their hull is inside the hull of one ball about them all, their planes within `slack` of
// the group's, their penumbra spread at least the least of theirs, their longest edge at most the largest), with
// margins far above rounding. So a group found free is free for every member; an occupied group says nothing.
bool group_shaft_occupied(const solver::Solution& solution, solver::NodeId sid, std::span<const LeafReceiver* const> rs,
                          const ShaftIndex* index, solver::NodeId* hint) {
  if (solution.root == solver::kNoNode) return false;
  const solver::Node& s = solution.nodes[sid];
  const bool surface_sender = s.kind == solver::NodeKind::surface;
  const glm::vec3 normal = rs[0]->normal;
  glm::vec3 centre(0.0f);
  for (const LeafReceiver* r : rs) centre += r->centroid;
  centre /= static_cast<float>(rs.size());
  float radius = 0.0f, slack = 0.0f, longest = 0.0f, eps = std::numeric_limits<float>::max();
  float spread = std::numeric_limits<float>::max();
  for (const LeafReceiver* r : rs) {
    float r_radius = 0.0f;
    for (const glm::vec3& p : r->corner) r_radius = std::max(r_radius, glm::length(p - r->centroid));
    radius = std::max(radius, glm::length(r->centroid - centre) + r_radius);
    slack = std::max(slack, std::fabs(glm::dot(normal, r->centroid - centre)));
    longest = std::max(longest, r->longest_edge);
    const float scale = std::max({std::fabs(r->centroid.x), std::fabs(r->centroid.y), std::fabs(r->centroid.z), 1.0f});
    eps = std::min(eps, std::max(1e-4f * r->longest_edge, 1e-5f * scale));
    const glm::vec3 axis = glm::normalize(r->centroid - s.centroid);
    const float cos_s = surface_sender ? std::fabs(glm::dot(s.normal, axis)) : 1.0f;
    const float cos_r = std::max(kMinCosR, std::fabs(glm::dot(r->normal, axis)));
    spread = std::min(spread, sender_diameter(s) * cos_s / cos_r);
  }
  const float scale = std::max({std::fabs(centre.x), std::fabs(centre.y), std::fabs(centre.z), 1.0f}) + radius;
  radius = radius * (1.0f + 1e-5f) + 1e-6f * scale;
  spread *= 1.0f - 1e-4f;
  const float reach_edge = longest * (1.0f + 1e-5f);
  const float s_eps = 1e-4f * (2.0f * s.radius) + 1e-6f;
  auto l1 = [](glm::vec3 v) { return std::fabs(v.x) + std::fabs(v.y) + std::fabs(v.z); };
  // Refused only if every member's plane test refuses: its box_front exceeds the group's by at most `slack`, and
// `tol` bounds the rounding of both (a few ulps of the terms summed). It must stay far below `eps`: the
// receivers' own coplanar neighbours are refused only by this test.
  auto may_block = [&](glm::vec3 lo, glm::vec3 hi) {
    const glm::vec3 mid = 0.5f * (lo + hi), half = 0.5f * (hi - lo);
    const float tol = 2e-6f * (l1(mid - centre) + l1(half) + 3.0f * radius);
    if (box_front(lo, hi, normal, centre) + slack + tol <= eps) return false;
    return !surface_sender || box_front(lo, hi, s.normal, s.centroid) > s_eps;
  };
  const BallHull hull(centre, radius, s.centroid, s.radius);
  auto hull_meets = [&](glm::vec3 c, float rc) {
    const float tol = 2e-6f * (glm::length(c - centre) + radius + s.radius + glm::length(centre - s.centroid) + rc);
    return hull.meets(c, rc + tol);
  };
  auto narrow_shadow = [&](const solver::Node& q, float altitude) {
    const float h = glm::dot(normal, q.centroid - centre) - slack - 1e-5f * (l1(q.centroid - centre) + scale);
    const float d_br = std::max(0.0f, h);
    const float d_sb = glm::length(q.centroid - s.centroid);
    const float penumbra = d_sb > 0.0f ? spread * d_br / d_sb : 0.0f;
    return altitude + penumbra * (1.0f - 1e-5f) < reach_edge;
  };
  auto wide_below = [&](const auto& n, solver::NodeId id) {
    const glm::vec3 mid = 0.5f * (n.box_lo + n.box_hi), half = 0.5f * (n.box_hi - n.box_lo);
    const glm::vec3 d = glm::abs(mid - centre);
    const float height = glm::dot(normal, mid - centre) -
                         (std::fabs(normal.x) * half.x + std::fabs(normal.y) * half.y + std::fabs(normal.z) * half.z) -
                         slack - 1e-5f * (d.x + d.y + d.z + half.x + half.y + half.z + 3.0f * radius) -
                         1e-5f * (l1(mid - centre) + l1(half) + scale);
    const float reach = glm::length(mid - s.centroid) + glm::length(half);
    const float penumbra = height > 0.0f && reach > 0.0f ? spread * height / reach : 0.0f;
    const float altitude = index ? index->min_altitude[id] : 0.0f;
    return altitude + 0.999f * penumbra * (1.0f - 1e-5f) >= 1.000001f * reach_edge * (1.0f + 1e-5f);
  };
  auto triangle_blocks = [&](const solver::Node& q, solver::NodeId id) {
    if (surface_sender && q.input_triangle == s.input_triangle) return false;
    if (!narrow_shadow(q, index ? index->min_altitude[id] : smallest_altitude(q))) return false;
    glm::vec3 lo = glm::min(q.corner[0], glm::min(q.corner[1], q.corner[2]));
    glm::vec3 hi = glm::max(q.corner[0], glm::max(q.corner[1], q.corner[2]));
    return may_block(lo, hi) && hull_meets(q.centroid, q.radius);
  };
  auto opens = [&](const auto& n, solver::NodeId id) {
    if (!may_block(n.box_lo, n.box_hi) || wide_below(n, id)) return false;
    return hull_meets(n.centroid, n.radius);
  };
  return walk_shaft(solution, sid, opens, triangle_blocks, hint, false, index);
}

}  // namespace

ShaftIndex make_shaft_index(const solver::Solution& solution) {
  ShaftIndex index;
  index.min_altitude.assign(solution.nodes.size(), std::numeric_limits<float>::infinity());
  if (solution.root == solver::kNoNode) return index;
  // Post-order from the root over what the walk reaches: a surface node is tested as a whole (its own altitude), a
  // cluster takes the least over its children, or, without children, over its member triangles' roots.
  std::vector<std::pair<solver::NodeId, bool>> stack{{solution.root, false}};
  while (!stack.empty()) {
    const auto [id, children_done] = stack.back();
    stack.pop_back();
    const solver::Node& n = solution.nodes[id];
    if (n.kind == solver::NodeKind::surface) {
      index.min_altitude[id] = smallest_altitude(n);
      continue;
    }
    if (!children_done) {
      stack.push_back({id, true});
      for (std::uint32_t k = 0; k < n.child_count; ++k) stack.push_back({n.first_child + k, false});
      continue;
    }
    float lo = std::numeric_limits<float>::infinity();
    for (std::uint32_t k = 0; k < n.child_count; ++k) lo = std::min(lo, index.min_altitude[n.first_child + k]);
    for (std::uint32_t k = 0; n.child_count == 0 && k < n.member_count; ++k) {
      const std::uint32_t t = solution.cluster_members[n.first_member + k];
      if (t >= solution.triangle_root.size()) continue;
      // A cluster without children hands the walk its members' roots.
      const solver::NodeId q = solution.triangle_root[t];
      index.min_altitude[q] = smallest_altitude(solution.nodes[q]);
      lo = std::min(lo, index.min_altitude[q]);
    }
    index.min_altitude[id] = lo;
  }
  index.nodes.resize(solution.nodes.size());
  for (std::size_t id = 0; id < solution.nodes.size(); ++id) {
    const solver::Node& n = solution.nodes[id];
    ShaftIndex::WalkNode& w = index.nodes[id];
    w.box_lo = n.box_lo, w.box_hi = n.box_hi, w.centroid = n.centroid, w.radius = n.radius;
    w.cluster = n.kind == solver::NodeKind::cluster ? 1 : 0;
    w.members = w.cluster && n.child_count == 0 ? 1 : 0;
    w.first = w.members ? n.first_member : n.first_child;
    w.count = w.members ? n.member_count : n.child_count;
  }
  return index;
}

namespace {

// shaft_occupied; with `hint_only`, true only if the hint blocks (no walk).
bool shaft_test(const solver::Solution& solution, solver::NodeId sid, const LeafReceiver& r, bool narrow_only,
                const ShaftIndex* index, solver::NodeId* hint, bool hint_only) {
  if (solution.root == solver::kNoNode) return false;
  const solver::Node& s = solution.nodes[sid];
  float r_radius = 0.0f;
  for (const glm::vec3& p : r.corner) r_radius = std::max(r_radius, glm::length(p - r.centroid));
  const float scale = std::max({std::fabs(r.centroid.x), std::fabs(r.centroid.y), std::fabs(r.centroid.z), 1.0f});
  const float eps = std::max(1e-4f * r.longest_edge, 1e-5f * scale);
  const bool surface_sender = s.kind == solver::NodeKind::surface;
  const float s_eps = 1e-4f * (2.0f * s.radius) + 1e-6f;
  // A piece can block only if part of it lies strictly in front of the receiver's plane (every segment from x
  // to the sender leaves x into that half-space), and, for a surface sender, in front of the sender's plane.
  auto may_block = [&](glm::vec3 lo, glm::vec3 hi) {
    if (box_front(lo, hi, r.normal, r.centroid) <= eps) return false;
    return !surface_sender || box_front(lo, hi, s.normal, s.centroid) > s_eps;
  };
  // Only a shadow narrower than t can fall between t's corners unseen; a wider one covers a corner, where the
  // vertex pass sees it. The width is bounded below by the blocker triangle's smallest altitude plus the penumbra
  // of eq. 5 at the blocker's height above t's plane.
  const glm::vec3 axis = glm::normalize(r.centroid - s.centroid);
  const float cos_s = surface_sender ? std::fabs(glm::dot(s.normal, axis)) : 1.0f;
  const float cos_r = std::max(kMinCosR, std::fabs(glm::dot(r.normal, axis)));
  const float spread = sender_diameter(s) * cos_s / cos_r;
  const BallHull hull(r.centroid, r_radius, s.centroid, s.radius);
  const bool tetrahedron = !(r_radius > 0.0f) && surface_sender;  // a point receiver and a triangle sender
  const TetrahedronSides sides = tetrahedron ? TetrahedronSides(solution, r.centroid, s) : TetrahedronSides();
  // `altitude`: smallest_altitude(q), from the index when there is one.
  auto narrow_shadow = [&](const solver::Node& q, float altitude) {
    const float d_br = std::max(0.0f, glm::dot(r.normal, q.centroid - r.centroid));
    const float d_sb = glm::length(q.centroid - s.centroid);
    const float penumbra = d_sb > 0.0f ? spread * d_br / d_sb : 0.0f;
    return altitude + penumbra < r.longest_edge;
  };
  // Whether no triangle in the box of node n can cast a shadow narrow enough (narrow_shadow): the smallest altitude
  // below n plus the least penumbra over the box (its lowest height above t's plane over its farthest reach from
  // the sender's centroid; every member centroid lies in the box) reach t's longest edge. The bound is shrunk by
  // far more than rounding (the height by 1e-5 of the distances it is taken from, the penumbra by 0.1%), so it
  // skips only subtrees whose every triangle narrow_shadow refuses.
  auto wide_below = [&](const auto& n, solver::NodeId id) {
    const glm::vec3 mid = 0.5f * (n.box_lo + n.box_hi), half = 0.5f * (n.box_hi - n.box_lo);
    const glm::vec3 d = glm::abs(mid - r.centroid);
    const float height = glm::dot(r.normal, mid - r.centroid) -
                         (std::fabs(r.normal.x) * half.x + std::fabs(r.normal.y) * half.y + std::fabs(r.normal.z) * half.z) -
                         1e-5f * (d.x + d.y + d.z + half.x + half.y + half.z);
    const float reach = glm::length(mid - s.centroid) + glm::length(half);
    const float penumbra = height > 0.0f && reach > 0.0f ? spread * height / reach : 0.0f;
    const float altitude = index ? index->min_altitude[id] : 0.0f;
    return altitude + 0.999f * penumbra >= 1.000001f * r.longest_edge;
  };
  auto triangle_blocks = [&](const solver::Node& q, solver::NodeId id) {
    if (surface_sender && q.input_triangle == s.input_triangle) return false;
    // The cheap refusals first; every test must pass, so their order changes no answer.
    if (narrow_only && !narrow_shadow(q, index ? index->min_altitude[id] : smallest_altitude(q))) return false;
    glm::vec3 lo = glm::min(q.corner[0], glm::min(q.corner[1], q.corner[2]));
    glm::vec3 hi = glm::max(q.corner[0], glm::max(q.corner[1], q.corner[2]));
    if (!may_block(lo, hi) || !hull.meets(q.centroid, q.radius)) return false;
    // A point receiver and a triangle sender: the exact test against the tetrahedron they span, its side faces
    // (three of its axes) first.
    return !tetrahedron || (!sides.separates(q.corner) && meets_point_shaft(r.centroid, s, q));
  };
  // Whether the walk opens cluster n: it may hold a blocker.
  // Every test must pass, so their order changes no answer: the cheapest first.
  auto opens = [&](const auto& n, solver::NodeId id) {
    if (!may_block(n.box_lo, n.box_hi) || (tetrahedron && sides.separates(n.box_lo, n.box_hi))) return false;
    if (narrow_only && wide_below(n, id)) return false;
    return hull.meets(n.centroid, n.radius);
  };
  return walk_shaft(solution, sid, opens, triangle_blocks, hint, hint_only, index);
}

}  // namespace

bool shaft_occupied(const solver::Solution& solution, solver::NodeId sid, const LeafReceiver& r, bool narrow_only,
                    const ShaftIndex* index, solver::NodeId* hint) {
  return shaft_test(solution, sid, r, narrow_only, index, hint, false);
}

bool point_shaft_occupied(const solver::Solution& solution, solver::NodeId s, glm::vec3 x, glm::vec3 n,
                          solver::NodeId* hint, const ShaftIndex* index) {
  LeafReceiver r;
  r.corner[0] = r.corner[1] = r.corner[2] = r.centroid = x;
  r.normal = n;
  return shaft_occupied(solution, s, r, false, index, hint);
}

LeafReceiver leaf_receiver(const solver::Solution& solution, std::uint32_t t) {
  const solver::LeafMesh& mesh = solution.leaf_mesh;
  const solver::Node& e = solution.nodes[mesh.element[t]];
  LeafReceiver r;
  for (int i = 0; i < 3; ++i) r.corner[i] = mesh.positions[mesh.indices[3 * t + i]];
  r.centroid = (r.corner[0] + r.corner[1] + r.corner[2]) / 3.0f;
  r.normal = e.normal;
  r.longest_edge = std::max({glm::length(r.corner[1] - r.corner[0]), glm::length(r.corner[2] - r.corner[1]),
                             glm::length(r.corner[0] - r.corner[2])});
  return r;
}

float penumbra_width(const solver::Node& s, glm::vec3 blocker, glm::vec3 receiver_centre, glm::vec3 receiver_normal) {
  glm::vec3 axis = receiver_centre - s.centroid;
  float len = glm::length(axis);
  if (!(len > 0.0f)) return 0.0f;
  axis /= len;
  float cos_s = s.kind == solver::NodeKind::surface ? std::fabs(glm::dot(s.normal, axis)) : 1.0f;
  float cos_r = std::max(kMinCosR, std::fabs(glm::dot(receiver_normal, axis)));
  float d_sb = glm::length(blocker - s.centroid), d_br = glm::length(receiver_centre - blocker);
  if (!(d_sb > 0.0f)) return std::numeric_limits<float>::infinity();
  return sender_diameter(s) * (cos_s / cos_r) * (d_br / d_sb);
}

// The least share of a triangle's unoccluded irradiance for which a sender's shaft is tested.
constexpr float kShaftShare = 1e-3f;

namespace {

// The links of t (paper 2.2), unsorted, and with `with_shafts` the shaft flag set on the links whose shaft is to be
// tested (the share rule below), not yet tested.
std::vector<LeafLink> collect_leaf_links(const solver::Solution& solution, const LeafReceiver& r, std::uint32_t t,
                                         bool with_bounds, bool with_shafts) {
  std::vector<LeafLink> out;
  // Paper 2.2: links arriving at every level above the leaf, clusters included.
  for (solver::NodeId a = solution.leaf_mesh.element[t]; a != solver::kNoNode; a = solution.nodes[a].parent) {
    if (a + 1 >= solution.link_offsets.size()) continue;
    for (const solver::Link& link : solution.links_into(a)) {
      const solver::Node& s = solution.nodes[link.sender];
      if (is_black(s.B)) continue;
      LeafLink leaf;
      leaf.sender = link.sender;
      leaf.F = sender_form_factor(solution, link.sender, r.centroid, r.normal);
      if (!(leaf.F > 0.0f)) continue;  // docs/gather.md G1: the sender lies behind t, or t behind it
      leaf.V = link.V;
      // The link oracle weights the spread by V (eq. 3): a link the HR found blocked needs none.
      if (with_bounds && link.V > 0.0f) {
        leaf.F_spread = form_factor_spread(solution, link.sender, r, leaf.F);
        leaf.V_factor = visibility_factor(link, s, r);
      }
      out.push_back(leaf);
    }
  }
  // docs/gather.md, "Shadows between the vertices": the HR link's rays (16 over a receiver that may be a whole
  // cluster) and t's corners may all miss a shadow that lies inside t; an occupied shaft says V may vary. The test
  // walks the hierarchy, so it is made only for senders that could matter: one giving less than kShaftShare of
  // t's unoccluded irradiance swings it by less than that even if a shadow hides it wholly, far below a JND
  // (the candle scene spent 60 s of a 68 s gather on shafts of such senders, where brute's gather took 8 s).
  if (with_shafts) {
    float total = 0.0f;
    for (const LeafLink& l : out) total += l.F * numerics::luminance(solution.nodes[l.sender].B);
    for (LeafLink& l : out) l.shaft = l.F * numerics::luminance(solution.nodes[l.sender].B) >= kShaftShare * total;
  }
  return out;
}

void sort_by_sender(std::vector<LeafLink>& links) {
  std::sort(links.begin(), links.end(), [](const LeafLink& p, const LeafLink& q) { return p.sender < q.sender; });
}

}  // namespace

std::vector<LeafLink> push_links_to_leaf(const solver::Solution& solution, std::uint32_t t, bool with_bounds,
                                         bool with_shafts, const ShaftIndex* index, std::vector<solver::NodeId>* hints) {
  const LeafReceiver r = leaf_receiver(solution, t);
  std::vector<LeafLink> out = collect_leaf_links(solution, r, t, with_bounds, with_shafts);
  for (LeafLink& l : out)
    if (l.shaft) l.shaft = shaft_occupied(solution, l.sender, r, true, index, hints ? &(*hints)[l.sender] : nullptr);
  sort_by_sender(out);
  return out;
}

std::span<const LeafLink> LeafLinkTable::of(std::uint32_t t) const {
  auto it = std::lower_bound(triangles.begin(), triangles.end(), t);
  if (it == triangles.end() || *it != t) return {};
  return links[static_cast<std::size_t>(it - triangles.begin())];
}

std::size_t LeafLinkTable::link_count() const {
  std::size_t n = 0;
  for (const auto& l : links) n += l.size();
  return n;
}

namespace {

// The key of the group a leaf triangle's shafts are tested with: the ancestor `up` levels above its HR leaf, or the
// topmost surface node below that (siblings and cousins lie in its plane, around it).
solver::NodeId shaft_group_key(const solver::Solution& solution, std::uint32_t t, int up) {
  solver::NodeId p = solution.leaf_mesh.element[t];
  for (int k = 0; k < up; ++k) {
    const solver::NodeId q = solution.nodes[p].parent;
    if (q == solver::kNoNode || solution.nodes[q].kind != solver::NodeKind::surface) break;
    p = q;
  }
  return p;
}

}  // namespace

LeafLinkTable push_links_to_leaves(const solver::Solution& solution, std::vector<std::uint32_t> triangles,
                                   bool with_bounds, bool with_shafts, std::span<const std::uint8_t> extras) {
  LeafLinkTable table;
  table.triangles = std::move(triangles);
  const std::size_t n = table.triangles.size();
  table.links.resize(n);
  if (solution.link_offsets.empty()) return table;
  std::vector<LeafReceiver> receivers(n);
  tbb::parallel_for(std::size_t(0), n, [&](std::size_t i) {
    const bool full = extras.empty() || extras[i];
    receivers[i] = leaf_receiver(solution, table.triangles[i]);
    table.links[i] =
        collect_leaf_links(solution, receivers[i], table.triangles[i], with_bounds && full, with_shafts && full);
    if (!with_shafts) sort_by_sender(table.links[i]);
  });
  if (!with_shafts) return table;
  // docs/gather.md, "Shadows between the vertices", cost: the shafts of the triangles under one grandparent HR node
  // (same plane) to one sender are first tested together, then those under each parent; a group found free is
  // free for each of them (group_shaft_occupied), and only the triangles of occupied groups are tested alone. Only
  // the work changes, never an answer.
  std::vector<std::uint32_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = static_cast<std::uint32_t>(i);
  std::vector<solver::NodeId> key(n), sub(n);
  for (std::size_t i = 0; i < n; ++i) {
    key[i] = shaft_group_key(solution, table.triangles[i], 2);
    sub[i] = shaft_group_key(solution, table.triangles[i], 1);
  }
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    return key[a] != key[b] ? key[a] < key[b] : a < b;
  });
  std::vector<std::uint32_t> group_begin;
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint32_t i = order[k];
    if (k == 0 || key[i] != key[order[k - 1]] || receivers[i].normal != receivers[order[k - 1]].normal)
      group_begin.push_back(static_cast<std::uint32_t>(k));
  }
  group_begin.push_back(static_cast<std::uint32_t>(n));
  const ShaftIndex index = make_shaft_index(solution);
  struct Asked {
    solver::NodeId sender, sub;
    std::uint32_t triangle, link;  // table.links[triangle][link]
    bool operator<(const Asked& o) const {
      return sender != o.sender ? sender < o.sender : sub != o.sub ? sub < o.sub : triangle != o.triangle ? triangle < o.triangle : link < o.link;
    }
  };
  // Per thread, the last blocker found per sender (shaft_occupied's hint; the answers do not depend on it).
  struct Scratch {
    std::vector<solver::NodeId> hints;
    std::vector<Asked> asked;
    std::vector<const LeafReceiver*> members;
  };
  tbb::enumerable_thread_specific<Scratch> scratch;
  tbb::parallel_for(std::size_t(0), group_begin.size() - 1, [&](std::size_t g) {
    Scratch& w = scratch.local();
    if (w.hints.size() != solution.nodes.size()) w.hints.assign(solution.nodes.size(), solver::kNoNode);
    const std::uint32_t begin = group_begin[g], end = group_begin[g + 1];
    w.asked.clear();
    for (std::uint32_t k = begin; k < end; ++k) {
      const std::uint32_t i = order[k];
      const std::vector<LeafLink>& links = table.links[i];
      for (std::uint32_t j = 0; j < links.size(); ++j)
        if (links[j].shaft) w.asked.push_back({links[j].sender, sub[i], i, j});
    }
    std::sort(w.asked.begin(), w.asked.end());
    // Whether the shafts of asked[a, b) (one sender) are all free by one group test. A group with an occupied
    // member is occupied: where the sender's last blocker blocks the first member (the office: most shafts, found
    // by the hint), the group test is not made.
    auto free_together = [&](std::size_t a, std::size_t b) {
      const solver::NodeId s = w.asked[a].sender;
      if (b - a < 2 || shaft_test(solution, s, receivers[w.asked[a].triangle], true, &index, &w.hints[s], true))
        return false;
      w.members.clear();
      for (std::size_t k = a; k < b; ++k) w.members.push_back(&receivers[w.asked[k].triangle]);
      return !group_shaft_occupied(solution, s, w.members, &index, &w.hints[s]);
    };
    for (std::size_t a = 0; a < w.asked.size();) {
      std::size_t b = a;
      while (b < w.asked.size() && w.asked[b].sender == w.asked[a].sender) ++b;
      const bool one_sub = w.asked[a].sub == w.asked[b - 1].sub;
      if (!one_sub && free_together(a, b)) {
        for (std::size_t k = a; k < b; ++k) table.links[w.asked[k].triangle][w.asked[k].link].shaft = false;
        a = b;
        continue;
      }
      for (std::size_t c = a; c < b;) {
        std::size_t d = c;
        while (d < b && w.asked[d].sub == w.asked[c].sub) ++d;
        const bool together = free_together(c, d);
        for (std::size_t k = c; k < d; ++k) {
          LeafLink& l = table.links[w.asked[k].triangle][w.asked[k].link];
          l.shaft = !together && shaft_occupied(solution, l.sender, receivers[w.asked[k].triangle], true, &index,
                                                &w.hints[l.sender]);
        }
        c = d;
      }
      a = b;
    }
    for (std::uint32_t k = begin; k < end; ++k) sort_by_sender(table.links[order[k]]);
  });
  return table;
}

}  // namespace thrifty::gather
