#pragma once
/// What the solver's stages share while a solution is computed (internal to solver/; not read by the gather).
/// Built and mutated from the calling thread; the parallel phases only read it.
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "lang/numerics/luminance.h"
#include "lang/scene/settings.h"
#include "solver/input_geometry.h"
#include "solver/solution.h"

namespace thrifty::solver {

/// Luminance of a linear RGB triple (docs/notation.md), for scalar decisions: the numerics kernel's.
using numerics::luminance;

/// Per-node data beside the published Node, same index.
struct NodeExtra {
  glm::vec3 cone_axis{0.0f};  ///< mean front normal of the surfaces inside (unit, or zero if undefined)
  float cone_angle = 0.0f;    ///< half-angle of the normal cone about cone_axis, radians (pi: any direction)
  float area_vector = 0.0f;   ///< cluster: |sum of A n| over its members, along cone_axis (0 if undefined)
  std::uint8_t level = 0;     ///< surface: depth below its input triangle (0 at the quadtree root)
  glm::vec3 emitted{0.0f};          ///< cluster: sum of A * Be over its emitting members (W per channel)
  float emitting_area = 0.0f;       ///< cluster: area of its emitting members
  glm::vec3 emitter_centre{0.0f};   ///< cluster: area-weighted centroid of its emitting members
  float emitter_radius = 0.0f;      ///< cluster: bounding sphere of its emitting members about emitter_centre
};

struct SolverState {
  const InputGeometry& geometry;
  const scene::RadiositySettings& settings;
  std::uint64_t seed = 0;
  Solution& solution;
  std::vector<NodeExtra> extra;    ///< per node
  std::vector<double> member_cdf;  ///< cumulative input-triangle area along cluster_members, size members + 1
  double threshold = 0.0;          ///< refinement threshold on the oracle's power estimate (docs/solver.md S3)
};

}  // namespace thrifty::solver
