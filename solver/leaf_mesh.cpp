#include "solver/leaf_mesh.h"

namespace thrifty::solver {

LeafMesh build_leaf_mesh(SolverState& state) {
  LeafMesh mesh;
  const std::vector<Node>& nodes = state.solution.nodes;
  for (NodeId id = 0; id < nodes.size(); ++id) {
    const Node& n = nodes[id];
    if (n.kind != NodeKind::surface || !n.is_leaf()) continue;
    for (int k = 0; k < 3; ++k) {
      mesh.indices.push_back(static_cast<std::uint32_t>(mesh.positions.size()));
      mesh.positions.push_back(n.corner[k]);
      mesh.vertex_B.push_back(n.B);
    }
    mesh.element.push_back(id);
  }
  return mesh;
}

}  // namespace thrifty::solver
