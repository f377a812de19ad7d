#pragma once
/// Renders an image from a scene and its radiosity solution with the method the settings name:
/// thrifty (paper section 2), brute (every sender resampled), radiosity (Gouraud over the leaf mesh),
/// path (Monte Carlo reference, which needs no solution).
#include <optional>
#include <string>

#include "gather/image/image.h"
#include "lang/scene/progress.h"
#include "lang/scene/scene.h"
#include "lang/scene/statistics.h"
#include "solver/input_geometry.h"
#include "solver/solution.h"

namespace thrifty::gather {

/// What a render produces besides the image.
struct RenderOutput {
  Image image;                   ///< radiance, linear
  Image sample_counts;           ///< red: visibility samples, green: form-factor samples per pixel, divided by N
  std::optional<Image> mesh;     ///< the leaf mesh drawn as a wireframe over the radiosity image, if asked for
  std::string error;             ///< empty on success; else why nothing (or only a black image) was rendered
};

struct RenderRequest {
  const scene::Scene* scene = nullptr;
  scene::Settings settings;                        ///< resolved (variant and --set applied)
  const solver::InputGeometry* geometry = nullptr;
  const solver::Solution* solution = nullptr;      ///< may be null for method path
  bool want_mesh = false;
};

/// Renders with settings.gather.method. Deterministic per pixel whatever the thread count (threads are set by
/// the caller's TBB arena). Fills `stats` under "gather.*" and "time.gather.*". Stops early, leaving the image
/// incomplete, if progress.cancelled().
RenderOutput render(const RenderRequest& request, scene::Statistics& stats, scene::Progress& progress);

}  // namespace thrifty::gather
