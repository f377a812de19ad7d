// Final-gather benchmark: the test of the paper's section 3.1 (Fig. 4, Fig. 5). Three objects on a table, lit by a
// very large and a small area light (tests/bench/paper/fig4.scene), solved once with a fine and once with a coarse
// HR; each solution rendered at the same N with brute, thrifty + vertex oracle and thrifty + link oracle, and
// compared with a path-traced reference whose own noise is measured by a second path image of another seed.
// Prints the sample counts, the time split and the CIELAB Delta E per method, the ratios to brute and the targets;
// writes the images, the sample-count images and the x10 difference images as PNG into OUT_DIR, and fig4.md there.
// Run: cmake --build build --target bench_gather && build/tests/bench/bench_gather OUT_DIR [--quick]
//        [--scene FILE] [--width W] [--height H] [--samples N] [--path-samples S] [--threads T] [--scaling]
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <tbb/global_control.h>

#include "gather/image/compare.h"
#include "gather/image/image.h"
#include "gather/image/image_io.h"
#include "gather/render.h"
#include "lang/parse.h"
#include "lang/scene/scene.h"
#include "lang/scene/statistics.h"
#include "solver/input_geometry.h"
#include "solver/solution.h"

using namespace thrifty;

namespace {

struct Options {
  std::string out_dir;
  std::string scene = THRIFTY_SOURCE_DIR "/tests/bench/paper/fig4.scene";
  int width = 160, height = 120, samples = 400, path_samples = 4096, threads = 2;
  bool quick = false;
  bool scaling = false;  // also render the fine HR at 2x and 4x the image size (brute, vertex, link)
};

// One gather method over one HR solution, as rendered.
struct Run {
  std::string name;      // file stem and table label: "fine-brute", "coarse-link", ...
  std::string hr;        // "fine", "coarse", "-" for path
  std::string method;    // "brute", "thrifty+vertex", ...
  scene::Statistics stats;
  gather::RenderOutput out;
  double wall = 0.0;     // seconds of gather::render
  double cpu = 0.0;      // process CPU seconds of gather::render (all threads; steadier than wall on a busy machine)
  std::optional<gather::ImageDifference> error;  // against the path reference
};

// The fine and the coarse HR input of Fig. 4 (b) and (c).
struct Solved {
  std::string name;
  scene::RadiositySettings settings;
  solver::Solution solution;
  scene::Statistics stats;
};

std::optional<Options> parse_options(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    auto next = [&](int& field) {
      if (i + 1 >= argc) return false;
      field = std::atoi(argv[++i]);
      return field > 0;
    };
    if (a == "--quick") {
      o.quick = true;
    } else if (a == "--scaling") {
      o.scaling = true;
    } else if (a == "--scene" && i + 1 < argc) {
      o.scene = argv[++i];
    } else if ((a == "--width" && next(o.width)) || (a == "--height" && next(o.height)) ||
               (a == "--samples" && next(o.samples)) || (a == "--path-samples" && next(o.path_samples)) ||
               (a == "--threads" && next(o.threads))) {
    } else if (o.out_dir.empty() && a[0] != '-') {
      o.out_dir = a;
    } else {
      return std::nullopt;
    }
  }
  if (o.out_dir.empty()) return std::nullopt;
  if (o.quick) o.width = 80, o.height = 60, o.path_samples = std::min(o.path_samples, 512);
  return o;
}

scene::Settings base_settings(const scene::Scene& s, const Options& o) {
  scene::Settings st = s.settings;
  st.image.width = o.width;
  st.image.height = o.height;
  st.gather.samples = o.samples;
  st.gather.path_samples = o.path_samples;
  st.threads = o.threads;
  return st;
}

