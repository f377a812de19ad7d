#include "gather/cli/render_job.h"

#include <optional>

#include <tbb/global_control.h>

#include "gather/cli/atomic_file.h"
#include "gather/cli/cluster.h"
#include "gather/cli/commands.h"
#include "gather/cli/json_text.h"
#include "gather/cli/farm.h"
#include "gather/cli/mpi_render.h"
#include "gather/cli/render_report.h"
#include "gather/cli/scene_setup.h"
#include "gather/render.h"

namespace thrifty::cli {
namespace {

// Stages the image and the files beside it; returns an error message or nullopt.
std::optional<std::string> write_outputs(const RenderJob& job, const gather::RenderOutput& out,
                                         const RenderOptions& options, ConsoleProgress& progress,
                                         StagedFiles& files) {
  double exposure = job.settings.image.exposure;
  if (auto e = files.add_image(job.paths.image, out.image, exposure)) return e;
  if (options.mesh && out.mesh) {
    if (auto e = files.add_image(job.paths.mesh, *out.mesh, exposure)) return e;
  } else if (options.mesh) {
    progress.message("thrifty: warning: no mesh image for gather.method " +
                     std::string(scene::to_string(job.settings.gather.method)) + "\n");
  }
  if (options.samples_image && !out.sample_counts.pixels.empty())
    if (auto e = files.add_image(job.paths.samples, out.sample_counts, 1.0)) return e;
  return std::nullopt;
}

}  // namespace

JobResult run_job(const RenderJob& job, const scene::Scene& scene, const solver::InputGeometry& geometry,
                  const RenderOptions& options, const scene::Statistics& shared, const scene::Stopwatch& run_clock,
                  HeldSolution& held, ConsoleProgress& progress) {
  JobResult result;
  scene::Stopwatch clock;
  scene::Statistics stats = shared;
  std::optional<tbb::global_control> threads;
  if (job.settings.threads > 0)
    threads.emplace(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(job.settings.threads));
  stats.set("threads", job.settings.threads);
  // Under mpirun the other ranks read the scene while rank 0 obtains the solution, then receive it.
  const bool every_rank = cluster::size() > 1;
  if (every_rank) announce_job(job);
  const solver::Solution* solution = nullptr;
  if (job.settings.gather.method != scene::GatherMethod::path)
    solution = obtain_solution(job.settings, geometry, held, stats, progress);
  if (every_rank) broadcast_solution(solution, held.key, progress.cancelled(), stats);
  if (progress.cancelled()) return {kExitInterrupted};
  gather::RenderRequest request{&scene, job.settings, &geometry, solution, options.mesh, job.camera};
  // The renders of one held solution share the final gather's sender lists (docs/gather.md, "Reuse across
  // renders"); a solution received from rank 0 is not the held one and renders without.
  if (solution == &held.solution) request.reuse = &held.reuse;
  if (options.tile_count > 0) return render_farm_tile(job, request, options, clock, progress);
  scene::Stopwatch gather_clock;
  gather::RenderOutput out;
  if (every_rank) {
    int status = kExitOk;
    out = render_on_every_rank(request, options.tile_size, stats, progress, status);
    if (status != kExitOk) return {status};
  } else {
    progress.begin("gather", 0);
    out = gather::render(request, progress);
    progress.end();
  }
  gather::add_to_statistics(out.figures, stats);
  stats.set("time.gather", gather_clock.seconds());
  if (progress.cancelled()) return {kExitInterrupted};
  if (!out.error.empty()) {
    // The scene was validated before; a render that still cannot start is the program's fault.
    print_error("cannot render: " + out.error);
    return {kExitInternal};
  }
  // The means per shading point, as render reduced them from the per-pixel counts.
  result.visibility_per_point = out.figures.visibility_per_point;
  result.form_factor_per_point = out.figures.form_factor_per_point;
  stats.set("samples.visibility_per_point", result.visibility_per_point);
  stats.set("samples.form_factor_per_point", result.form_factor_per_point);
  // Every file of the render goes to its temporary first and all are renamed at the end, so a failure (or a
  // Ctrl-C while writing) replaces none of them.
  scene::Stopwatch write_clock;
  StagedFiles files;
  if (auto e = write_outputs(job, out, options, progress, files)) {
    print_error(*e);
    return {kExitInternal};
  }
  stats.set("time.write", write_clock.seconds());
  stats.set("time.job", clock.seconds());
  stats.set("time.total", run_clock.seconds());
  if (auto e = files.add_text(job.paths.stats, statistics_json(stats))) {
    print_error(*e);
    return {kExitInternal};
  }
  if (progress.cancelled()) return {kExitInterrupted};
  if (auto e = files.commit()) {
    print_error(*e);
    return {kExitInternal};
  }
  result.seconds = clock.seconds();
  result.image = std::move(out.image);
  if (!options.quiet) progress.message(summary_paragraph(job, stats));
  return result;
}

}  // namespace thrifty::cli
