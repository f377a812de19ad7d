#include "gather/render.h"

#include <algorithm>
#include <atomic>
#include <memory>
#include <vector>

#include "gather/final_gather/final_gather.h"
#include "gather/final_gather/sobol_sequence.h"
#include "gather/path_tracer.h"
#include "gather/screen/camera.h"
#include "gather/screen/coherence_map.h"
#include "gather/screen/leaf_mesh_view.h"
#include "gather/screen/overlays.h"
#include "gather/screen/pixel_loop.h"
#include "gather/screen/pixel_sampling.h"
#include "lang/numerics/hash.h"

namespace thrifty::gather {
namespace {

/// What every method needs to walk the image.
struct Frame {
  Camera camera;
  int width = 0, height = 0;
  int antialias = 1;
  std::uint64_t seed = 0;
};

// Method path: path_samples per pixel, placed like the other methods' samples (centre, or n x n strata).
void render_path(const RenderRequest& request, const Frame& frame, RenderOutput& out, scene::Progress& progress) {
  const scene::GatherSettings& gather = request.settings.gather;
  PathTracer tracer(*request.geometry, gather.path_depth);
  int samples = gather.path_samples;
  for_each_pixel(frame.width, frame.height, "gather", progress, [&](int x, int y) {
    std::uint64_t pixel = pixel_index(x, y, frame.width);
    glm::vec3 sum(0.0f);
    // The first vertex's light and bounce numbers: scrambled Sobol' points, one sequence per pixel and use.
    std::uint64_t key = numerics::stream_key(frame.seed, pixel);
    std::uint64_t light_seed = numerics::stream_key(key, 1), bounce_seed = numerics::stream_key(key, 2);
    for (int k = 0; k < samples; ++k) {
      SampleRng rng(frame.seed, pixel, static_cast<std::uint64_t>(k));
      auto index = static_cast<std::uint32_t>(k);
      FirstVertexSample first{scrambled_sobol_2d(index, light_seed), scrambled_sobol_2d(index, bounce_seed)};
      sum += tracer.radiance(frame.camera.ray(sample_position(x, y, k, frame.antialias, rng)), rng, &first);
    }
    out.image.at(x, y) = sum / static_cast<float>(samples);
  });
  double pixels = static_cast<double>(frame.width) * frame.height;
  out.figures.primary_rays = pixels * samples;
  out.figures.path = RenderFigures::Path{pixels * samples, static_cast<double>(samples),
                                         static_cast<double>(tracer.emitter_count())};
}

// Method radiosity: Gouraud over the leaf mesh, antialias^2 samples per pixel.
Image render_radiosity(const LeafMeshView& view, const Frame& frame, std::string_view phase,
                       scene::Progress& progress) {
  Image image(frame.width, frame.height);
  int samples = frame.antialias * frame.antialias;
  for_each_pixel(frame.width, frame.height, phase, progress, [&](int x, int y) {
    std::uint64_t pixel = pixel_index(x, y, frame.width);
    glm::vec3 sum(0.0f);
    for (int k = 0; k < samples; ++k) {
      SampleRng rng(frame.seed, pixel, static_cast<std::uint64_t>(k));
      sum += view.gouraud_radiance(view.intersect(frame.camera.ray(sample_position(x, y, k, frame.antialias, rng))));
    }
    image.at(x, y) = sum / static_cast<float>(samples);
  });
  return image;
}

std::size_t index_of(int x, int y, int width) { return static_cast<std::size_t>(pixel_index(x, y, width)); }

// Fixed-order reduction of the per-pixel counts into the means per pixel and per shading point.
void reduce_counts(const std::vector<SampleCounts>& counts, int points_per_pixel, RenderFigures& figures) {
  double vis = 0.0, ff = 0.0;
  for (const SampleCounts& c : counts) {
    vis += c.visibility;
    ff += c.form_factor;
  }
  double pixels = static_cast<double>(std::max<std::size_t>(1, counts.size()));
  figures.gather->vis_per_pixel = vis / pixels;
  figures.gather->ff_per_pixel = ff / pixels;
  figures.visibility_per_point = vis / pixels / std::max(1, points_per_pixel);
  figures.form_factor_per_point = ff / pixels / std::max(1, points_per_pixel);
}

// The leaf hit of sample k of pixel (x, y): the same ray in every pass. With image-space coherence the samples
// sit on the regular subsample grid (stratum centres), without jitter.
LeafHit primary_hit(const LeafMeshView& view, const Frame& frame, int x, int y, int k, bool coherent) {
  if (coherent) {
    int n = frame.antialias;
    return view.intersect(frame.camera.ray(subsample_position(x * n + k % n, y * n + k / n, n)));
  }
  SampleRng rng(frame.seed, pixel_index(x, y, frame.width), static_cast<std::uint64_t>(k));
  return view.intersect(frame.camera.ray(sample_position(x, y, k, frame.antialias, rng)));
}

// How many pixel samples see and shade each leaf triangle: the final gather prepares only what they use. Integer
// counts, so the result does not depend on the order the threads add them in.
std::vector<std::uint32_t> samples_per_triangle(const LeafMeshView& view, const Frame& frame, bool coherent,
                                                scene::Progress& progress) {
  std::vector<std::atomic<std::uint32_t>> counts(view.mesh().triangle_count());
  int samples = frame.antialias * frame.antialias;
  for_each_pixel(frame.width, frame.height, "visible", progress, [&](int x, int y) {
    for (int k = 0; k < samples; ++k) {
      LeafHit hit = primary_hit(view, frame, x, y, k, coherent);
      if (hit.shaded()) counts[hit.triangle].fetch_add(1, std::memory_order_relaxed);
    }
  });
  std::vector<std::uint32_t> out(counts.size());
  for (std::size_t t = 0; t < counts.size(); ++t) out[t] = counts[t].load(std::memory_order_relaxed);
  return out;
}

// Image-space coherence (gather/screen/coherence_map.h): the gather on a lattice, interpolated inside coherent blocks.
void render_coherent_gather(const RenderRequest& request, const LeafMeshView& view, const Frame& frame,
                            const FinalGather& gather, RenderOutput& out, std::vector<SampleCounts>& counts,
                            scene::Progress& progress) {
  const solver::Solution& solution = *request.solution;
  CoherenceInput in;
  in.width = frame.width;
  in.height = frame.height;
  in.antialias = frame.antialias;
  in.block = request.settings.gather.coherence;
  in.jnd = static_cast<float>(request.settings.gather.jnd);
  in.exposure = static_cast<float>(request.settings.image.exposure);
  in.surface = [&](glm::vec2 position) {
    SurfaceSample s{view.intersect(frame.camera.ray(position)), glm::vec3(0.0f)};
    if (s.hit.valid) s.normal = solution.nodes[solution.leaf_mesh.element[s.hit.triangle]].normal;
    return s;
  };
  in.shade = [&](const SurfaceSample& s, SampleCounts& cost) {
    return gather.radiance(s.hit.triangle, s.hit.u, s.hit.v, cost);
  };
  CoherenceReport report = render_coherent(in, out.image, counts, progress);
  RenderFigures::Gather& figures = *out.figures.gather;
  figures.coherent = true;
  figures.coherence_blocks = report.blocks;
  figures.coherence_coherent_blocks = report.coherent_blocks;
  figures.coherence_evaluated_fraction = report.subsamples > 0 ? report.evaluated / report.subsamples : 0.0;
}

// Methods thrifty and brute: primary rays against the leaf mesh, then the final gather at each hit (paper 2.5).
void render_final_gather(const RenderRequest& request, const LeafMeshView& view, const Frame& frame,
                         RenderOutput& out, scene::Progress& progress) {
  const scene::GatherSettings& settings = request.settings.gather;
  const bool coherent = settings.coherence > 0;
  out.figures.gather.emplace();
  scene::Stopwatch visible_clock;
  std::vector<std::uint32_t> seen = samples_per_triangle(view, frame, coherent, progress);
  out.figures.gather->visible_seconds = visible_clock.seconds();
  FinalGather gather(*request.geometry, *request.solution, request.settings, progress, seen);
  out.figures.gather->preparation = gather.preparation();
  int samples = frame.antialias * frame.antialias;
  std::vector<SampleCounts> counts(static_cast<std::size_t>(frame.width) * frame.height);
  if (coherent) {
    render_coherent_gather(request, view, frame, gather, out, counts, progress);
  } else {
    for_each_pixel(frame.width, frame.height, "gather", progress, [&](int x, int y) {
      glm::vec3 sum(0.0f);
      SampleCounts& cost = counts[index_of(x, y, frame.width)];
      for (int k = 0; k < samples; ++k) {
        LeafHit hit = primary_hit(view, frame, x, y, k, false);
        if (hit.shaded()) sum += gather.radiance(hit.triangle, hit.u, hit.v, cost);
      }
      out.image.at(x, y) = sum / static_cast<float>(samples);
    });
  }
  out.figures.gather->points = gather.point_times();
  out.sample_counts = sample_count_image(counts, frame.width, frame.height, samples, request.settings.gather.samples);
  reduce_counts(counts, samples, out.figures);
}

std::string missing_input(const RenderRequest& request) {
  if (!request.scene) return "no scene to render";
  if (!request.camera && !request.scene->camera) return "the scene has no camera";
  if (!request.geometry) return "no input geometry";
  bool needs_solution = request.settings.gather.method != scene::GatherMethod::path;
  if (needs_solution && !request.solution) return "this method needs a radiosity solution";
  return {};
}

}  // namespace

RenderOutput render(const RenderRequest& request, scene::Progress& progress) {
  scene::Stopwatch clock;
  const scene::Settings& settings = request.settings;
  int width = std::max(1, settings.image.width), height = std::max(1, settings.image.height);
  RenderOutput out{Image(width, height), Image(width, height), std::nullopt, {}, {}};
  out.figures.width = width;
  out.figures.height = height;
  out.error = missing_input(request);
  if (!out.error.empty()) {
    out.figures.error = true;
    return out;
  }
  const scene::Camera& eye = request.camera ? *request.camera : *request.scene->camera;
  Frame frame{Camera(eye, width, height), width, height, std::max(1, settings.gather.antialias),
              settings.seed};
  std::unique_ptr<LeafMeshView> view;
  bool needs_view = settings.gather.method != scene::GatherMethod::path || request.want_mesh;
  if (request.solution && needs_view) view = std::make_unique<LeafMeshView>(*request.solution);
  out.figures.primary_rays = static_cast<double>(width) * height * frame.antialias * frame.antialias;
  switch (settings.gather.method) {
    case scene::GatherMethod::path:
      render_path(request, frame, out, progress);
      break;
    case scene::GatherMethod::radiosity:
      out.image = render_radiosity(*view, frame, "gather", progress);
      break;
    case scene::GatherMethod::thrifty:
    case scene::GatherMethod::brute:
      render_final_gather(request, *view, frame, out, progress);
      break;
  }
  if (request.want_mesh && view && !progress.cancelled()) {
    Image base = settings.gather.method == scene::GatherMethod::radiosity
                     ? out.image
                     : render_radiosity(*view, frame, "mesh", progress);
    out.mesh = draw_leaf_mesh(base, *view, frame.camera, leaf_depth_buffer(*view, frame.camera, width, height),
                              static_cast<float>(settings.image.exposure));
  }
  out.figures.seconds = clock.seconds();
  return out;
}

void add_to_statistics(const RenderFigures& f, scene::Statistics& stats) {
  stats.set("image.width", f.width);
  stats.set("image.height", f.height);
  if (f.error) {
    stats.set("gather.error", 1.0);
    return;
  }
  if (f.path) {
    stats.set("path.samples", f.path->samples);
    stats.set("path.samples_per_pixel", f.path->samples_per_pixel);
    stats.set("path.emitters", f.path->emitters);
  }
  if (f.gather) {
    stats.set("time.gather.visible", f.gather->visible_seconds);
    add_to_statistics(f.gather->preparation, stats);
    if (f.gather->coherent) {
      stats.set("gather.coherence_blocks", f.gather->coherence_blocks);
      stats.set("gather.coherence_coherent_blocks", f.gather->coherence_coherent_blocks);
      stats.set("gather.coherence_evaluated_fraction", f.gather->coherence_evaluated_fraction);
    }
    add_to_statistics(f.gather->points, stats);
    stats.set("gather.avg_vis_samples", f.gather->vis_per_pixel);
    stats.set("gather.avg_ff_samples", f.gather->ff_per_pixel);
  }
  stats.set("gather.primary_rays", f.primary_rays);
  stats.set("time.gather.total", f.seconds);
}

RenderOutput render(const RenderRequest& request, scene::Statistics& stats, scene::Progress& progress) {
  RenderOutput out = render(request, progress);
  add_to_statistics(out.figures, stats);
  return out;
}

}  // namespace thrifty::gather