Run render(const scene::Scene& s, const solver::InputGeometry& g, const solver::Solution* solution,
           const scene::Settings& settings, std::string name, std::string hr, std::string method, bool mesh) {
  Run run{std::move(name), std::move(hr), std::move(method), {}, {}, 0.0, 0.0, std::nullopt};
  gather::RenderRequest request{&s, settings, &g, solution, mesh};
  scene::Stopwatch clock;
  std::clock_t cpu = std::clock();
  run.out = gather::render(request, run.stats, scene::silent_progress());
  run.cpu = static_cast<double>(std::clock() - cpu) / CLOCKS_PER_SEC;
  run.wall = clock.seconds();
  std::fprintf(stderr, "  %-20s %8.2f s wall %8.2f s cpu\n", run.name.c_str(), run.wall, run.cpu);
  return run;
}

void write_png(const std::string& path, const gather::Image& image, double exposure) {
  if (auto e = gather::write_image(path, image, exposure)) std::fprintf(stderr, "bench_gather: %s\n", e->c_str());
}

// Shares of the gather time. push/vertex/classify are wall seconds of the constructor; vis/ff/rest are summed
// over the threads (CPU seconds); "other" is the wall time of the pixel loop the three do not explain (primary
// rays, the leaf-mesh view, scheduling), with the CPU seconds divided by the thread count.
struct Split {
  double push, vertex, classify, vis, ff, rest, other, overhead_share, outside_rays_share;
};

Split split_of(const Run& r, int threads) {
  const scene::Statistics& s = r.stats;
  Split p{s.get("time.gather.push"), s.get("time.gather.vertex"), s.get("time.gather.classify"),
          s.get("time.gather.vis"), s.get("time.gather.ff"), s.get("time.gather.rest"), 0.0, 0.0, 0.0};
  double total = s.get("time.gather.total");
  double loop = (p.vis + p.ff + p.rest) / threads;
  p.other = total - p.push - p.vertex - p.classify - loop;
  // The vertex pass samples too: its shadow rays and form factors count with the points'.
  double vis = p.vis + s.get("time.gather.vertex_vis"), ff = p.ff + s.get("time.gather.vertex_ff");
  // Overhead: everything but the exact sampling (visibility and form factor), as the paper counts it.
  p.overhead_share = total > 0 ? 1.0 - (vis + ff) / threads / total : 0.0;
  // Outside ray casting: everything but the shadow-ray batches and the primary rays of the visible-triangle pass.
  p.outside_rays_share = total > 0 ? 1.0 - (vis / threads + s.get("time.gather.visible")) / total : 0.0;
  return p;
}

double pixels_of(const Options& o) { return static_cast<double>(o.width) * o.height; }

