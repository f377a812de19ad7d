#include "gather/tiled_render.h"

#include <algorithm>
#include <atomic>
#include <cstring>

#include "gather/final_gather/final_gather.h"
#include "gather/final_gather/sobol_sequence.h"
#include "gather/path_tracer.h"
#include "gather/screen/camera.h"
#include "gather/screen/coherence_map.h"
#include "gather/screen/leaf_mesh_view.h"
#include "gather/screen/overlays.h"
#include "gather/screen/pixel_sampling.h"
#include "lang/numerics/hash.h"

namespace thrifty::gather {
namespace {

/// What every method needs to walk the image.
struct Frame {
  Camera camera{scene::Camera{}, 1, 1};  // replaced before use
  int width = 0, height = 0;
  int antialias = 1;
  std::uint64_t seed = 0;
};

std::size_t index_in(const PixelRect& rect, int x, int y) {
  return static_cast<std::size_t>(y - rect.y0) * static_cast<std::size_t>(rect.width()) +
         static_cast<std::size_t>(x - rect.x0);
}

// Method path, one pixel: path_samples samples, placed like the other methods' samples (centre, or n x n strata).
glm::vec3 path_pixel(const PathTracer& tracer, const Frame& frame, int samples, int x, int y) {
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
  return sum / static_cast<float>(samples);
}

// Method radiosity, one pixel: Gouraud over the leaf mesh, antialias^2 samples.
glm::vec3 radiosity_pixel(const LeafMeshView& view, const Frame& frame, int x, int y) {
  std::uint64_t pixel = pixel_index(x, y, frame.width);
  int samples = frame.antialias * frame.antialias;
  glm::vec3 sum(0.0f);
  for (int k = 0; k < samples; ++k) {
    SampleRng rng(frame.seed, pixel, static_cast<std::uint64_t>(k));
    sum += view.gouraud_radiance(view.intersect(frame.camera.ray(sample_position(x, y, k, frame.antialias, rng))));
  }
  return sum / static_cast<float>(samples);
}

Image render_radiosity(const LeafMeshView& view, const Frame& frame, std::string_view phase,
                       scene::Progress& progress) {
  Image image(frame.width, frame.height);
  for_each_pixel(frame.width, frame.height, phase, progress,
                 [&](int x, int y) { image.at(x, y) = radiosity_pixel(view, frame, x, y); });
  return image;
}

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

// How many pixel samples of the whole image see and shade each leaf triangle: the final gather prepares only what
// they use. Counted over every pixel whatever the tile asked for, so the preparation is the same in every tile.
// Integer counts, so the result does not depend on the order the threads add them in.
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

std::string missing_input(const RenderRequest& request) {
  if (!request.scene) return "no scene to render";
  if (!request.camera && !request.scene->camera) return "the scene has no camera";
  if (!request.geometry) return "no input geometry";
  bool needs_solution = request.settings.gather.method != scene::GatherMethod::path;
  if (needs_solution && !request.solution) return "this method needs a radiosity solution";
  return {};
}

}  // namespace

StitchedImage stitch(std::span<const TilePixels> tiles, int width, int height) {
  StitchedImage out{Image(width, height), {}, 0};
  bool counted = std::any_of(tiles.begin(), tiles.end(), [](const TilePixels& t) { return !t.counts.empty(); });
  if (counted) out.counts.resize(static_cast<std::size_t>(width) * height);
  for (const TilePixels& t : tiles)
    for (int y = t.rect.y0; y < t.rect.y1; ++y)
      for (int x = t.rect.x0; x < t.rect.x1; ++x) {
        out.image.at(x, y) = t.radiance[index_in(t.rect, x, y)];
        if (counted && !t.counts.empty())
          out.counts[static_cast<std::size_t>(y) * width + x] = t.counts[index_in(t.rect, x, y)];
        ++out.pixels_covered;
      }
  return out;
}

struct TiledRender::Impl {
  RenderRequest request;
  std::string error;
  Frame frame;
  bool coherent = false;
  std::unique_ptr<LeafMeshView> view;
  SurfaceTextures textures;  // the scene's textures for thrifty, brute and path (method radiosity keeps the mean)
  std::unique_ptr<PathTracer> tracer;
  std::unique_ptr<FinalGather> gather;
  mutable RenderFigures figures;  // render() adds the coherence report
  scene::Stopwatch clock;

