#pragma once
/// Link refinement (paper section 2; docs/solver.md S3): the oracle, the choice of the side to split, and new
/// links with their estimates. Parallel and deterministic: decisions read only the current nodes and links;
/// nodes are added from the calling thread, in link order.
#include <cstdint>
#include <vector>

#include "lang/scene/progress.h"
#include "solver/ordered.h"
#include "solver/solver_state.h"

namespace thrifty::solver {

/// A link while the solver works on it.
struct WorkLink {
  Link link;
  bool has_visibility = false;  ///< V and partial are estimated
  std::uint16_t blocked = 0;    ///< VisibilityEstimate::blocked of its rays, for the passes over the final links
};

/// Links in the solver's hands: sized without a serial initialisation, then filled by parallel tasks.
using WorkLinks = std::vector<WorkLink, FillLater<WorkLink>>;

struct RefineCounters {
  std::uint64_t shadow_rays = 0;
  std::uint64_t splits = 0;          ///< links replaced by finer ones
  double visibility_seconds = 0.0;   ///< time spent tracing shadow rays
  bool over_budget = false;          ///< refinement stopped at the link budget (refine.cpp)
};

/// The links refinement starts from: one self-link of the root cluster (clustering on), or every pair of input
/// triangles that can exchange light (clustering off; quadratic in the triangle count).
WorkLinks initial_links(const SolverState& state);

/// One refinement round with the current B: every link is tested by the oracle and split, recursively, until
/// each remaining link passes it or can no longer be split. Every link left has its visibility estimated.
void refine_round(SolverState& state, WorkLinks& links, RefineCounters& counters,
                  const scene::Progress& progress);

}  // namespace thrifty::solver
