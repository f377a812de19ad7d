#pragma once
/// The solver's node tree (paper section 2; docs/solver.md S1): a median-split BVH of clusters over the input
/// triangles, each input triangle the root of a midpoint quadtree that grows during refinement.
/// Not thread-safe: nodes are only added from the calling thread, between the parallel phases.
#include "solver/solver_state.h"

namespace thrifty::solver {

/// Deepest quadtree level below an input triangle (a guard; min_area normally stops splitting much earlier).
inline constexpr int kMaxSurfaceLevel = 24;

/// Fills state.solution.nodes, root, cluster_members, triangle_root, and state.extra / member_cdf.
/// Every cluster's children are contiguous, and every child has a larger index than its parent.
void build_hierarchy(SolverState& state);

/// True if the node may be split: a cluster always, a surface while its children keep area >= min_area.
bool splittable(const SolverState& state, NodeId id);

/// Gives a surface node its four midpoint children (appended contiguously) unless it has them already.
void split_surface(SolverState& state, NodeId id);

/// The same as split_surface(state, targets[i]) for i = 0, 1, ... in turn (kNoNode entries skipped): the same
/// nodes get the same ids. The children are written in parallel. `targets` names nodes that exist already.
void split_surfaces(SolverState& state, const std::vector<NodeId>& targets);

/// The size compared to pick the side of a link to split: the area when both ends are surfaces, else the
/// bounding radius.
float node_size(const Node& node, bool compare_areas);

}  // namespace thrifty::solver