  void prepare(scene::Progress& progress);
  void render_coherent_whole(TilePixels& tile, scene::Progress& progress) const;
};

void TiledRender::Impl::prepare(scene::Progress& progress) {
  const scene::Settings& settings = request.settings;
  const scene::Camera& eye = request.camera ? *request.camera : *request.scene->camera;
  frame = Frame{Camera(eye, figures.width, figures.height), figures.width, figures.height,
                std::max(1, settings.gather.antialias), settings.seed};
  const scene::GatherMethod method = settings.gather.method;
  bool needs_view = method != scene::GatherMethod::path || request.want_mesh;
  if (request.solution && needs_view) view = std::make_unique<LeafMeshView>(*request.solution);
  figures.primary_rays = static_cast<double>(frame.width) * frame.height * frame.antialias * frame.antialias;
  if (request.scene && request.geometry) textures = SurfaceTextures(*request.scene, *request.geometry);
  if (method == scene::GatherMethod::path) {
    tracer = std::make_unique<PathTracer>(*request.geometry, settings.gather.path_depth, &textures);
    double pixels = static_cast<double>(frame.width) * frame.height, samples = settings.gather.path_samples;
    figures.primary_rays = pixels * samples;
    figures.path = RenderFigures::Path{pixels * samples, samples, static_cast<double>(tracer->emitter_count())};
  }
  if (method == scene::GatherMethod::thrifty || method == scene::GatherMethod::brute) {
    coherent = settings.gather.coherence > 0;
    figures.gather.emplace();
    scene::Stopwatch visible_clock;
    std::vector<std::uint32_t> seen = samples_per_triangle(*view, frame, coherent, progress);
    figures.gather->visible_seconds = visible_clock.seconds();
    SenderListCache* lists = request.reuse ? &request.reuse->lists() : nullptr;
    gather = std::make_unique<FinalGather>(*request.geometry, *request.solution, settings, progress, seen, lists,
                                           &textures, request.exchange);
    figures.gather->preparation = gather->preparation();
  }
}

// Image-space coherence (gather/screen/coherence_map.h): the gather on a lattice over the whole image,
// interpolated inside coherent blocks.
void TiledRender::Impl::render_coherent_whole(TilePixels& tile, scene::Progress& progress) const {
  const solver::Solution& solution = *request.solution;
  CoherenceInput in;
  in.width = frame.width;
  in.height = frame.height;
  in.antialias = frame.antialias;
  in.block = request.settings.gather.coherence;
  in.jnd = static_cast<float>(request.settings.gather.jnd);
  in.exposure = static_cast<float>(request.settings.image.exposure);
  in.surface = [&](glm::vec2 position) {
    SurfaceSample s{view->intersect(frame.camera.ray(position)), glm::vec3(0.0f)};
    if (s.hit.valid) s.normal = solution.nodes[solution.leaf_mesh.element[s.hit.triangle]].normal;
    return s;
  };
  in.shade = [&](const SurfaceSample& s, SampleCounts& cost) {
    return gather->radiance(s.hit.triangle, s.hit.u, s.hit.v, cost);
  };
  Image image(frame.width, frame.height);
  CoherenceReport report = render_coherent(in, image, tile.counts, progress);
  tile.radiance = std::move(image.pixels);
  RenderFigures::Gather& g = *figures.gather;
  g.coherent = true;
  g.coherence_blocks = report.blocks;
  g.coherence_coherent_blocks = report.coherent_blocks;
  g.coherence_evaluated_fraction = report.subsamples > 0 ? report.evaluated / report.subsamples : 0.0;
}

TiledRender::TiledRender(const RenderRequest& request, scene::Progress& progress) : impl_(std::make_unique<Impl>()) {
  Impl& d = *impl_;
  d.request = request;
  d.figures.width = std::max(1, request.settings.image.width);
  d.figures.height = std::max(1, request.settings.image.height);
  d.error = missing_input(request);
  if (!d.error.empty()) {
    d.figures.error = true;
    return;
  }
  d.prepare(progress);
}

TiledRender::~TiledRender() = default;

const std::string& TiledRender::error() const { return impl_->error; }
bool TiledRender::splits() const { return !impl_->coherent; }
int TiledRender::width() const { return impl_->figures.width; }
int TiledRender::height() const { return impl_->figures.height; }

TilePixels TiledRender::render(const PixelRect& rect, scene::Progress& progress) const {
  const Impl& d = *impl_;
  TilePixels tile{rect, std::vector<glm::vec3>(rect.area(), glm::vec3(0.0f)), {}};
  if (!d.error.empty()) return tile;
  const Frame& frame = d.frame;
  if (d.tracer) {
    const int samples = d.request.settings.gather.path_samples;
    for_each_pixel_in(rect, "gather", progress, [&](int x, int y) {
      tile.radiance[index_in(rect, x, y)] = path_pixel(*d.tracer, frame, samples, x, y);
    });
  } else if (!d.gather) {
    for_each_pixel_in(rect, "gather", progress,
                      [&](int x, int y) { tile.radiance[index_in(rect, x, y)] = radiosity_pixel(*d.view, frame, x, y); });
  } else {
    tile.counts.resize(rect.area());
    if (d.coherent) {
      d.render_coherent_whole(tile, progress);  // the caller asked for the whole image (splits() is false)
      return tile;
    }
    const int samples = frame.antialias * frame.antialias;
    for_each_pixel_in(rect, "gather", progress, [&](int x, int y) {
      glm::vec3 sum(0.0f);
      SampleCounts& cost = tile.counts[index_in(rect, x, y)];
      for (int k = 0; k < samples; ++k) {
        LeafHit hit = primary_hit(*d.view, frame, x, y, k, false);
        if (hit.shaded()) sum += d.gather->radiance(hit.triangle, hit.u, hit.v, cost);
      }
      tile.radiance[index_in(rect, x, y)] = sum / static_cast<float>(samples);
    });
  }
  return tile;
}

PointTimes TiledRender::point_times() const { return impl_->gather ? impl_->gather->point_times() : PointTimes{}; }

RenderOutput TiledRender::assemble(std::span<const TilePixels> tiles, const PointTimes& points,
                                   scene::Progress& progress) const {
  const Impl& d = *impl_;
  RenderOutput out{Image(width(), height()), Image(width(), height()), std::nullopt, d.error, d.figures};
  if (!d.error.empty()) return out;
  StitchedImage whole = stitch(tiles, width(), height());
  out.image = std::move(whole.image);
  if (d.gather) {
    const int samples = d.frame.antialias * d.frame.antialias;
    out.figures.gather->points = points;
    out.sample_counts =
        sample_count_image(whole.counts, width(), height(), samples, d.request.settings.gather.samples);
    reduce_counts(whole.counts, samples, out.figures);
  }
  if (d.request.want_mesh && d.view && !progress.cancelled()) {
    Image base = d.request.settings.gather.method == scene::GatherMethod::radiosity
                     ? out.image
                     : render_radiosity(*d.view, d.frame, "mesh", progress);
    out.mesh = draw_leaf_mesh(base, *d.view, d.frame.camera,
                              leaf_depth_buffer(*d.view, d.frame.camera, width(), height()),
                              static_cast<float>(d.request.settings.image.exposure));
  }
  out.figures.seconds = d.clock.seconds();
  return out;
}

}  // namespace thrifty::gather
