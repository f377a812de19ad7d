// `thrifty render`: parse -> settings -> checks up front -> input geometry -> per job: solve, gather, write.
#include <tbb/global_control.h>
#include <unistd.h>

#include <cstdio>
#include <optional>
#include <set>

#include "gather/cli/atomic_file.h"
#include "gather/cli/cluster.h"
#include "gather/cli/commands.h"
#include "gather/cli/comparison_sheet.h"
#include "gather/cli/interrupt.h"
#include "gather/cli/mpi_render.h"
#include "gather/cli/render_job.h"
#include "gather/cli/render_report.h"
#include "gather/cli/scene_setup.h"
#include "solver/input_geometry.h"

namespace thrifty::cli {
namespace {

std::string variant_prefix(const scene::Variant* v) { return v ? "variant '" + v->name + "': " : std::string(); }

// Every file a job will write, with whether it is an image: the image, its statistics, and on request the mesh
// and sample images.
std::vector<std::pair<std::string, bool>> files_of(const RenderJob& job, const RenderOptions& options) {
  std::vector<std::pair<std::string, bool>> files{{job.paths.image, true}, {job.paths.stats, false}};
  if (options.mesh) files.emplace_back(job.paths.mesh, true);
  if (options.samples_image) files.emplace_back(job.paths.samples, true);
  return files;
}

// Tiles (--tile, mpirun) need a render whose pixels do not depend on their neighbours' tiles, and a band of
// rows for every farm tile.
std::optional<std::string> refuse_split(const scene::Settings& s, const RenderOptions& options) {
  const bool split = options.tile_count > 0 || cluster::size() > 1;
  const bool gathers = s.gather.method == scene::GatherMethod::thrifty || s.gather.method == scene::GatherMethod::brute;
  if (split && gathers && s.gather.coherence > 0)
    return std::string("gather.coherence interpolates across the whole image and does not split into tiles yet; ") +
           "render it in one process, or set gather.coherence=0";
  if (options.tile_count > s.image.height)
    return "--tile " + std::to_string(options.tile_index) + "/" + std::to_string(options.tile_count) +
           ": the image has only " + std::to_string(s.image.height) + " rows, and each tile is a band of rows; " +
           "split it into at most " + std::to_string(s.image.height) + " tiles";
  return std::nullopt;
}

// Resolves every job's settings and output paths (with the frame's number last), refusing bad ones before any
// work starts: every file any job writes must be writable and written by that job only.
std::optional<std::vector<RenderJob>> plan_jobs(const scene::Scene& scene, const RenderOptions& options,
                                                const std::string& frame_suffix, std::string& error) {
  auto variants = select_variants(scene, options.variant, error);
  if (!variants) return std::nullopt;
  auto cameras = select_cameras(scene, options.camera, error);
  if (!cameras) return std::nullopt;
  std::vector<RenderJob> jobs;
  std::set<std::string> written;
  // Variants outside, cameras inside: the cameras of one variant share its solution, solved once.
  for (const scene::Variant* v : *variants) {
    std::optional<scene::Settings> s = settings_in_force(scene, v, options, error);
    if (!s) return (error = variant_prefix(v) + error), std::nullopt;
    if (auto absurd = refuse_absurd(*s)) return (error = variant_prefix(v) + *absurd), std::nullopt;
    if (auto big = refuse_too_big(*s, options.mesh, options.samples_image))
      return (error = variant_prefix(v) + *big), std::nullopt;
    if (auto split = refuse_split(*s, options)) return (error = variant_prefix(v) + *split), std::nullopt;
    for (const scene::Camera* camera : *cameras) {
      std::string image = image_path_for(options.output, *s, v);
      if (camera) image = with_suffix(image, camera->name);
      if (!frame_suffix.empty()) image = with_suffix(image, frame_suffix);
      RenderJob job{v, *s, output_paths_for(image), camera, std::nullopt};
      for (const auto& [path, is_image] : files_of(job, options)) {
        if (auto bad = check_output_path(path, is_image)) return (error = variant_prefix(v) + *bad), std::nullopt;
        if (!written.insert(path).second)
          return (error = variant_prefix(v) + "writes '" + path + "' like an earlier render"), std::nullopt;
      }
      jobs.push_back(std::move(job));
    }
  }
  return jobs;
}

// The comparison sheet of --variant all: which render is the reference, and the files it writes.
struct SheetPlan {
  int reference = -1;
  SheetPaths paths;
};

std::optional<SheetPlan> plan_sheet(const std::vector<RenderJob>& jobs, const RenderOptions& options,
                                    std::string& error) {
  SheetPlan plan;
  std::optional<int> reference = reference_index(jobs, options.reference, jobs.front().settings.reference, error);
  if (!reference) return std::nullopt;
  plan.reference = *reference;
  plan.paths = sheet_paths_for(jobs);
  if (auto clash = sheet_collision(jobs, plan.paths, options)) return (error = *clash), std::nullopt;
  return plan;
}

scene::Statistics scene_figures(const scene::Scene& scene, double parse_seconds) {
  scene::Statistics stats;
  stats.set("time.parse", parse_seconds);
  stats.set("scene.objects", static_cast<double>(scene.meshes.size()));
  stats.set("scene.triangles", static_cast<double>(scene.triangle_count()));
  stats.set("scene.emitters", static_cast<double>(scene.emitters().size()));
  stats.set("scene.materials", static_cast<double>(scene.materials.size()));
  return stats;
}

int interrupted() {
  print_error("interrupted");
  return kExitInterrupted;
}

solver::InputGeometry input_geometry(const scene::Scene& scene, int threads, ConsoleProgress& progress,
                                     bool& has_errors) {
  std::optional<tbb::global_control> limit;
  if (threads > 0) limit.emplace(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));
  scene::Diagnostics diagnostics;
  solver::InputGeometry geometry = solver::build_input_geometry(scene, diagnostics);
  if (!diagnostics.items.empty()) progress.message(diagnostics.format_all());
  has_errors = diagnostics.has_errors();
  return geometry;
}

// Before any render: loads --solution and checks it against every job that uses a solution, and makes sure every
// cache folder can be used. Returns the refusal (exit status 2) or nullopt.
std::optional<std::string> prepare_solutions(const std::vector<RenderJob>& jobs, const solver::InputGeometry& geometry,
                                             const RenderOptions& options, HeldSolution& held) {
  for (const RenderJob& job : jobs) {
    if (job.settings.gather.method == scene::GatherMethod::path) continue;
    const scene::Settings& s = job.settings;
    if (!options.solution.empty()) {
      solver::SolutionKey key = solver::solution_key(geometry, s.radiosity, s.seed);
      if (!held.valid) {
        if (auto e = load_solution_file(options.solution, key, options.scene_file, held))
          return variant_prefix(job.variant) + *e;
      } else if (held.key != key) {
        return variant_prefix(job.variant) + options.solution + " was solved from other " +
               solver::differing_parts(held.key, key) + " than " + options.scene_file + " here";
      }
    } else if (!s.solution_cache.empty()) {
      if (auto e = prepare_cache_folder(s.solution_cache)) return variant_prefix(job.variant) + *e;
    }
  }
  return std::nullopt;
}

// Refuses a scene a render cannot start from; returns the message or nullopt. Warns of a scene without light.
std::optional<std::string> unrenderable(const scene::Scene& scene, const RenderOptions& options,
                                        ConsoleProgress* progress) {
  if (!scene.camera) return options.scene_file + ": the scene has no camera; a render needs one";
  if (scene.triangle_count() == 0) return options.scene_file + ": the scene has no triangles to render";
  if (progress && scene.emitters().empty())
    progress->message("thrifty: warning: " + options.scene_file + ": no object emits light; the image will be black\n");
  return std::nullopt;
}

// One frame of --frames (or the only picture): its clock and the suffix of its outputs.
struct Frame {
  std::optional<double> clock;  ///< unset: no --frames, clock 0
  std::string suffix;           ///< "0007", or empty
  int index = 0;
};

// The frames of --frames N, or of its --frame-range A:B (the same clocks and names as in the whole sequence).
std::vector<Frame> frames_of(const RenderOptions& options) {
  if (options.frames <= 0) return {Frame{}};
  std::vector<Frame> out;
  const int digits = std::max<int>(4, static_cast<int>(std::to_string(options.frames - 1).size()));
  const int first = options.frame_last >= 0 ? options.frame_first : 0;
  const int last = options.frame_last >= 0 ? options.frame_last : options.frames - 1;
  for (int i = first; i <= last; ++i) {
    double t = options.frames == 1 ? 0.0 : static_cast<double>(i) / (options.frames - 1);
    std::string number = std::to_string(i);
    out.push_back({options.clock_from + t * (options.clock_to - options.clock_from),
                   std::string(static_cast<std::size_t>(digits) - number.size(), '0') + number, i});
  }
  return out;
}

std::string frame_prefix(const Frame& f) {
  if (!f.clock) return "";
  char text[64];
  std::snprintf(text, sizeof text, "frame %d (clock %g): ", f.index, *f.clock);
  return text;
}

// --frames, before anything is rendered: every frame parses and plans its outputs, so that a mistake in any
// frame stops the run with nothing written. Returns the exit status (kExitOk to go on).
int check_every_frame(const RenderOptions& options, const std::vector<Frame>& frames, ConsoleProgress& progress) {
  for (const Frame& f : frames) {
    lang::ParseOptions parse{options.include_dirs, options.defines, &progress, f.clock};
    lang::ParseResult parsed = lang::parse_file(options.scene_file, parse);
    if (progress.cancelled()) return interrupted();
    if (!parsed.ok()) {
      print_error(frame_prefix(f) + "the scene has errors:");
      std::fputs(parsed.diagnostics.format_all().c_str(), stderr);
      return kExitBadInput;
    }
    std::string error;
    if (auto why = unrenderable(parsed.scene, options, nullptr))
      return print_error(frame_prefix(f) + *why), kExitBadInput;
    if (!plan_jobs(parsed.scene, options, f.suffix, error)) return print_error(frame_prefix(f) + error), kExitBadInput;
  }
  return kExitOk;
}

// Parses, plans and renders one frame (or the only picture); `held` carries the solution to the next frame.
int render_frame(const RenderOptions& options, const Frame& frame, const scene::Stopwatch& run_clock,
                 HeldSolution& held, ConsoleProgress& progress) {
  double parse_seconds = 0.0;
  std::optional<lang::ParseResult> parsed = load_scene(options, progress, parse_seconds, frame.clock);
  if (progress.cancelled()) return interrupted();
  if (!parsed) return kExitBadInput;
  const scene::Scene& scene = parsed->scene;
  if (auto why = unrenderable(scene, options, frame.index == 0 ? &progress : nullptr))
    return print_error(frame_prefix(frame) + *why), kExitBadInput;
  std::string error;
  std::optional<std::vector<RenderJob>> jobs = plan_jobs(scene, options, frame.suffix, error);
  if (!jobs) return print_error(frame_prefix(frame) + error), kExitBadInput;
  for (RenderJob& job : *jobs) job.clock = frame.clock;
  std::optional<SheetPlan> sheet;
  if (options.variant == "all" && !(sheet = plan_sheet(*jobs, options, error)))
    return print_error(error), kExitBadInput;
  scene::Statistics shared = scene_figures(scene, parse_seconds);
  if (frame.clock) shared.set("frame", frame.index), shared.set("clock", *frame.clock);
  scene::Stopwatch geometry_clock;
  bool geometry_errors = false;
  solver::InputGeometry geometry = input_geometry(scene, jobs->front().settings.threads, progress, geometry_errors);
  if (geometry_errors) return kExitBadInput;
  shared.set("time.geometry", geometry_clock.seconds());
  shared.set("input.triangles", static_cast<double>(geometry.triangles.size()));
  if (auto refused = prepare_solutions(*jobs, geometry, options, held))
    return print_error(frame_prefix(frame) + *refused), kExitBadInput;
  std::vector<JobResult> results;
  for (const RenderJob& job : *jobs) {
    results.push_back(run_job(job, scene, geometry, options, shared, run_clock, held, progress));
    if (results.back().status == kExitInterrupted) return interrupted();
    if (results.back().status != kExitOk) return results.back().status;
  }
  if (sheet && progress.cancelled()) return interrupted();
  std::optional<SheetOutcome> written;
  if (sheet) {
    written = write_comparison_sheet(options.scene_file, *jobs, results, sheet->reference, sheet->paths, progress);
    if (!written->error.empty()) return print_error(written->error), kExitInternal;
  }
  if (options.quiet) return kExitOk;
  std::vector<std::string> delta_e =
      written ? delta_e_column(written->entries, sheet->reference) : std::vector<std::string>();
  if (jobs->size() > 1) progress.message(variant_table(*jobs, results, delta_e));
  if (written) progress.message(written->summary);
  return kExitOk;
}

int run_render_here(const RenderOptions& options) {
  scene::Stopwatch run_clock;
  ConsoleProgress progress(options.quiet, ::isatty(STDERR_FILENO) == 1);
  InterruptGuard guard(progress);
  const std::vector<Frame> frames = frames_of(options);
  if (options.frames > 0)
    if (int status = check_every_frame(options, frames, progress); status != kExitOk) return status;
  HeldSolution held;
  for (const Frame& frame : frames)
    if (int status = render_frame(options, frame, run_clock, held, progress); status != kExitOk) return status;
  return kExitOk;
}

}  // namespace

// Under mpirun every rank starts here: rank 0 runs the command, the others serve it (gather/cli/mpi_render.h).
int run_render(const RenderOptions& options) {
  if (cluster::start() == 1) return run_render_here(options);
  int status = kExitOk;
  if (cluster::rank() != 0) {
    status = serve_renders(options);
  } else if (options.tile_count > 0) {
    print_error("'--tile' is for farm jobs, one process each; under mpirun the ranks share the tiles themselves");
    stop_every_rank(status = kExitBadInput);
  } else {
    try {
      status = run_render_here(options);
    } catch (const std::exception& e) {
      // The other ranks wait in a collective call that will never come: end the whole job.
      print_error(std::string("internal error: ") + e.what());
      cluster::abort_all(kExitInternal);
    }
    stop_every_rank(status);
  }
  cluster::finish();
  return status;
}

}  // namespace thrifty::cli
