#include "solver/leaf_mesh.h"

#include <cmath>
#include <cstring>
#include <unordered_map>
#include <unordered_set>

#include <glm/geometric.hpp>
#include <tbb/parallel_for.h>

#include "solver/hierarchy.h"

namespace thrifty::solver {
namespace {

// A point of one input mesh. Midpoints are computed as 0.5f * (a + b) from identical corners on both sides of a
// shared edge, so equal points compare equal bit for bit.
struct MeshPoint {
  std::uint32_t mesh;
  glm::vec3 p;
  bool operator==(const MeshPoint& o) const { return mesh == o.mesh && p == o.p; }
};

struct MeshPointHash {
  std::size_t operator()(const MeshPoint& k) const {
    std::uint32_t b[4] = {k.mesh, 0, 0, 0};
    std::memcpy(&b[1], &k.p, sizeof(glm::vec3));
    std::size_t h = 1469598103934665603ull;
    for (std::uint32_t x : b) h = (h ^ x) * 1099511628211ull;
    return h;
  }
};

using PointSet = std::unordered_set<MeshPoint, MeshPointHash>;

std::uint32_t mesh_of(const SolverState& state, const Node& n) {
  return state.geometry.triangles[n.input_triangle].mesh;
}

PointSet leaf_corners(const SolverState& state) {
  PointSet set;
  for (const Node& n : state.solution.nodes)
    if (n.kind == NodeKind::surface && n.is_leaf())
      for (const glm::vec3& c : n.corner) set.insert({mesh_of(state, n), c});
  return set;
}

// docs/solver.md S5 (1): a leaf whose edge carries a neighbour's vertex at a quarter point has a neighbour two
// levels finer; split it until edge neighbours differ by at most one level.
// The leaves are tested in parallel against this sweep's corners; split_surfaces numbers their children as the
// serial loop over the nodes in id order did.
void balance(SolverState& state) {
  for (bool changed = true; changed;) {
    PointSet corners = leaf_corners(state);
    const std::size_t count = state.solution.nodes.size();
    std::vector<NodeId> targets(count, kNoNode);
    tbb::parallel_for(std::size_t(0), count, [&](std::size_t id) {
      const Node& n = state.solution.nodes[id];
      if (n.kind != NodeKind::surface || !n.is_leaf()) return;
      std::uint32_t mesh = mesh_of(state, n);
      // A quarter point that rounds onto its half-edge's own ends (an edge too short for single precision, as in
      // a CSG sliver) marks no finer neighbour; counting it would split the leaf, and its children, without end.
      auto hanging = [&](glm::vec3 a, glm::vec3 b) {
        const glm::vec3 q = 0.5f * (a + b);
        return q != a && q != b && corners.count({mesh, q}) > 0;
      };
      bool split = false;
      for (int e = 0; e < 3 && !split; ++e) {
        glm::vec3 a = n.corner[e], b = n.corner[(e + 1) % 3], m = 0.5f * (a + b);
        split = hanging(a, m) || hanging(m, b);
      }
      if (split) targets[id] = static_cast<NodeId>(id);
    });
    split_surfaces(state, targets);
    changed = state.solution.nodes.size() > count;
    tbb::parallel_for(std::size_t(0), count, [&](std::size_t id) {
      if (targets[id] == kNoNode) return;
      const Node& parent = state.solution.nodes[id];
      for (std::uint32_t k = 0; k < 4; ++k) {
        Node& child = state.solution.nodes[parent.first_child + k];
        child.B = parent.B;  // a balancing split carries no new light: the leaf's radiosity is kept
        child.H = glm::vec3(0.0f);
      }
    });
  }
}

struct Builder {
  const SolverState& state;
  LeafMesh mesh;
  std::unordered_map<MeshPoint, std::vector<std::pair<glm::vec3, std::uint32_t>>, MeshPointHash> vertices;
  std::vector<glm::vec3> weighted_B;
  std::vector<float> weight;

