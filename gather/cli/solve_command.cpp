// `thrifty solve` and `thrifty export`: parse -> settings -> input geometry -> the solution (from --solution, the
// cache or a solve) -> the solution file, or the lit leaf mesh.
#include <tbb/global_control.h>
#include <unistd.h>

#include <filesystem>
#include <functional>
#include <optional>

#include "export/lit_mesh.h"
#include "gather/cli/atomic_file.h"
#include "gather/cli/commands.h"
#include "gather/cli/interrupt.h"
#include "gather/cli/json_text.h"
#include "gather/cli/output_names.h"
#include "gather/cli/render_report.h"
#include "gather/cli/scene_setup.h"
#include "gather/cli/solution_store.h"

namespace thrifty::cli {
namespace {

// The output of a command from the settings in force, or an error message in `error`.
using OutputFor = std::function<std::string(const scene::Settings&, std::string& error)>;

// What solve and export share: the scene read, its settings, the output path checked, the input geometry built and
// the solution obtained. Returns the exit status (kExitOk to go on).
int obtain(const RenderOptions& options, const OutputFor& output_for, ConsoleProgress& progress,
           scene::Settings& settings, std::string& path, HeldSolution& held) {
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
  std::optional<scene::Settings> s = settings_in_force(scene, variants->front(), options, error);
  if (!s) return print_error(error), kExitBadInput;
  settings = *s;
  path = output_for(settings, error);
  if (path.empty()) return print_error(error), kExitBadInput;
  if (!settings.solution_cache.empty())
    if (auto bad = prepare_cache_folder(settings.solution_cache)) return print_error(*bad), kExitBadInput;
  std::optional<tbb::global_control> limit;
  if (settings.threads > 0)
    limit.emplace(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(settings.threads));
  scene::Diagnostics diagnostics;
  solver::InputGeometry geometry = solver::build_input_geometry(scene, diagnostics);
  if (!diagnostics.items.empty()) progress.message(diagnostics.format_all());
  if (diagnostics.has_errors()) return kExitBadInput;
  if (!options.solution.empty()) {
    solver::SolutionKey key = solver::solution_key(geometry, settings.radiosity, settings.seed);
    if (auto e = load_solution_file(options.solution, key, options.scene_file, held))
      return print_error(*e), kExitBadInput;
    return kExitOk;
  }
  scene::Statistics stats;
  if (!obtain_solution(settings, geometry, held, stats, progress) || progress.cancelled())
    return print_error("interrupted"), kExitInterrupted;
  return kExitOk;
}

std::string how_obtained(const scene::Statistics& stats) {
  if (stats.get("radiosity.loaded") > 0) return format("solution loaded %.2f s", stats.get("time.solution.load"));
  return format("radiosity solved %.2f s", stats.get("time.radiosity"));
}

// OUT.stats.json beside a solution file or a lit mesh, named after the whole file name: a solve's default name
// (image.output with .sol) shares its stem with the render's image, whose OUT.stats.json it would replace.
std::string statistics_path(const std::string& output) { return output + ".stats.json"; }

// The output and its statistics file must both be writable before any work.
std::optional<std::string> check_outputs(const std::string& path) {
  if (auto bad = check_output_path(path, false)) return bad;
  return check_output_path(statistics_path(path), false);
}

std::string counts(const scene::Statistics& stats) {
  return format("%.0f nodes", stats.get("solution.nodes")) + format(", %.0f links", stats.get("solution.links")) +
         format(", %.0f leaf triangles", stats.get("solution.leaf_triangles"));
}

}  // namespace

int run_solve(const RenderOptions& options) {
  scene::Stopwatch run_clock;
  ConsoleProgress progress(options.quiet, ::isatty(STDERR_FILENO) == 1);
  InterruptGuard guard(progress);
  OutputFor output_for = [&](const scene::Settings& s, std::string& error) {
    std::string path = options.output.empty() ? without_extension(s.image.output) + ".sol" : options.output;
    if (auto bad = check_outputs(path)) return (error = *bad), std::string();
    return path;
  };
  scene::Settings settings;
  std::string path;
  HeldSolution held;
  if (int status = obtain(options, output_for, progress, settings, path, held); status != kExitOk) return status;
  if (auto e = save_solution_file(path, held)) return print_error(*e), kExitInternal;
  scene::Statistics stats = held.stats;
  stats.set("time.total", run_clock.seconds());
  if (auto e = write_text_atomically(statistics_path(path), statistics_json(stats))) return print_error(*e), kExitInternal;
  if (!options.quiet)
    progress.message("thrifty: wrote " + path + format(" (%.0f bytes; ", held.stats.get("solution.file_bytes")) +
                     counts(held.stats) + format(") in %.2f s: ", run_clock.seconds()) +
                     (held.stats.get("radiosity.loaded") > 0 ? "solution loaded from the cache" : "radiosity solved") +
                     format(" %.2f s", held.stats.get(held.stats.get("radiosity.loaded") > 0 ? "time.solution.load"
                                                                                             : "time.radiosity")) +
                     format(", writing %.2f s.\n", held.stats.get("time.solution.save")));
  return kExitOk;
}

int run_export(const RenderOptions& options) {
  scene::Stopwatch run_clock;
  ConsoleProgress progress(options.quiet, ::isatty(STDERR_FILENO) == 1);
  InterruptGuard guard(progress);
  OutputFor output_for = [&](const scene::Settings& s, std::string& error) {
    std::string path = options.output.empty() ? without_extension(s.image.output) + ".ply" : options.output;
    if (!exporter::lit_mesh_format_for(path))
      return (error = "cannot export " + path + ": the extension must be .ply or .glb"), std::string();
    if (auto bad = check_outputs(path)) return (error = *bad), std::string();
    return path;
  };
  scene::Settings settings;
  std::string path;
  HeldSolution held;
  if (int status = obtain(options, output_for, progress, settings, path, held); status != kExitOk) return status;
  scene::Stopwatch export_clock;
  const exporter::LitMeshFormat format_of_path = *exporter::lit_mesh_format_for(path);
  auto write = [&](const std::string& temporary) {
    return exporter::write_lit_mesh(held.solution.leaf_mesh, settings.image.exposure, format_of_path, temporary);
  };
  if (auto e = write_atomically(path, write)) return print_error(*e), kExitInternal;
  const double export_seconds = export_clock.seconds();
  const solver::LeafMesh& m = held.solution.leaf_mesh;
  scene::Statistics stats = held.stats;
  stats.set("time.export", export_seconds);
  std::error_code ec;
  stats.set("export.file_bytes", static_cast<double>(std::filesystem::file_size(path, ec)));
  stats.set("export.vertices", static_cast<double>(m.positions.size()));
  stats.set("export.triangles", static_cast<double>(m.triangle_count()));
  stats.set("time.total", run_clock.seconds());
  if (auto e = write_text_atomically(statistics_path(path), statistics_json(stats))) return print_error(*e), kExitInternal;
  if (!options.quiet)
    progress.message("thrifty: wrote " + path + " (" + std::to_string(m.positions.size()) + " vertices, " +
                     std::to_string(m.triangle_count()) + " triangles) in " + format("%.2f s: ", run_clock.seconds()) +
                     how_obtained(held.stats) + format(", export %.2f s.\n", export_seconds));
  return kExitOk;
}

}  // namespace thrifty::cli
