// Solution files and animation frames (issue 11). Part 1, on a scene file (default scenes/library.scene): solve
// time, solution file size and bytes per link, save and load times, load / solve. Part 2, a camera-only walkthrough
// (default scenes/walkthrough.scene): one solve plus one gather per frame, as `thrifty render --frames` does it,
// against independent renders, each of which would solve again (their time is counted as frames x (solve +
// the same frame's gather), since the gathers are the same work).
// Run: cmake --build build --target bench_solution && build/tests/bench/bench_solution [--scene FILE] [--walk FILE]
//      [--frames 24] [--width 320] [--height 240] [--independent K] [--threads 2] [--skip-scene] [--skip-walk]
#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <optional>
#include <string>
#include <vector>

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
  int frames = 24, width = 320, height = 240, threads = 2, independent = 0;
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
    else if (a == "--independent")
      o.independent = std::stoi(next());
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

struct Frame {
  double seconds = 0.0, gather_s = 0.0, reused = 0.0, listed = 0.0, push_s = 0.0, lists_s = 0.0;
  gather::Image image;
};

// Frame f of the walk as its own render would draw it: parse with its clock, geometry, the key check, the gather
// (with the reuse of the run's earlier frames, or without).
std::optional<Frame> walk_frame(const Options& o, int f, const solver::Solution& sol, const solver::SolutionKey& key,
                                gather::RenderReuse* reuse, int& changed_key) {
  scene::Stopwatch frame_clock;
  std::optional<scene::Scene> s = parse(o.walk, o.frames == 1 ? 0.0 : double(f) / (o.frames - 1));
  if (!s) return std::nullopt;
  solver::InputGeometry g = geometry_of(*s);
  changed_key += solver::solution_key(g, s->settings.radiosity, s->settings.seed) == key ? 0 : 1;
  scene::Settings settings = s->settings;
  settings.image.width = o.width, settings.image.height = o.height;
  gather::RenderRequest request{&*s, settings, &g, &sol, false, nullptr, reuse};
  scene::Stopwatch gather_clock;
  gather::RenderOutput out = gather::render(request, scene::silent_progress());
  Frame fr;
  fr.gather_s = gather_clock.seconds();
  fr.seconds = frame_clock.seconds();
  if (out.figures.gather) {
    fr.reused = out.figures.gather->preparation.vertices_reused;
    fr.listed = out.figures.gather->preparation.vertices_listed;
    fr.push_s = out.figures.gather->preparation.push_seconds;
    fr.lists_s = out.figures.gather->preparation.lists_seconds;
  }
  if (!out.error.empty()) std::fprintf(stderr, "frame %d: %s\n", f, out.error.c_str());
  fr.image = std::move(out.image);
  return fr;
}

// Part 2: the frames as one `--frames` run renders them (one solve, the sender lists shared from frame to frame),
// and `--independent K` of them (spread over the walk; default all) as independent renders would: a gather
// without reuse, plus a solve each (the solve is deterministic: its time is the one measured). An independent
// frame is rendered right after the run's frame of the same clock, so that both see the same load on a shared
// machine, and must equal it bit for bit.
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
  std::printf("%s: %d frames at %d x %d, %zu links, solve %.2f s\n", o.walk.c_str(), o.frames, o.width, o.height,
              sol.links.size(), solve_s);
  std::fflush(stdout);
  const int k = o.independent > 0 ? std::min(o.independent, o.frames) : o.frames;
  std::vector<int> alone_frames;
  for (int i = 0; i < k; ++i)
    alone_frames.push_back(k == 1 ? 0 : static_cast<int>(std::lround(double(i) * (o.frames - 1) / (k - 1))));
  gather::RenderReuse reuse;
  double run_s = solve_s, run_gathers = 0.0, run_push = 0.0, alone_s = 0.0, alone_gathers = 0.0, alone_push = 0.0;
  double run_sampled = 0.0;  // the run's gathers of the frames also rendered alone
  int changed = 0, identical = 0;
  for (int f = 0; f < o.frames; ++f) {
    std::optional<Frame> fr = walk_frame(o, f, sol, key0, &reuse, changed);
    if (!fr) return;
    run_s += fr->seconds, run_gathers += fr->gather_s, run_push += fr->push_s + fr->lists_s;
    std::printf("  run frame %2d: gather %.2f s (push + lists %.2f s), %.0f of %.0f listed vertices reused\n", f,
                fr->gather_s, fr->push_s + fr->lists_s, fr->reused, fr->listed);
    std::fflush(stdout);
    if (std::find(alone_frames.begin(), alone_frames.end(), f) == alone_frames.end()) continue;
    std::optional<Frame> alone = walk_frame(o, f, sol, key0, nullptr, changed);
    if (!alone) return;
    alone_s += alone->seconds, alone_gathers += alone->gather_s, alone_push += alone->push_s + alone->lists_s;
    run_sampled += fr->gather_s;
    const bool same = alone->image.pixels.size() == fr->image.pixels.size() &&
                      std::memcmp(alone->image.pixels.data(), fr->image.pixels.data(),
                                  fr->image.pixels.size() * sizeof(glm::vec3)) == 0;
    identical += same ? 1 : 0;
    std::printf("  alone frame %2d: gather %.2f s (push + lists %.2f s), %s\n", f, alone->gather_s,
                alone->push_s + alone->lists_s, same ? "bit-identical to the run's" : "DIFFERS from the run's");
    std::fflush(stdout);
  }
  const double scale = double(o.frames) / k;
  const double independent = o.frames * solve_s + alone_s * scale, target = solve_s + alone_gathers * scale;
  std::printf(
      "  run (as --frames %d): one solve %.2f s + frames %.2f s (gathers %.2f s, %.2f s each; push + lists %.2f s "
      "in all) = %.2f s; %d frame(s) changed the solution key\n"
      "  independent renders: %d measured of %d, gather %.2f s each (push + lists %.2f s each; the run's gathers of "
      "the same frames %.2f s each); %d x (solve + frame) = %.2f s%s (%.2fx the run)\n"
      "  target, one solve + %d gathers without reuse: %.2f s; the run takes %.1f%% of it; %d of %d frames "
      "bit-identical\n",
      o.frames, solve_s, run_s - solve_s, run_gathers, run_gathers / o.frames, run_push, run_s, changed, k, o.frames,
      alone_gathers / k, alone_push / k, run_sampled / k, o.frames, independent, k < o.frames ? " (scaled)" : "",
      independent / run_s, o.frames, target, 100.0 * run_s / target, identical, k);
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
