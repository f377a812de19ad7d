#include "gather/final_gather/leaf_links.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>
#include <tbb/parallel_for.h>

#include "gather/final_gather/sender_geometry.h"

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

}  // namespace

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

std::vector<LeafLink> push_links_to_leaf(const solver::Solution& solution, std::uint32_t t, bool with_bounds) {
  const LeafReceiver r = leaf_receiver(solution, t);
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
  std::sort(out.begin(), out.end(), [](const LeafLink& p, const LeafLink& q) { return p.sender < q.sender; });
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

LeafLinkTable push_links_to_leaves(const solver::Solution& solution, std::vector<std::uint32_t> triangles,
                                   bool with_bounds) {
  LeafLinkTable table;
  table.triangles = std::move(triangles);
  table.links.resize(table.triangles.size());
  if (solution.link_offsets.empty()) return table;
  tbb::parallel_for(std::size_t(0), table.triangles.size(), [&](std::size_t i) {
    table.links[i] = push_links_to_leaf(solution, table.triangles[i], with_bounds);
  });
  return table;
}

}  // namespace thrifty::gather
