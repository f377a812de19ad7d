#include "solver/seen_parts.h"

#include <algorithm>

#include <tbb/parallel_for.h>

#include "solver/visibility.h"

namespace thrifty::solver {
namespace {

bool wants_parts(const SolverState& state, const WorkLink& w) {
  const Link& l = w.link;
  const Node& s = state.solution.nodes[l.sender];
  return w.has_visibility && l.V > 0.0f && l.receiver != l.sender && !s.is_leaf();
}

// The seen leaves of one link, merged and normalised, in order of first appearance. Returns the rays traced.
std::uint32_t parts_of(const SolverState& state, const Link& l, std::vector<SeenLeaf>& out) {
  SenderPoint points[kMaxShadowRays];
  std::uint32_t traced = 0;
  // A link with V > 0 that is not partial had every pair open: no need to trace them again.
  const int open = open_sender_points(state, l.receiver, l.sender, l.partial, points, traced);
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

SeenParts find_seen_parts(const SolverState& state, const std::vector<WorkLink>& links) {
  std::vector<std::vector<SeenLeaf>> per_link(links.size());
  std::vector<std::uint32_t> rays(links.size(), 0);
  tbb::parallel_for(std::size_t(0), links.size(), [&](std::size_t i) {
    if (wants_parts(state, links[i])) rays[i] = parts_of(state, links[i].link, per_link[i]);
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
