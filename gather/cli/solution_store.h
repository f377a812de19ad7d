#pragma once
/// Where a render's radiosity solution comes from: the one held from an earlier render of the same run, a
/// solution file (--solution), the cache folder (--cache, radiosity.cache), or a solve. Single-threaded; the solve
/// itself runs on the caller's TBB arena.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "gather/cli/console_progress.h"
#include "gather/render.h"
#include "lang/scene/settings.h"
#include "lang/scene/statistics.h"
#include "solver/input_geometry.h"
#include "solver/solution.h"
#include "solver/solution_file.h"

namespace thrifty::cli {

/// The solution of the run so far and the figures of how it was obtained.
struct HeldSolution {
  bool valid = false;
  solver::SolutionKey key;
  solver::Solution solution;
  /// "hr.*" and "time.radiosity" of a solve, or "time.solution.load"; "solution.file_bytes" and
  /// "time.solution.save" when a file was read or written; "radiosity.solved" or "radiosity.loaded" = 1.
  scene::Statistics stats;
  bool used = false;  ///< a render has used it already: the next one reports "radiosity.reused"
  int solves = 0;     ///< solves in this run so far (kept across solutions): "run.solves"
  gather::RenderReuse reuse;  ///< what the renders of this solution share; cleared whenever the solution changes
};

/// The whole of a regular file; nullopt and `error` ("cannot read PATH: why") otherwise.
std::optional<std::vector<std::uint8_t>> read_file_bytes(const std::string& path, std::string& error);

/// Reads the solution file at `path` and checks that it was computed from `key`. On success fills `held`;
/// else returns the message (exit status 2): "PATH is truncated ...", or "PATH was solved from other geometry
/// and materials than SCENE".
std::optional<std::string> load_solution_file(const std::string& path, const solver::SolutionKey& key,
                                              const std::string& scene_file, HeldSolution& held);

/// Writes held.solution atomically to `path`; adds "time.solution.save" and "solution.file_bytes" to held.stats.
/// Returns an error message or nullopt.
std::optional<std::string> save_solution_file(const std::string& path, HeldSolution& held);

/// The file a cache folder keeps the solution of `key` in: DIR/<16 hex digits>.sol.
std::string cache_path(const std::string& dir, const solver::SolutionKey& key);

/// Refuses a cache folder that is not a folder or cannot be created. Returns an error message or nullopt.
std::optional<std::string> prepare_cache_folder(const std::string& dir);

/// The solution for `settings` (radiosity, seed, solution_cache): `held` if its key is the same; else from the
/// cache folder if it holds it (a damaged cache file is reported and solved again); else a solve, then stored in the
/// cache folder (a cache that cannot be written is a warning). Copies the figures of how it was obtained into
/// `stats`. Returns null if interrupted.
const solver::Solution* obtain_solution(const scene::Settings& settings, const solver::InputGeometry& geometry,
                                        HeldSolution& held, scene::Statistics& stats, ConsoleProgress& progress);

}  // namespace thrifty::cli
