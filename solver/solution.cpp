#include "solver/solution.h"

#include <algorithm>

#include <glm/geometric.hpp>

namespace thrifty::solver {
namespace {

// The smallest barycentric coordinate of p (in the triangle's plane) in surface node n: >= 0 inside.
float inside_margin(const Node& n, glm::vec3 p) {
  const glm::vec3 normal = glm::cross(n.corner[1] - n.corner[0], n.corner[2] - n.corner[0]);
  const float twice_area = glm::dot(normal, normal);
  if (!(twice_area > 0.0f)) return -1.0f;
  float margin = 1.0f;
  for (int i = 0; i < 3; ++i) {
    const glm::vec3 e = n.corner[(i + 1) % 3] - n.corner[i];
    margin = std::min(margin, glm::dot(glm::cross(e, p - n.corner[i]), normal) / twice_area);
  }
  return margin;
}

}  // namespace

NodeId leaf_containing(const Solution& solution, NodeId id, glm::vec3 p) {
  while (!solution.nodes[id].is_leaf()) {
    const Node& n = solution.nodes[id];
    NodeId best = n.first_child;
    float best_margin = -2.0f;
    for (std::uint32_t c = 0; c < n.child_count; ++c) {
      const float m = inside_margin(solution.nodes[n.first_child + c], p);
      if (m > best_margin) best_margin = m, best = n.first_child + c;
    }
    id = best;
  }
  return id;
}

}  // namespace thrifty::solver
