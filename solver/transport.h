#pragma once
/// Light transport over a fixed set of links (paper section 2; docs/solver.md S3): gather, push-pull, and Jacobi
/// sweeps until B settles. Parallel over receivers with a fixed summation order: deterministic.
#include <cstdint>
#include <vector>

#include "lang/scene/progress.h"
#include "solver/closure.h"
#include "solver/refine.h"
#include "solver/seen_parts.h"
#include "solver/solver_state.h"

namespace thrifty::solver {

/// Sorts the links by (receiver, sender) and sets offsets (size nodes + 1): node i's links are
/// links[offsets[i], offsets[i + 1]).
void index_links(WorkLinks& links, std::size_t node_count, std::vector<std::uint32_t>& offsets);

/// Repeats gather and push-pull until the largest change of a leaf's Y(B) falls below `tolerance` times the
/// largest leaf Y(B), or `max_sweeps` is reached. Updates Node::H (gathered at each node's level) and Node::B.
/// A cluster's links reach each input triangle inside with that triangle's own cosine. A link with seen parts
/// (`seen`, same order as `links`; may be empty) carries the B of the leaves its receiver sees, not the mean.
/// With a closure (may be null), each leaf also takes the irradiance its links miss (Closure::missing_H).
/// Returns the number of sweeps.
int solve_links(SolverState& state, const WorkLinks& links, const std::vector<std::uint32_t>& offsets,
                const SeenParts& seen, const Closure* closure, double tolerance, int max_sweeps,
                const scene::Progress& progress);

/// Per node, the share of a leaf's view that its links account for: the irradiance they bring it, pushed down
/// and divided by its exposed share as solve_links() does, with every node's B set to 1 (green channel; 0 for every
/// node that is not a surface leaf). Leaves B and H as they were.
std::vector<float> linked_shares(SolverState& state, const WorkLinks& links, const std::vector<std::uint32_t>& offsets,
                                 const SeenParts& seen);

/// Sets every leaf's B back to its Be and every parent's to the area-weighted mean, H to 0: the start of a cold
/// solve. Serial.
void reset_to_emission(SolverState& state);

}  // namespace thrifty::solver
