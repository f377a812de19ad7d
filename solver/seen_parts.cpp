#include "solver/seen_parts.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>
#include <tbb/parallel_for.h>

#include "lang/numerics/square_maps.h"
#include "solver/visibility.h"

namespace thrifty::solver {
namespace {

bool wants_parts(const SolverState& state, const WorkLink& w) {
  const Link& l = w.link;
  const Node& s = state.solution.nodes[l.sender];
  return w.has_visibility && l.V > 0.0f && l.receiver != l.sender && !s.is_leaf();
}

// The seen leaves of one link, merged and normalised, in order of first appearance. Returns the rays traced.
std::uint32_t parts_of(const SolverState& state, const WorkLink& w, std::vector<SeenLeaf>& out) {
  const Link& l = w.link;
  SenderPoint points[kMaxShadowRays];
  std::uint32_t traced = 0;
  // A link with V > 0 that is not partial had every pair open, and a partial one's rays say which are: no need
  // to trace them again.
  const int open = open_sender_points(state, l.receiver, l.sender, l.partial, points, traced, &w.blocked);
  double total = 0.0;
  for (int i = 0; i < open; ++i) {
    const NodeId leaf = leaf_containing(state.solution, state.solution.triangle_root[points[i].triangle], points[i].p);
    auto it = std::find_if(out.begin(), out.end(), [&](const SeenLeaf& s) { return s.leaf == leaf; });
    if (it == out.end()) out.push_back({leaf, points[i].weight});
    else it->weight += points[i].weight;
    total += points[i].weight;
  }
  if (!(total > 0.0)) out.clear();
  for (SeenLeaf& s : out) s.weight = static_cast<float>(s.weight / total);
  return traced;
}

}  // namespace

// A point is pressed if rays from it meet the back of a surface first: it lies inside a closed object (the floor
// under a block: a ray passes the block's bottom, level with the floor, and meets its top or a side from inside).
// A face a small gap from another is not pressed (the rays meet that face's front): it has links across the gap,
// and calling it pressed would multiply what they bring (work-and-rest diverged with a distance rule).
// Three rays, along n and tilted 45 degrees either way about it, and two of them must agree: one ray along n
// alone was fooled where it ends on two coincident faces, as at a shelf board flush between two side panels: the
// ray along the panel's normal runs the board's length inside it and meets, at the far panel, the board's end
// (a back) and that panel's inner face (a front) at the same distance, and Embree may report either. So a ray
// whose first hit is a front also asks whether a back lies at that distance (RayTracer::back_at).
bool pressed(const InputGeometry& geometry, glm::vec3 p, glm::vec3 n, std::uint32_t triangle) {
  const glm::vec3 other = std::fabs(n.x) < 0.9f ? glm::vec3(1.0f, 0.0f, 0.0f) : glm::vec3(0.0f, 1.0f, 0.0f);
  const glm::vec3 t = glm::normalize(glm::cross(n, other));
  const glm::vec3 o = p + geometry.tracer.epsilon_at(p, triangle) * n;
  int backs = 0;
  for (const glm::vec3 d : {n, glm::normalize(n + t), glm::normalize(n - t)}) {
    const Hit hit = geometry.tracer.intersect(o, d, std::numeric_limits<float>::infinity(), triangle);
    if (!hit.valid) continue;
    // A front at the first distance may hide a coincident back there (a book standing on a plinth: from inside
    // the plinth a ray meets the plinth's top, a back, and the book's bottom, a front, at once): any back counts,
    // within the epsilon at the hit (d is a unit vector, so t is a distance).
    backs += glm::dot(geometry.triangles[hit.triangle].normal, d) > 0.0f ||
                     geometry.tracer.back_at(o, d, hit.t, geometry.tracer.epsilon_at(o + hit.t * d, hit.triangle))
                 ? 1
                 : 0;
  }
  return backs >= 2;
}

glm::vec3 probe_point(const Node& leaf, int k) {
  const glm::vec2 u((k % 4 + 0.5f) / 4.0f, (k / 4 + 0.5f) / 4.0f);
  return numerics::point_on_triangle(u, leaf.corner[0], leaf.corner[1], leaf.corner[2]);
}

// The third tier of open_probes(): probes a small inset from each edge; from each open one, a bisection along the
// line to the centroid finds how far the open strip reaches (pressed beyond, as every grid probe was), and the
// strip's piece is that depth, measured across the edge, times the edge's length over kEdgeProbes. Origins sit
// halfway into the strip.
void open_strips(const InputGeometry& geometry, const Node& leaf, OpenProbes& out) {
  const glm::vec3 g = (leaf.corner[0] + leaf.corner[1] + leaf.corner[2]) / 3.0f;
  const float inset = 10.0f * geometry.tracer.epsilon_on(leaf.corner, leaf.input_triangle);
  double area = 0.0;
  for (int e = 0; e < 3; ++e) {
    const glm::vec3 a = leaf.corner[e], edge = leaf.corner[(e + 1) % 3] - a;
    glm::vec3 across = glm::cross(leaf.normal, edge);
    const float across_length = glm::length(across);
    if (!(across_length > 0.0f)) continue;
    across /= across_length;
    if (glm::dot(across, g - a) < 0.0f) across = -across;
    for (int m = 0; m < kEdgeProbes; ++m) {
      const glm::vec3 q = a + ((static_cast<float>(m) + 0.5f) / kEdgeProbes) * edge;
      const float reach = glm::length(g - q);
      if (!(reach > 2.0f * inset)) continue;
      const glm::vec3 towards = (g - q) / reach;
      ++out.tested;
      if (pressed(geometry, q + inset * towards, leaf.normal, leaf.input_triangle)) continue;
      float open = inset, shut = reach;
      for (int k = 0; k < kStripSteps; ++k, ++out.tested) {
        const float mid = 0.5f * (open + shut);
        (pressed(geometry, q + mid * towards, leaf.normal, leaf.input_triangle) ? shut : open) = mid;
      }
      area += static_cast<double>(glm::length(edge) / kEdgeProbes) * open * glm::dot(towards, across);
      out.points.push_back(q + 0.5f * open * towards);
    }
  }
  out.share = leaf.area > 0.0f ? std::clamp(static_cast<float>(area / leaf.area), 0.0f, 1.0f) : 0.0f;
}

OpenProbes open_probes(const InputGeometry& geometry, const Node& leaf) {
  OpenProbes out;
  for (int k = 0; k < kExposedProbes; ++k)
    if (const glm::vec3 p = probe_point(leaf, k); !pressed(geometry, p, leaf.normal, leaf.input_triangle))
      out.points.push_back(p);
  out.tested = kExposedProbes;
  if (!out.points.empty()) {
    out.share = static_cast<float>(out.points.size()) / kExposedProbes;
    return out;
  }
  constexpr int kFine = kFineProbeColumns * kFineProbeColumns;
  for (int k = 0; k < kFine; ++k) {
    const glm::vec2 u((k % kFineProbeColumns + 0.5f) / kFineProbeColumns,
                      (k / kFineProbeColumns + 0.5f) / kFineProbeColumns);
    const glm::vec3 p = numerics::point_on_triangle(u, leaf.corner[0], leaf.corner[1], leaf.corner[2]);
    if (!pressed(geometry, p, leaf.normal, leaf.input_triangle)) out.points.push_back(p);
  }
  out.tested += kFine;
  if (!out.points.empty()) {
    out.share = static_cast<float>(out.points.size()) / kFine;
    return out;
  }
  open_strips(geometry, leaf, out);
  return out;
}

std::vector<float> exposed_shares(const SolverState& state) {
  const std::vector<Node>& nodes = state.solution.nodes;
  std::vector<float> share(nodes.size(), 1.0f);
  tbb::parallel_for(std::size_t(0), nodes.size(), [&](std::size_t i) {
    const Node& n = nodes[i];
    if (n.kind != NodeKind::surface || !n.is_leaf()) return;
    share[i] = open_probes(state.geometry, n).share;
  });
  // Parents: the area-weighted share of their children (children follow their parent).
  std::vector<double> exposed_area(nodes.size(), 0.0);
  for (std::size_t i = nodes.size(); i-- > 0;) {
    const Node& n = nodes[i];
    if (n.kind != NodeKind::surface) continue;
    if (!n.is_leaf() && n.area > 0.0f) share[i] = static_cast<float>(exposed_area[i] / n.area);
    if (n.parent != kNoNode && nodes[n.parent].kind == NodeKind::surface) exposed_area[n.parent] += n.area * share[i];
  }
  return share;
}

SeenParts find_seen_parts(const SolverState& state, const WorkLinks& links) {
  std::vector<std::vector<SeenLeaf>> per_link(links.size());
  std::vector<std::uint32_t> rays(links.size(), 0);
  tbb::parallel_for(std::size_t(0), links.size(), [&](std::size_t i) {
    if (wants_parts(state, links[i])) rays[i] = parts_of(state, links[i], per_link[i]);
  });
  SeenParts parts;
  parts.offsets.assign(links.size() + 1, 0);
  for (std::size_t i = 0; i < links.size(); ++i) {
    parts.offsets[i + 1] = parts.offsets[i] + static_cast<std::uint32_t>(per_link[i].size());
    parts.rays += rays[i];
  }
  parts.leaves.reserve(parts.offsets.back());
  for (const auto& v : per_link) parts.leaves.insert(parts.leaves.end(), v.begin(), v.end());
  return parts;
}

}  // namespace thrifty::solver
