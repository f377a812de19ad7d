// `thrifty solve`: parse -> settings -> input geometry -> solve (or take it from the cache) -> the solution file.
#include <tbb/global_control.h>
#include <unistd.h>

#include <optional>

#include "gather/cli/atomic_file.h"
#include "gather/cli/commands.h"
#include "gather/cli/interrupt.h"
#include "gather/cli/output_names.h"
#include "gather/cli/render_report.h"
#include "gather/cli/scene_setup.h"
#include "gather/cli/solution_store.h"

namespace thrifty::cli {
namespace {

std::string solution_path_for(const RenderOptions& options, const scene::Settings& s) {
  return options.output.empty() ? without_extension(s.image.output) + ".sol" : options.output;
}

std::string solve_summary(const std::string& path, const scene::Statistics& stats, double seconds) {
  bool loaded = stats.get("radiosity.loaded") > 0;
  return "thrifty: wrote " + path + format(" (%.0f bytes", stats.get("solution.file_bytes")) +
         format("; %.0f nodes", stats.get("solution.nodes")) + format(", %.0f links", stats.get("solution.links")) +
         format(", %.0f leaf triangles)", stats.get("solution.leaf_triangles")) + format(" in %.2f s: ", seconds) +
         (loaded ? format("solution loaded from the cache %.2f s", stats.get("time.solution.load"))
                 : format("radiosity solved %.2f s", stats.get("time.radiosity"))) +
         format(", writing %.2f s.\n", stats.get("time.solution.save"));
}

}  // namespace

int run_solve(const RenderOptions& options) {
  scene::Stopwatch run_clock;
  ConsoleProgress progress(options.quiet, ::isatty(STDERR_FILENO) == 1);
  InterruptGuard guard(progress);
  double parse_seconds = 0.0;
  std::optional<lang::ParseResult> parsed = load_scene(options, progress, parse_seconds);
  if (progress.cancelled()) return print_error("interrupted"), kExitInterrupted;
  if (!parsed) return kExitBadInput;
  const scene::Scene& scene = parsed->scene;
  if (scene.triangle_count() == 0)
    return print_error(options.scene_file + ": the scene has no triangles to solve"), kExitBadInput;
  std::string error;
  auto variants = select_variants(scene, options.variant, error);
  if (!variants) return print_error(error), kExitBadInput;
  std::optional<scene::Settings> settings = settings_in_force(scene, variants->front(), options, error);
  if (!settings) return print_error(error), kExitBadInput;
  const std::string path = solution_path_for(options, *settings);
  if (auto bad = check_output_path(path, false)) return print_error(*bad), kExitBadInput;
  if (!settings->solution_cache.empty())
    if (auto bad = prepare_cache_folder(settings->solution_cache)) return print_error(*bad), kExitBadInput;
  std::optional<tbb::global_control> limit;
  if (settings->threads > 0)
    limit.emplace(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(settings->threads));
  scene::Diagnostics diagnostics;
  solver::InputGeometry geometry = solver::build_input_geometry(scene, diagnostics);
  if (!diagnostics.items.empty()) progress.message(diagnostics.format_all());
  if (diagnostics.has_errors()) return kExitBadInput;
  HeldSolution held;
  scene::Statistics stats;
  if (!obtain_solution(*settings, geometry, held, stats, progress) || progress.cancelled())
    return print_error("interrupted"), kExitInterrupted;
  if (auto e = save_solution_file(path, held)) return print_error(*e), kExitInternal;
  if (!options.quiet) progress.message(solve_summary(path, held.stats, run_clock.seconds()));
  return kExitOk;
}

}  // namespace thrifty::cli
