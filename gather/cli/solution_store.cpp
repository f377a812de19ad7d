#include "gather/cli/solution_store.h"

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "gather/cli/atomic_file.h"

namespace thrifty::cli {
namespace {

void set_solution_counts(const solver::Solution& s, scene::Statistics& stats) {
  stats.set("solution.nodes", static_cast<double>(s.nodes.size()));
  stats.set("solution.links", static_cast<double>(s.links.size()));
  stats.set("solution.leaf_triangles", static_cast<double>(s.leaf_mesh.triangle_count()));
}

void solve_into(const scene::Settings& s, const solver::InputGeometry& geometry, const solver::SolutionKey& key,
                HeldSolution& held, ConsoleProgress& progress) {
  held = HeldSolution{.solves = held.solves + 1};
  scene::Stopwatch clock;
  progress.begin("radiosity", 0);
  held.solution = solver::solve(geometry, s.radiosity, s.seed, held.stats, progress);
  progress.end();
  held.stats.set("time.radiosity", clock.seconds());
  held.stats.set("radiosity.solved", 1);
  set_solution_counts(held.solution, held.stats);
  held.key = key;
  held.valid = !progress.cancelled();
}

// The cached solution of `key`, if the cache folder holds a good one; a damaged or foreign file there is reported
// (the solve that follows replaces it).
bool load_from_cache(const std::string& path, const solver::SolutionKey& key, HeldSolution& held,
                     ConsoleProgress& progress) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return false;
  if (auto why = load_solution_file(path, key, path, held)) {
    progress.message("thrifty: warning: cache: " + *why + "; solving again\n");
    return false;
  }
  return true;
}

}  // namespace

std::optional<std::vector<std::uint8_t>> read_file_bytes(const std::string& path, std::string& error) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    error = "cannot read " + path + ": " + (std::filesystem::exists(path, ec) ? "not a regular file" : "no such file");
    return std::nullopt;
  }
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  std::ifstream in(path, std::ios::binary);
  if (ec || !in) return (error = "cannot read " + path + ": " + std::strerror(errno)), std::nullopt;
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(size));
  in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  if (static_cast<std::uintmax_t>(in.gcount()) != size)
    return (error = "cannot read " + path + ": it changed while being read"), std::nullopt;
  return bytes;
}

std::optional<std::string> load_solution_file(const std::string& path, const solver::SolutionKey& key,
                                              const std::string& scene_file, HeldSolution& held) {
  scene::Stopwatch clock;
  std::string error;
  std::optional<std::vector<std::uint8_t>> bytes = read_file_bytes(path, error);
  if (!bytes) return error;
  solver::DecodedSolution decoded = solver::decode_solution(*bytes);
  if (!decoded.ok()) return path + " " + decoded.error;
  if (decoded.key != key)
    return path + " was solved from other " + solver::differing_parts(decoded.key, key) + " than " + scene_file +
           "; solve again (thrifty solve) or render without --solution";
  held = HeldSolution{.solves = held.solves};
  held.solution = std::move(decoded.solution);
  held.key = key;
  held.valid = true;
  held.stats.set("time.solution.load", clock.seconds());
  held.stats.set("solution.file_bytes", static_cast<double>(bytes->size()));
  held.stats.set("radiosity.loaded", 1);
  set_solution_counts(held.solution, held.stats);
  return std::nullopt;
}

std::optional<std::string> save_solution_file(const std::string& path, HeldSolution& held) {
  scene::Stopwatch clock;
  std::vector<std::uint8_t> bytes = solver::encode_solution(held.solution, held.key);
  std::string_view text(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  if (auto e = write_text_atomically(path, text)) return e;
  held.stats.set("time.solution.save", clock.seconds());
  held.stats.set("solution.file_bytes", static_cast<double>(bytes.size()));
  return std::nullopt;
}

std::string cache_path(const std::string& dir, const solver::SolutionKey& key) {
  char name[32];
  std::snprintf(name, sizeof name, "%016llx.sol", static_cast<unsigned long long>(key.combined()));
  return (std::filesystem::path(dir) / name).string();
}

std::optional<std::string> prepare_cache_folder(const std::string& dir) {
  std::error_code ec;
  if (std::filesystem::is_directory(dir, ec)) return std::nullopt;
  if (std::filesystem::exists(dir, ec)) return "solution cache " + dir + ": not a folder";
  std::filesystem::create_directories(dir, ec);
  if (ec) return "solution cache " + dir + ": cannot create the folder: " + ec.message();
  return std::nullopt;
}

const solver::Solution* obtain_solution(const scene::Settings& settings, const solver::InputGeometry& geometry,
                                        HeldSolution& held, scene::Statistics& stats, ConsoleProgress& progress) {
  const solver::SolutionKey key = solver::solution_key(geometry, settings.radiosity, settings.seed);
  const std::string& dir = settings.solution_cache;
  const bool reused = held.valid && held.key == key && held.used;
  if (!held.valid || held.key != key) {
    const std::string cached = dir.empty() ? std::string() : cache_path(dir, key);
    if (cached.empty() || !load_from_cache(cached, key, held, progress)) {
      solve_into(settings, geometry, key, held, progress);
      if (!held.valid) return nullptr;
      if (!cached.empty())
        if (auto e = save_solution_file(cached, held))
          progress.message("thrifty: warning: solution cache: " + *e + "; the solution is not kept\n");
    }
  }
  // A reused solution cost this render nothing: its counts are copied, its times are not.
  for (const auto& [k, value] : held.stats.entries())
    if (!reused || k.rfind("time.", 0) != 0) stats.set(k, value);
  stats.set("run.solves", held.solves);
  if (reused) stats.set("radiosity.reused", 1);
  held.used = true;
  return &held.solution;
}

}  // namespace thrifty::cli
