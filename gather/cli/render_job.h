#pragma once
/// One render of `thrifty render`: the base or one variant, from resolved settings to the files it writes.
#include <cstdint>
#include <optional>
#include <string>

#include "gather/cli/console_progress.h"
#include "gather/cli/options.h"
#include "gather/cli/output_names.h"
#include "gather/cli/solution_store.h"
#include "gather/image/image.h"
#include "lang/scene/scene.h"
#include "lang/scene/statistics.h"
#include "solver/input_geometry.h"
#include "solver/solution.h"

namespace thrifty::cli {

struct RenderJob {
  const scene::Variant* variant = nullptr;  ///< null: the base settings
  scene::Settings settings;                 ///< in force: variant, --set, --seed, --threads applied
  OutputPaths paths;
  const scene::Camera* camera = nullptr;    ///< a named camera (--camera); null: the scene's default camera
  std::optional<double> clock;              ///< the frame's clock (--frames); unset: one picture

  /// "base" or the variant's name.
  std::string label() const { return variant ? variant->name : std::string("base"); }
  /// label(), then the camera's name if one was chosen: "fast / top".
  std::string full_label() const { return camera ? label() + " / " + camera->name : label(); }
};

/// What a finished job reports for the --variant all table and comparison sheet.
struct JobResult {
  int status = 0;                       ///< exit status; 0 if every file was written
  double seconds = 0.0;                 ///< radiosity (or its reuse) + gather + writing
  double visibility_per_point = 0.0;    ///< mean shadow rays per shading point
  double form_factor_per_point = 0.0;   ///< mean form-factor evaluations per shading point
  gather::Image image;                  ///< the rendered radiance, kept for the comparison sheet
};

/// Runs one job: obtain the solution (unless method path; from `held`, the cache folder or a solve), gather, then
/// write the image, the optional mesh and sample images, and the statistics, each atomically. Writes nothing if interrupted (status 130).
/// `shared` holds the figures of the whole run so far (parse, geometry, scene counts); `run_clock` times the run.
JobResult run_job(const RenderJob& job, const scene::Scene& scene, const solver::InputGeometry& geometry,
                  const RenderOptions& options, const scene::Statistics& shared, const scene::Stopwatch& run_clock,
                  HeldSolution& held, ConsoleProgress& progress);

}  // namespace thrifty::cli