  // Vertices are shared only between triangles of one mesh whose planes agree (normals within ~1e-3).
  std::uint32_t vertex(std::uint32_t mesh_id, glm::vec3 p, glm::vec3 normal) {
    auto& list = vertices[{mesh_id, p}];
    for (auto& [n, v] : list)
      if (glm::dot(n, normal) > 0.999999f) return v;
    auto v = static_cast<std::uint32_t>(mesh.positions.size());
    mesh.positions.push_back(p);
    weighted_B.emplace_back(0.0f);
    weight.push_back(0.0f);
    list.emplace_back(normal, v);
    return v;
  }

  void triangle(NodeId leaf, glm::vec3 a, glm::vec3 b, glm::vec3 c) {
    const Node& n = state.solution.nodes[leaf];
    std::uint32_t m = mesh_of(state, n);
    float area = 0.5f * glm::length(glm::cross(b - a, c - a));
    for (glm::vec3 p : {a, b, c}) {
      std::uint32_t v = vertex(m, p, n.normal);
      mesh.indices.push_back(v);
      weighted_B[v] += area * n.B;
      weight[v] += area;
    }
    mesh.element.push_back(leaf);
    mesh.front_only.push_back(state.geometry.triangles[n.input_triangle].twin != kNoTwin ? 1 : 0);
  }

  // docs/solver.md S5 (2): red-green closure of a leaf with hanging midpoints on some of its edges.
  void leaf(NodeId id, const PointSet& corners) {
    const Node& n = state.solution.nodes[id];
    std::uint32_t m = mesh_of(state, n);
    glm::vec3 p[3] = {n.corner[0], n.corner[1], n.corner[2]}, mid[3];
    bool hang[3];
    int count = 0;
    for (int e = 0; e < 3; ++e) {
      mid[e] = 0.5f * (p[e] + p[(e + 1) % 3]);
      hang[e] = corners.count({m, mid[e]}) > 0;
      count += hang[e] ? 1 : 0;
    }
    if (count == 0) return triangle(id, p[0], p[1], p[2]);
    if (count == 3) {
      triangle(id, p[0], mid[0], mid[2]);
      triangle(id, mid[0], p[1], mid[1]);
      triangle(id, mid[2], mid[1], p[2]);
      return triangle(id, mid[1], mid[2], mid[0]);
    }
    // Rotate so that edge 0 hangs (one hanging edge) or edge 2 is the only whole edge (two hanging edges).
    int r = 0;
    if (count == 1) r = hang[0] ? 0 : hang[1] ? 1 : 2;
    else r = !hang[2] ? 0 : !hang[0] ? 1 : 2;
    glm::vec3 q0 = p[r], q1 = p[(r + 1) % 3], q2 = p[(r + 2) % 3], m0 = mid[r], m1 = mid[(r + 1) % 3];
    if (count == 1) {
      triangle(id, q0, m0, q2);
      return triangle(id, m0, q1, q2);
    }
    triangle(id, q0, m0, m1);
    triangle(id, m0, q1, m1);
    triangle(id, q0, m1, q2);
  }
};

}  // namespace

LeafMesh build_leaf_mesh(SolverState& state) {
  balance(state);
  PointSet corners = leaf_corners(state);
  Builder builder{state, {}, {}, {}, {}};
  const std::vector<Node>& nodes = state.solution.nodes;
  for (NodeId id = 0; id < nodes.size(); ++id)
    if (nodes[id].kind == NodeKind::surface && nodes[id].is_leaf()) builder.leaf(id, corners);
  LeafMesh mesh = std::move(builder.mesh);
  mesh.vertex_B.resize(mesh.positions.size());
  for (std::size_t v = 0; v < mesh.positions.size(); ++v)
    mesh.vertex_B[v] = builder.weight[v] > 0.0f ? builder.weighted_B[v] / builder.weight[v] : glm::vec3(0.0f);
  return mesh;
}

}  // namespace thrifty::solver
