#include "solver/transport.h"

#include <algorithm>
#include <cmath>

#include <glm/common.hpp>
#include <tbb/parallel_for.h>

namespace thrifty::solver {
namespace {

// Paper 2 / algorithm.md 1.3, gather: H_r = sum over links into r of F * V * B_s (front emission only).
void gather(std::vector<Node>& nodes, const std::vector<WorkLink>& links, const std::vector<std::uint32_t>& offsets) {
  tbb::parallel_for(std::size_t(0), nodes.size(), [&](std::size_t r) {
    glm::vec3 H(0.0f);
    for (std::uint32_t k = offsets[r]; k < offsets[r + 1]; ++k) {
      const WorkLink& w = links[k];
      const Node& s = nodes[w.link.sender];
      glm::vec3 B = w.sender_back ? glm::max(s.B - s.Be, glm::vec3(0.0f)) : s.B;
      H += (w.link.F * w.link.V) * B;
    }
    nodes[r].H = H;
  });
}

// Paper 2 / algorithm.md 1.3, push-pull: irradiance is pushed down as is (clusters push isotropically), leaves
// take B = Be + rho * H, parents pull the area-weighted mean. Children always follow their parent in `nodes`.
// Returns the largest change of a leaf's Y(B) and the largest leaf Y(B).
std::pair<float, float> push_pull(std::vector<Node>& nodes, std::vector<glm::vec3>& pushed,
                                  std::vector<glm::vec3>& area_B) {
  const std::size_t n = nodes.size();
  pushed.resize(n);
  area_B.assign(n, glm::vec3(0.0f));
  float change = 0.0f, largest = 0.0f;
  for (std::size_t i = 0; i < n; ++i) {
    Node& node = nodes[i];
    pushed[i] = node.H + (node.parent == kNoNode ? glm::vec3(0.0f) : pushed[node.parent]);
    if (!node.is_leaf()) continue;
    glm::vec3 B = node.Be + node.rho * pushed[i];
    change = std::max(change, std::fabs(luminance(B) - luminance(node.B)));
    largest = std::max(largest, luminance(B));
    node.B = B;
  }
  for (std::size_t i = n; i-- > 0;) {
    Node& node = nodes[i];
    if (!node.is_leaf()) node.B = area_B[i] / node.area;
    if (node.parent != kNoNode) area_B[node.parent] += node.area * node.B;
  }
  return {change, largest};
}

}  // namespace

void index_links(std::vector<WorkLink>& links, std::size_t node_count, std::vector<std::uint32_t>& offsets) {
  std::sort(links.begin(), links.end(), [](const WorkLink& a, const WorkLink& b) {
    return a.link.receiver != b.link.receiver ? a.link.receiver < b.link.receiver : a.link.sender < b.link.sender;
  });
  offsets.assign(node_count + 1, 0);
  for (const WorkLink& w : links) ++offsets[w.link.receiver + 1];
  for (std::size_t i = 0; i < node_count; ++i) offsets[i + 1] += offsets[i];
}

int solve_links(SolverState& state, const std::vector<WorkLink>& links, const std::vector<std::uint32_t>& offsets,
                double tolerance, int max_sweeps, const scene::Progress& progress) {
  std::vector<Node>& nodes = state.solution.nodes;
  std::vector<glm::vec3> pushed, area_B;
  int sweeps = 0;
  while (sweeps < max_sweeps && !progress.cancelled()) {
    gather(nodes, links, offsets);
    auto [change, largest] = push_pull(nodes, pushed, area_B);
    ++sweeps;
    if (!(change > tolerance * largest)) break;
  }
  return sweeps;
}

}  // namespace thrifty::solver
