#pragma once
/// The Monte Carlo reference (method path): an unbiased path tracer over the input triangles, Lambertian only.
/// Scheme (docs/rendering.md): emission seen directly at full weight; at each diffuse vertex, next-event
/// estimation on one emitter triangle chosen by power and a cosine-weighted bounce, the two combined by
/// multiple importance sampling (power heuristic); Russian roulette after 3 bounces.
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "gather/final_gather/surface_textures.h"
#include "gather/screen/camera.h"
#include "gather/screen/pixel_sampling.h"
#include "solver/input_geometry.h"

namespace thrifty::gather {

/// The uniform numbers of a path's first diffuse vertex, so that a pixel's samples can be stratified there
/// (the rest of the path draws from its SampleRng).
struct FirstVertexSample {
  glm::vec2 light{0.5f};   ///< x picks the emitter (then rescaled inside its bin), both place the point on it
  glm::vec2 bounce{0.5f};  ///< the cosine-weighted bounce direction
};

class PathTracer {
 public:
  /// Builds the emitter distribution over `geometry` (which must outlive the tracer). `max_bounces` >= 1 is the
  /// most reflections a path may have (1: direct light only). `textures` (optional, outliving the tracer): each
  /// hit reflects with its texture's reflectance there (docs/rendering.md, "Textures").
  PathTracer(const solver::InputGeometry& geometry, int max_bounces, const SurfaceTextures* textures = nullptr);

  /// Radiance (W / (m^2 sr) per channel) arriving at ray.origin from -ray.direction; one sample, random numbers
  /// from `first` at the first hit (from `rng` if null) and from `rng` after it. Thread-safe.
  glm::vec3 radiance(const Ray& ray, SampleRng& rng, const FirstVertexSample* first = nullptr) const;

  /// Number of emitting triangles (Be > 0).
  std::size_t emitter_count() const { return emitters_.size(); }

 private:
  glm::vec3 direct_light(glm::vec3 x, glm::vec3 n, std::uint32_t self, glm::vec2 u) const;

  const solver::InputGeometry& geometry_;
  int max_bounces_;
  const SurfaceTextures* textures_;
  std::vector<std::uint32_t> emitters_;  ///< emitting triangle indices
  std::vector<float> cdf_;               ///< cumulative power share per emitter, last = 1
  std::vector<float> area_pdf_;          ///< per input triangle: P(pick it) / area, 0 for non-emitters
};

}  // namespace thrifty::gather
