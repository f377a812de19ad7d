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

// A surface node's children are its midpoint split (hierarchy.cpp): child 0, 1, 2 hold the corners p0, p1, p2
// (where that corner's barycentric coordinate is at least 1/2), child 3 the middle, with corners (m12, m20, m01).
// So the descent needs the barycentric coordinates of p once and then only halves and shifts them.
NodeId leaf_containing(const Solution& solution, NodeId id, glm::vec3 p) {
  const Node& top = solution.nodes[id];
  if (top.is_leaf()) return id;
  const glm::vec3 n = glm::cross(top.corner[1] - top.corner[0], top.corner[2] - top.corner[0]);
  const float nn = glm::dot(n, n);
  if (!(nn > 0.0f)) return id;
  float b[3];
  for (int i = 0; i < 3; ++i)
    b[i] = glm::dot(glm::cross(top.corner[(i + 2) % 3] - top.corner[(i + 1) % 3], p - top.corner[(i + 1) % 3]), n) / nn;
  while (!solution.nodes[id].is_leaf()) {
    const Node& node = solution.nodes[id];
    if (node.child_count != 4) {  // not a midpoint split: the child that holds p best
      NodeId best = node.first_child;
      float best_margin = -2.0f;
      for (std::uint32_t c = 0; c < node.child_count; ++c) {
        const float m = inside_margin(solution.nodes[node.first_child + c], p);
        if (m > best_margin) best_margin = m, best = node.first_child + c;
      }
      return leaf_containing(solution, best, p);
    }
    int k = 3;
    for (int i = 0; i < 3; ++i)
      if (b[i] >= 0.5f) k = i;
    if (k < 3) {
      for (int i = 0; i < 3; ++i) b[i] = i == k ? 2.0f * b[i] - 1.0f : 2.0f * b[i];
    } else {
      for (float& x : b) x = 1.0f - 2.0f * x;
    }
    id = node.first_child + static_cast<NodeId>(k);
  }
  return id;
}

}  // namespace thrifty::solver
