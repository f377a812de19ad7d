#pragma once
/// Renders an image from a scene and its radiosity solution with the method the settings name:
/// thrifty (paper section 2), brute (every sender resampled), radiosity (Gouraud over the leaf mesh),
/// path (Monte Carlo reference, which needs no solution).
#include <memory>
#include <optional>
#include <string>

#include "gather/final_gather/costs.h"
#include "gather/image/image.h"
#include "lang/scene/progress.h"
#include "lang/scene/scene.h"
#include "lang/scene/statistics.h"
#include "solver/input_geometry.h"
#include "solver/solution.h"

namespace thrifty::gather {

class SenderListCache;  // gather/final_gather/sender_list_cache.h
/// What the renders of one solution share (docs/gather.md, "Reuse across renders"): the final gather's sender
/// lists, which depend on the solution and the gather settings but not on the camera. The caller keeps it beside
/// the solution, hands it to every render from that solution (the frames of a camera path, the cameras of
/// --camera all), and clears it when the solution changes. Images are the same bit for bit with or without it.
/// One render at a time.
class RenderReuse {
 public:
  RenderReuse();
  ~RenderReuse();
  RenderReuse(RenderReuse&&) noexcept;
  RenderReuse& operator=(RenderReuse&&) noexcept;

  /// Forgets everything (a new solution).
  void clear();
  SenderListCache& lists();

 private:
  std::unique_ptr<SenderListCache> lists_;
};

/// What a render counted and timed: plain values, reduced once by render(); add_to_statistics() puts them into
/// the statistics bag under the keys docs/rendering.md and docs/gather.md name.
struct RenderFigures {
  int width = 0, height = 0;               ///< image size, pixels
  bool error = false;                      ///< the render could not start
  double primary_rays = 0.0;               ///< camera rays (pixels x samples per pixel)
  double seconds = 0.0;                    ///< wall seconds of the whole render
  /// Mean samples per shading point (pixel sample), the paper's Table 1 counts; 0 for path and radiosity.
  double visibility_per_point = 0.0, form_factor_per_point = 0.0;

  /// Method path's figures.
  struct Path {
    double samples = 0.0;            ///< paths traced in all
    double samples_per_pixel = 0.0;  ///< gather.path_samples
    double emitters = 0.0;           ///< emitting triangles the light sampler chooses from
  };
  std::optional<Path> path;                ///< method path

  /// The figures of methods thrifty and brute.
  struct Gather {
    double visible_seconds = 0.0;          ///< the visible-triangle pass
    PreparationFigures preparation;
    PointTimes points;
    double vis_per_pixel = 0.0, ff_per_pixel = 0.0;  ///< mean samples per pixel
    bool coherent = false;                 ///< image-space coherence ran: the three figures below hold
    double coherence_blocks = 0.0, coherence_coherent_blocks = 0.0, coherence_evaluated_fraction = 0.0;
  };
  std::optional<Gather> gather;            ///< methods thrifty and brute
};

/// What a render produces besides the image.
struct RenderOutput {
  Image image;                   ///< radiance, linear
  Image sample_counts;           ///< red: visibility samples, green: form-factor samples per pixel, divided by N
  std::optional<Image> mesh;     ///< the leaf mesh drawn as a wireframe over the radiosity image, if asked for
  std::string error;             ///< empty on success; else why nothing (or only a black image) was rendered
  RenderFigures figures;         ///< counts and timings
};

struct RenderRequest {
  const scene::Scene* scene = nullptr;
  scene::Settings settings;                        ///< resolved (variant and --set applied)
  const solver::InputGeometry* geometry = nullptr;
  const solver::Solution* solution = nullptr;      ///< may be null for method path
  bool want_mesh = false;
  const scene::Camera* camera = nullptr;           ///< the camera to render from; null: scene->camera
  RenderReuse* reuse = nullptr;                    ///< what earlier renders of this solution left; may be null
  /// The processes of one job that share the final gather's preparation (mpirun); null: this one prepares it all.
  PreparationExchange* exchange = nullptr;
};

/// Renders with settings.gather.method. Deterministic per pixel whatever the thread count (threads are set by
/// the caller's TBB arena). Stops early, leaving the image incomplete, if progress.cancelled().
RenderOutput render(const RenderRequest& request, scene::Progress& progress);

/// Puts a render's figures into `stats` under "image.*", "path.*", "gather.*" and "time.gather.*".
void add_to_statistics(const RenderFigures& figures, scene::Statistics& stats);

/// render(), then add_to_statistics(output.figures, stats): for callers that keep a statistics bag.
RenderOutput render(const RenderRequest& request, scene::Statistics& stats, scene::Progress& progress);

}  // namespace thrifty::gather
