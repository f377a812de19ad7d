#pragma once
/// What the solver's stages share while a solution is computed (internal to solver/; not read by the gather).
/// Built and mutated from the calling thread; the parallel phases only read it.
#include <algorithm>
#include <array>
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
  std::uint8_t level = 0;     ///< surface: depth below its input triangle (0 at the quadtree root)
  glm::vec3 emitted{0.0f};          ///< cluster: sum of A * Be over its emitting members (W per channel)
  float emitting_area = 0.0f;       ///< cluster: area of its emitting members
  glm::vec3 emitter_centre{0.0f};   ///< cluster: area-weighted centroid of its emitting members
  float emitter_radius = 0.0f;      ///< cluster: bounding sphere of its emitting members about emitter_centre
};

/// A cluster's front-facing projected area towards unit direction d (the members that face d), from its six
/// facing area vectors (SolverState::facing).
inline float facing_area(const std::array<glm::vec3, 6>& facing, glm::vec3 d) {
  float area = 0.0f;
  for (const glm::vec3& a : facing) area += std::max(0.0f, a.x * d.x + a.y * d.y + a.z * d.z);
  return area;
}

/// A cluster member as the visibility samples it (visibility.cpp), stored in cluster_members order: a cluster's
/// members lie side by side, and a sample reads one record instead of cluster_members and the input triangle.
struct MemberSample {
  glm::vec3 p[3];
  glm::vec3 normal;
  float pull = 0.0f;            ///< how far sample points are pulled towards the centroid (visibility.cpp)
  std::uint32_t triangle = 0;   ///< the input triangle
};

struct SolverState {
  const InputGeometry& geometry;
  const scene::RadiositySettings& settings;
  std::uint64_t seed = 0;
  Solution& solution;
  std::vector<NodeExtra> extra;    ///< per node
  std::vector<double> member_cdf;  ///< cumulative input-triangle area along cluster_members, size members + 1
  double threshold = 0.0;          ///< refinement threshold on the oracle's power estimate (docs/solver.md S3)
  /// Per node of the built hierarchy (before any split; only clusters filled): the area vectors sum A n of the
  /// members whose normal's largest component is +x, -x, +y, -y, +z, -z. A cluster's front-facing projected area
  /// towards unit d is about sum over the six of max(0, a . d): exact for a box along the axes (facing_area()).
  std::vector<std::array<glm::vec3, 6>> facing;
  /// Per entry of solution.cluster_members (prepare_member_samples, visibility.h); empty: read the triangles.
  std::vector<MemberSample> member_samples{};
};

}  // namespace thrifty::solver