void print_runs(const std::vector<Run>& runs, const Options& o, std::FILE* f, bool markdown) {
  const char* fmt_head = markdown ? "| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |\n"
                                  : "%-7s %-15s %8s %8s %8s %7s %7s %6s %6s %6s %13s %13s %13s %7s %7s\n";
  std::fprintf(f, fmt_head, "HR", "method", "vis/px", "vtx vis/px", "ff/px", "wall s", "cpu s", "push", "vertex",
               "classify", "vis cpu s (%)", "ff cpu s (%)", "rest cpu s (%)", "dE mean", "dE p99");
  if (markdown) std::fprintf(f, "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  const char* fmt = markdown ? "| %s | %s | %.1f | %.1f | %.1f | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f (%.0f%%) "
                               "| %.2f (%.0f%%) | %.2f (%.0f%%) | %.3f | %.3f |\n"
                             : "%-7s %-15s %8.1f %8.1f %8.1f %7.2f %7.2f %6.2f %6.2f %6.2f %6.2f (%3.0f%%) "
                               "%6.2f (%3.0f%%) %6.2f (%3.0f%%) %7.3f %7.3f\n";
  for (const Run& r : runs) {
    Split p = split_of(r, o.threads);
    double cpu = p.vis + p.ff + p.rest;
    double share = cpu > 0 ? 100.0 / cpu : 0.0;
    double mean = r.error ? r.error->mean_delta_e : 0.0, p99 = r.error ? r.error->p99_delta_e : 0.0;
    std::fprintf(f, fmt, r.hr.c_str(), r.method.c_str(), r.stats.get("gather.avg_vis_samples"),
                 r.stats.get("gather.vertex_shadow_rays") / pixels_of(o), r.stats.get("gather.avg_ff_samples"),
                 r.stats.get("time.gather.total"), r.cpu, p.push, p.vertex, p.classify, p.vis, p.vis * share, p.ff,
                 p.ff * share, p.rest, p.rest * share, mean, p99);
  }
}

const Run* find(const std::vector<Run>& runs, const std::string& name) {
  for (const Run& r : runs)
    if (r.name == name) return &r;
  return nullptr;
}

// Thrifty against brute on the same HR: the four targets of the benchmark.
void print_targets(const std::vector<Run>& runs, const Options& o, std::FILE* f, bool markdown) {
  if (markdown)
    std::fprintf(f, "| run | rays / brute (points) | rays / brute (with vertex pass) | wall / brute | cpu / brute "
                    "| dE mean / brute | overhead (not vis, ff) | outside ray casting | targets |\n"
                    "|---|---|---|---|---|---|---|---|---|\n");
  for (const Run& r : runs) {
    if (r.method.rfind("thrifty", 0) != 0) continue;
    const Run* b = find(runs, r.hr + "-brute");
    if (!b || !r.error || !b->error) continue;
    double px = pixels_of(o);
    double rays = r.stats.get("gather.avg_vis_samples") / b->stats.get("gather.avg_vis_samples");
    double rays_all = (r.stats.get("gather.avg_vis_samples") + r.stats.get("gather.vertex_shadow_rays") / px) /
                      (b->stats.get("gather.avg_vis_samples") + b->stats.get("gather.vertex_shadow_rays") / px);
    double time = r.stats.get("time.gather.total") / b->stats.get("time.gather.total");
    double cpu = r.cpu / b->cpu;
    double de = r.error->mean_delta_e / b->error->mean_delta_e;
    Split p = split_of(r, o.threads);
    // Targets: rays <= 30% (at the points; and with the vertex pass), time <= 35%, dE <= 1.2x, overhead < 15%.
    auto mark = [](bool ok, const char* what) { return std::string(what) + (ok ? " ok" : " MISSED"); };
    std::string verdict = mark(rays <= 0.30, "rays") + ", " + mark(rays_all <= 0.30, "rays+vertex") + ", " +
                          mark(time <= 0.35, "time") + ", " + mark(de <= 1.2, "dE") + ", " +
                          mark(p.overhead_share < 0.15, "overhead") + ", " +
                          mark(p.outside_rays_share < 0.15, "outside rays");
    const char* fmt = markdown ? "| %s | %.3f | %.3f | %.3f | %.3f | %.2f | %.0f%% | %.0f%% | %s |\n"
                               : "%-14s rays %.3f (with vertex pass %.3f)  wall %.3f  cpu %.3f  dE %.2f  "
                                 "overhead %.0f%%  outside rays %.0f%%  -> %s\n";
    std::fprintf(f, fmt, r.name.c_str(), rays, rays_all, time, cpu, de, 100.0 * p.overhead_share,
                 100.0 * p.outside_rays_share, verdict.c_str());
  }
}

void print_solutions(const std::vector<Solved>& solved, std::FILE* f, bool markdown) {
  if (markdown) std::fprintf(f, "| HR | error | min_area | links | leaf triangles | solve s |\n|---|---|---|---|---|---|\n");
  for (const Solved& s : solved)
    std::fprintf(f, markdown ? "| %s | %g | %g | %.0f | %.0f | %.2f |\n" : "%-7s error %g min_area %g: %.0f links, "
                                                                           "%.0f leaf triangles, %.2f s\n",
                 s.name.c_str(), s.settings.error, s.settings.min_area, s.stats.get("hr.links"),
                 s.stats.get("hr.leaf_mesh_triangles"), s.stats.get("time.hr.total"));
}

std::optional<gather::ImageDifference> difference(const gather::Image& a, const gather::Image& b) {
  std::string error;
  auto d = gather::compare_images(a, b, error);
  if (!d) std::fprintf(stderr, "bench_gather: %s\n", error.c_str());
  return d;
}

// Renders every method over one HR solution; brute first, so the ratios have their base.
void render_methods(const scene::Scene& s, const solver::InputGeometry& g, const Solved& hr,
                    const scene::Settings& base, std::vector<Run>& runs) {
  scene::Settings st = base;
  st.radiosity = hr.settings;
  st.gather.method = scene::GatherMethod::radiosity;
  runs.push_back(render(s, g, &hr.solution, st, hr.name + "-radiosity", hr.name, "radiosity", true));
  st.gather.method = scene::GatherMethod::brute;
  runs.push_back(render(s, g, &hr.solution, st, hr.name + "-brute", hr.name, "brute", false));
  st.gather.method = scene::GatherMethod::thrifty;
  st.gather.oracle = scene::Oracle::vertex;
  runs.push_back(render(s, g, &hr.solution, st, hr.name + "-vertex", hr.name, "thrifty+vertex", false));
  st.gather.oracle = scene::Oracle::link;
  runs.push_back(render(s, g, &hr.solution, st, hr.name + "-link", hr.name, "thrifty+link", false));
}

void write_images(const std::vector<Run>& runs, const gather::Image& reference, const Options& o, double exposure) {
  for (const Run& r : runs) {
    std::string stem = o.out_dir + "/" + r.name;
    write_png(stem + ".png", r.out.image, exposure);
    if (r.out.mesh) write_png(stem + "-mesh.png", *r.out.mesh, exposure);
    if (r.method != "path" && r.method != "radiosity") write_png(stem + "-samples.png", r.out.sample_counts, 1.0);
    if (r.name != "path") write_png(stem + "-diff10.png", gather::difference_image(reference, r.out.image, 10.0), 1.0);
  }
}

void report(const std::vector<Run>& runs, const std::vector<Solved>& solved, const Options& o,
            const std::optional<gather::ImageDifference>& noise, std::FILE* f, bool markdown) {
  std::fprintf(f, markdown ? "Image %d x %d, N = %d, %d threads; path reference %d samples per pixel; its noise "
                             "(Delta E against a second path image of another seed): mean %.3f, p99 %.3f.\n\n"
                           : "image %d x %d, N = %d, threads %d, path %d spp; path noise (two seeds): dE mean %.3f "
                             "p99 %.3f\n",
               o.width, o.height, o.samples, o.threads, o.path_samples, noise ? noise->mean_delta_e : -1.0,
               noise ? noise->p99_delta_e : -1.0);
  print_solutions(solved, f, markdown);
  std::fprintf(f, "\n");
  print_runs(runs, o, f, markdown);
  std::fprintf(f, "\n");
  print_targets(runs, o, f, markdown);
}

// The vertex pass costs the same whatever the image size, the pixel loop grows with it: thrifty against brute on
// the fine HR at larger images (no reference, so no Delta E).
void print_scaling(const scene::Scene& s, const solver::InputGeometry& g, const Solved& fine,
                   const scene::Settings& base, const Options& o, std::FILE* f) {
  std::fprintf(f, "\nscaling (fine HR): image, method, vis/px at points, with vertex pass, wall s, cpu s, "
                  "rays/brute, rays+vertex/brute, wall/brute, cpu/brute, overhead (not vis, ff), outside ray casting\n");
  for (int factor : {2, 4}) {
    scene::Settings st = base;
    st.radiosity = fine.settings;
    st.image.width = o.width * factor;
    st.image.height = o.height * factor;
    double px = static_cast<double>(st.image.width) * st.image.height;
    std::vector<Run> runs;
    st.gather.method = scene::GatherMethod::brute;
    runs.push_back(render(s, g, &fine.solution, st, "brute", "fine", "brute", false));
    st.gather.method = scene::GatherMethod::thrifty;
    for (scene::Oracle oracle : {scene::Oracle::vertex, scene::Oracle::link}) {
      st.gather.oracle = oracle;
      runs.push_back(render(s, g, &fine.solution, st, "thrifty", "fine", std::string(scene::to_string(oracle)), false));
    }
    const Run& b = runs[0];
    double b_rays = b.stats.get("gather.avg_vis_samples");
    for (const Run& r : runs) {
      double rays = r.stats.get("gather.avg_vis_samples"), all = rays + r.stats.get("gather.vertex_shadow_rays") / px;
      Split p = split_of(r, o.threads);
      std::fprintf(f, "  %4d x %-4d %-7s %8.1f %8.1f %8.2f %8.2f   %.3f %.3f %.3f %.3f   %3.0f%% %3.0f%%\n",
                   st.image.width, st.image.height, r.method.c_str(), rays, all, r.stats.get("time.gather.total"),
                   r.cpu, rays / b_rays, all / b_rays,
                   r.stats.get("time.gather.total") / b.stats.get("time.gather.total"), r.cpu / b.cpu,
                   100.0 * p.overhead_share, 100.0 * p.outside_rays_share);
    }
    if (o.quick) break;
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::optional<Options> options = parse_options(argc, argv);
  if (!options) {
    std::fprintf(stderr, "usage: bench_gather OUT_DIR [--quick] [--scene FILE] [--width W] [--height H] "
                         "[--samples N] [--path-samples S] [--threads T] [--scaling]\n");
    return 2;
  }
  const Options& o = *options;
  std::filesystem::create_directories(o.out_dir);
  tbb::global_control threads(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(o.threads));
  lang::ParseResult parsed = lang::parse_file(o.scene);
  if (!parsed.ok()) {
    std::fprintf(stderr, "bench_gather: cannot read %s\n", o.scene.c_str());
    return 2;
  }
  const scene::Scene& s = parsed.scene;
  scene::Diagnostics diagnostics;
  solver::InputGeometry g = solver::build_input_geometry(s, diagnostics);
  scene::Settings base = base_settings(s, o);

  // Fig. 4 (b), (c): the fine HR of the scene's settings and the coarse one of its "coarse" variant.
  std::vector<Solved> solved(2);
  solved[0].name = "fine";
  solved[0].settings = base.radiosity;
  solved[1].name = "coarse";
  const scene::Variant* coarse = s.find_variant("coarse");
  solved[1].settings = coarse ? scene::resolve(base, *coarse).radiosity : base.radiosity;
  if (!coarse) solved[1].settings.error *= 30, solved[1].settings.min_area *= 15;
  for (Solved& hr : solved) {
    hr.solution = solver::solve(g, hr.settings, base.seed, hr.stats, scene::silent_progress());
    std::fprintf(stderr, "  solve %-14s %8.2f s\n", hr.name.c_str(), hr.stats.get("time.hr.total"));
  }

  std::vector<Run> runs;
  scene::Settings path = base;
  path.gather.method = scene::GatherMethod::path;
  runs.push_back(render(s, g, nullptr, path, "path", "-", "path", false));
  path.seed = base.seed + 1000;
  Run second = render(s, g, nullptr, path, "path-seed2", "-", "path", false);
  const gather::Image reference = runs[0].out.image;  // a copy: runs grows below
  std::optional<gather::ImageDifference> noise = difference(reference, second.out.image);
  for (const Solved& hr : solved) render_methods(s, g, hr, base, runs);
  for (Run& r : runs) r.error = difference(reference, r.out.image);
  write_images(runs, reference, o, base.image.exposure);

  report(runs, solved, o, noise, stdout, false);
  if (std::FILE* md = std::fopen((o.out_dir + "/fig4.md").c_str(), "w")) {
    report(runs, solved, o, noise, md, true);
    std::fclose(md);
  }
  if (o.scaling) print_scaling(s, g, solved[0], base, o, stdout);
  return 0;
}
