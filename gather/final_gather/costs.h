#pragma once
/// The plain records the final gather shares with its callers: what a shading point cost, the seconds a thread
/// spent, and a receiving point. Kept apart from the facade so that no module includes final_gather.h for a type.
#include <glm/vec3.hpp>

namespace thrifty::gather {

/// What one shading point cost, as the paper counts it (Table 1).
struct SampleCounts {
  double visibility = 0.0;   ///< shadow rays traced
  double form_factor = 0.0;  ///< form-factor kernel or analytic evaluations
};

/// Seconds spent, per thread.
struct GatherTimers {
  double visibility = 0.0;
  double form_factor = 0.0;
};

/// A receiving point.
struct ReceiverPoint {
  glm::vec3 x{0.0f};
  glm::vec3 n{0.0f, 0.0f, 1.0f};  ///< front normal
  bool two_sided = false;          ///< receives on both sides
};

}  // namespace thrifty::gather
