#pragma once
/// The leaves of the surface quadtrees as a conforming triangle mesh (docs/solver.md S5): balanced to one level
/// between edge neighbours, red-green split at hanging vertices, vertices shared only between coplanar triangles
/// of one input mesh.
#include "solver/solver_state.h"

namespace thrifty::solver {

/// Balances the quadtrees (adds surface nodes, B and H copied from the parent), then builds the mesh.
/// Not thread-safe with anything else touching `state`.
LeafMesh build_leaf_mesh(SolverState& state);

}  // namespace thrifty::solver
