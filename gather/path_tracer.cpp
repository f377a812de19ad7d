#include "gather/path_tracer.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>

#include "gather/final_gather/sobol_sequence.h"
#include "lang/numerics/luminance.h"
#include "lang/numerics/square_maps.h"

namespace thrifty::gather {
namespace {

constexpr int kRouletteAfter = 3;  ///< bounces traced before Russian roulette may end a path

/// Power heuristic (beta = 2) weight of the strategy with density `a` against the one with density `b`.
float power_heuristic(float a, float b) {
  float a2 = a * a, b2 = b * b;
  return a2 + b2 > 0.0f ? a2 / (a2 + b2) : 0.0f;
}

float max_component(glm::vec3 c) { return std::max(c.x, std::max(c.y, c.z)); }

}  // namespace

PathTracer::PathTracer(const solver::InputGeometry& geometry, int max_bounces, const SurfaceTextures* textures)
    : geometry_(geometry), max_bounces_(std::max(1, max_bounces)), textures_(textures), area_pdf_(geometry.triangles.size(), 0.0f) {
  // Emitters are chosen in proportion to their power A * Y(Be); the sum runs in index order (deterministic).
  double total = 0.0;
  std::vector<double> power;
  for (std::uint32_t t = 0; t < geometry.triangles.size(); ++t) {
    const solver::InputTriangle& tri = geometry.triangles[t];
    double p = static_cast<double>(tri.area) * numerics::luminance(tri.Be);
    if (!(p > 0.0)) continue;
    emitters_.push_back(t);
    power.push_back(p);
    total += p;
  }
  double running = 0.0;
  for (std::size_t i = 0; i < emitters_.size(); ++i) {
    running += power[i];
    cdf_.push_back(static_cast<float>(running / total));
    const solver::InputTriangle& tri = geometry.triangles[emitters_[i]];
    area_pdf_[emitters_[i]] = static_cast<float>(power[i] / total / tri.area);
  }
  if (!cdf_.empty()) cdf_.back() = 1.0f;
}

// Next-event estimation at x (unit shading normal n), MIS-weighted against the cosine bounce. Returns
// L_e * cos_x / pdf_solid_angle * w; the caller multiplies by the throughput and rho / pi.
glm::vec3 PathTracer::direct_light(glm::vec3 x, glm::vec3 n, std::uint32_t self, glm::vec2 u) const {
  if (emitters_.empty()) return glm::vec3(0.0f);
  // u.x picks the emitter and is rescaled inside its bin, so a stratified u stays stratified on each emitter.
  std::uint32_t e = emitters_[select_from_cdf(cdf_, u.x)];
  if (e == self) return glm::vec3(0.0f);  // a flat triangle cannot light itself
  const solver::InputTriangle& light = geometry_.triangles[e];
  glm::vec3 y = numerics::sqrt_triangle_point(light.p, u);
  glm::vec3 d = y - x;
  float r2 = glm::dot(d, d);
  if (!(r2 > 0.0f)) return glm::vec3(0.0f);
  glm::vec3 w = d / std::sqrt(r2);
  float cos_x = glm::dot(n, w);
  float cos_y = -glm::dot(light.normal, w);  // emission is front-only
  if (cos_x <= 0.0f || cos_y <= 0.0f) return glm::vec3(0.0f);
  if (geometry_.tracer.occluded(x, y, self, e)) return glm::vec3(0.0f);
  float pdf_light = area_pdf_[e] * r2 / cos_y;
  float pdf_bsdf = cos_x * glm::one_over_pi<float>();
  const glm::vec3 Be = textures_ ? textures_->Be(e, y, light.Be) : light.Be;
  return Be * glm::one_over_pi<float>() * (cos_x / pdf_light * power_heuristic(pdf_light, pdf_bsdf));
}

glm::vec3 PathTracer::radiance(const Ray& ray, SampleRng& rng, const FirstVertexSample* first) const {
  glm::vec3 L(0.0f), beta(1.0f);
  glm::vec3 origin = ray.origin, dir = ray.direction;
  std::uint32_t origin_triangle = solver::kNoTriangle;  // the camera's; then the triangle the path left
  float pdf_bsdf = 0.0f;  // solid-angle density of the bounce that chose `dir`; unused on the primary ray
  for (int bounce = 0;; ++bounce) {
    // The camera sees no_shadow surfaces; the bounces pass through them, as the solver's visibility does.
    const float far = std::numeric_limits<float>::infinity();
    solver::Hit hit = bounce == 0 ? geometry_.tracer.intersect_seen(origin, dir, far, origin_triangle)
                                  : geometry_.tracer.intersect(origin, dir, far, origin_triangle);
    if (!hit.valid) break;
    const solver::InputTriangle& tri = geometry_.triangles[hit.triangle];
    glm::vec3 x = origin + hit.t * dir;
    float cos_front = -glm::dot(tri.normal, dir);
    // Emission, front side only; after a bounce it is MIS-weighted against next-event estimation.
    if (cos_front > 0.0f && area_pdf_[hit.triangle] > 0.0f) {
      float weight = 1.0f;
      if (bounce > 0) weight = power_heuristic(pdf_bsdf, area_pdf_[hit.triangle] * hit.t * hit.t / cos_front);
      const glm::vec3 Be = textures_ ? textures_->Be(hit.triangle, x, tri.Be) : tri.Be;
      L += beta * Be * glm::one_over_pi<float>() * weight;
    }
    if (bounce == max_bounces_) break;
    // A surface seen from behind reflects nothing (the tracer shows a double-sided surface's facing side).
    if (cos_front <= 0.0f) break;
    const glm::vec3 n = tri.normal;
    const glm::vec3 rho = textures_ ? textures_->rho(hit.triangle, x, tri.rho) : tri.rho;
    if (max_component(rho) <= 0.0f) break;
    glm::vec3 reflect = beta * rho;
    bool stratified = first != nullptr && bounce == 0;
    glm::vec2 u_light = stratified ? first->light : rng.uniform2();
    glm::vec2 u_bounce = stratified ? first->bounce : rng.uniform2();
    L += reflect * glm::one_over_pi<float>() * direct_light(x, n, hit.triangle, u_light);
    // Cosine-weighted bounce: f * cos / pdf = rho.
    dir = numerics::cosine_direction(n, u_bounce);
    pdf_bsdf = glm::dot(n, dir) * glm::one_over_pi<float>();
    if (!(pdf_bsdf > 0.0f)) break;
    beta = reflect;
    origin = x;
    origin_triangle = hit.triangle;
    if (bounce + 1 >= kRouletteAfter) {
      // Survival by the vertex's albedo: the path ends at the rate its energy decays, and the throughput of a
      // survivor stays near its value at the first roulette instead of jumping up.
      float survive = std::min(1.0f, max_component(rho));
      if (rng.uniform() >= survive) break;
      beta /= survive;
    }
  }
  return L;
}

}  // namespace thrifty::gather
