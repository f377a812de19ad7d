// Solution files and animation frames (issue 11). Part 1, on a scene file (default scenes/library.scene): solve
// time, solution file size and bytes per link, save and load times, load / solve. Part 2, a camera-only walkthrough
// (default scenes/walkthrough.scene): one solve plus one gather per frame, as `thrifty render --frames` does it,
// against independent renders, each of which would solve again (their time is counted as frames x (solve +
// the same frame's gather), since the gathers are the same work).
// Run: cmake --build build --target bench_solution && build/tests/bench/bench_solution [--scene FILE] [--walk FILE]
//      [--frames 24] [--width 320] [--height 240] [--threads 2] [--skip-scene] [--skip-walk]
#include <tbb/global_control.h>

#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <optional>
#include <string>

#include "gather/render.h"
#include "lang/parse.h"
#include "solver/input_geometry.h"
#include "solver/solution.h"
#include "solver/solution_file.h"

using namespace thrifty;

namespace {

struct Options {
  std::string scene = THRIFTY_SOURCE_DIR "/scenes/library.scene";
  std::string walk = THRIFTY_SOURCE_DIR "/scenes/walkthrough.scene";
  int frames = 24, width = 320, height = 240, threads = 2;
  bool skip_scene = false, skip_walk = false;
};

Options parse_options(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    auto next = [&] { return i + 1 < argc ? std::string(argv[++i]) : std::string(); };
    if (a == "--scene")
      o.scene = next();
    else if (a == "--walk")
      o.walk = next();
    else if (a == "--frames")
      o.frames = std::stoi(next());
    else if (a == "--width")
      o.width = std::stoi(next());
    else if (a == "--height")
      o.height = std::stoi(next());
    else if (a == "--threads")
      o.threads = std::stoi(next());
    else if (a == "--skip-scene")
      o.skip_scene = true;
    else if (a == "--skip-walk")
      o.skip_walk = true;
  }
  return o;
}

std::optional<scene::Scene> parse(const std::string& file, std::optional<double> clock = {}) {
  lang::ParseOptions options;
  options.include_dirs = {THRIFTY_SOURCE_DIR "/scenes"};
  options.clock = clock;
  lang::ParseResult r = lang::parse_file(file, options);
  if (!r.ok()) {
    std::fprintf(stderr, "%s", r.diagnostics.format_all().c_str());
    return std::nullopt;
  }
  return std::move(r.scene);
}

solver::InputGeometry geometry_of(const scene::Scene& s) {
  scene::Diagnostics d;
  return solver::build_input_geometry(s, d);
}

void solution_file_figures(const std::string& file) {
  std::optional<scene::Scene> s = parse(file);
  if (!s) return;
  solver::InputGeometry g = geometry_of(*s);
  scene::Statistics stats;
  scene::Stopwatch solve_clock;
  solver::Solution sol = solver::solve(g, s->settings.radiosity, s->settings.seed, stats, scene::silent_progress());
  const double solve_s = solve_clock.seconds();
  const std::string path = "/tmp/bench_solution.sol";
  scene::Stopwatch save_clock;
  std::vector<std::uint8_t> bytes =
      solver::encode_solution(sol, solver::solution_key(g, s->settings.radiosity, s->settings.seed));
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  const double save_s = save_clock.seconds();
  scene::Stopwatch load_clock;
  std::ifstream in(path, std::ios::binary);
  std::vector<std::uint8_t> back((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  solver::DecodedSolution d = solver::decode_solution(back);
  const solver::SolutionKey key = solver::solution_key(g, s->settings.radiosity, s->settings.seed);
  const double load_s = load_clock.seconds();
  std::remove(path.c_str());
  std::printf("%s: %zu input triangles, %zu nodes, %zu links, %zu leaf triangles\n", file.c_str(), g.triangles.size(),
              sol.nodes.size(), sol.links.size(), sol.leaf_mesh.triangle_count());
  std::printf(
      "  solve %.2f s; file %.1f MB (%.0f bytes per link, nodes and mesh included); save %.3f s; "
      "load and check %.3f s = %.2f%% of the solve (%s)\n",
      solve_s, bytes.size() / 1e6, double(bytes.size()) / double(std::max<std::size_t>(1, sol.links.size())), save_s,
      load_s, 100.0 * load_s / solve_s, d.ok() && d.key == key ? "decoded, key matches" : d.error.c_str());
}

void walkthrough_figures(const Options& o) {
  std::optional<scene::Scene> first = parse(o.walk, 0.0);
  if (!first) return;
  solver::InputGeometry g0 = geometry_of(*first);
  const scene::RadiositySettings radiosity = first->settings.radiosity;
  const solver::SolutionKey key0 = solver::solution_key(g0, radiosity, first->settings.seed);
  scene::Statistics stats;
  scene::Stopwatch solve_clock;
  solver::Solution sol = solver::solve(g0, radiosity, first->settings.seed, stats, scene::silent_progress());
  const double solve_s = solve_clock.seconds();
  double frames_s = 0.0, gathers_s = 0.0;
  int resolved = 0;
  for (int f = 0; f < o.frames; ++f) {
    scene::Stopwatch frame_clock;
    std::optional<scene::Scene> s = parse(o.walk, o.frames == 1 ? 0.0 : double(f) / (o.frames - 1));
    if (!s) return;
    solver::InputGeometry g = geometry_of(*s);
    resolved += solver::solution_key(g, s->settings.radiosity, s->settings.seed) == key0 ? 0 : 1;
    scene::Settings settings = s->settings;
    settings.image.width = o.width, settings.image.height = o.height;
    gather::RenderRequest request{&*s, settings, &g, &sol, false};
    scene::Stopwatch gather_clock;
    gather::RenderOutput out = gather::render(request, scene::silent_progress());
    gathers_s += gather_clock.seconds();
    frames_s += frame_clock.seconds();
    if (!out.error.empty()) std::fprintf(stderr, "frame %d: %s\n", f, out.error.c_str());
  }
  std::printf("%s: %d frames at %d x %d, %zu links; %d frame(s) changed the solution key\n", o.walk.c_str(), o.frames,
              o.width, o.height, sol.links.size(), resolved);
  std::printf(
      "  one solve %.2f s + %d frames %.2f s (gathers %.2f s, %.2f s each) = %.2f s;\n"
      "  %d independent renders = %.2f s (%.1fx); target: one solve + %d gathers = %.2f s\n",
      solve_s, o.frames, frames_s, gathers_s, gathers_s / o.frames, solve_s + frames_s, o.frames,
      o.frames * solve_s + frames_s, (o.frames * solve_s + frames_s) / (solve_s + frames_s), o.frames,
      solve_s + gathers_s);
}

}  // namespace

int main(int argc, char** argv) {
  Options o = parse_options(argc, argv);
  tbb::global_control threads(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(o.threads));
  std::printf("threads %d\n", o.threads);
  if (!o.skip_scene) solution_file_figures(o.scene);
  if (!o.skip_walk) walkthrough_figures(o);
  return 0;
}
