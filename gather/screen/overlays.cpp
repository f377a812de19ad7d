#include "gather/screen/overlays.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "gather/screen/pixel_loop.h"
#include "lang/numerics/luminance.h"

namespace thrifty::gather {
namespace {

constexpr float kDepthTolerance = 1e-2f;         ///< relative slack of the edge-versus-surface depth test
constexpr float kSamplesPerPixelOfEdge = 3.0f;   ///< points stepped per projected pixel of edge length
constexpr float kDarkDisplay = 0.5f;             ///< linear display value below which a pixel counts as dark

// Every edge of the mesh once, as (lower vertex index << 32 | higher), sorted.
std::vector<std::uint64_t> unique_edges(const solver::LeafMesh& mesh) {
  std::vector<std::uint64_t> edges;
  edges.reserve(mesh.indices.size());
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3)
    for (int k = 0; k < 3; ++k) {
      std::uint64_t a = mesh.indices[t + k], b = mesh.indices[t + (k + 1) % 3];
      edges.push_back(std::min(a, b) << 32 | std::max(a, b));
    }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  return edges;
}

// Black over pixels that display brighter than kDarkDisplay, display white over darker ones and the background.
glm::vec3 line_colour(glm::vec3 under, float exposure) {
  return numerics::luminance(under) * exposure > kDarkDisplay ? glm::vec3(0.0f) : glm::vec3(1.0f / exposure);
}

// Moves `a` along a -> b onto the plane `near` in front of the eye if it lies behind it; false if both do.
bool clip_to_near(glm::vec3& a, glm::vec3& b, const Camera& camera, float near) {
  float za = glm::dot(a - camera.location(), camera.forward());
  float zb = glm::dot(b - camera.location(), camera.forward());
  if (za <= near && zb <= near) return false;
  if (za <= near) a = a + (near - za) / (zb - za) * (b - a);
  if (zb <= near) b = b + (near - zb) / (za - zb) * (a - b);
  return true;
}

void draw_edge(glm::vec3 a, glm::vec3 b, const Camera& camera, const std::vector<float>& depth, const Image& base,
               float exposure, Image& out) {
  float near = 1e-4f * std::max(1e-3f, glm::length(b - a));
  if (!clip_to_near(a, b, camera, near)) return;
  auto pa = camera.project(a, 0.5f * near), pb = camera.project(b, 0.5f * near);
  if (!pa || !pb) return;
  float pixels = glm::length(glm::vec2(*pb) - glm::vec2(*pa));
  float cap = 4.0f * static_cast<float>(out.width + out.height);
  int steps = static_cast<int>(std::ceil(std::min(cap, kSamplesPerPixelOfEdge * pixels))) + 1;
  for (int i = 0; i <= steps; ++i) {
    glm::vec3 p = glm::mix(a, b, static_cast<float>(i) / static_cast<float>(steps));
    auto q = camera.project(p, 0.5f * near);
    if (!q) continue;
    int x = static_cast<int>(std::floor(q->x)), y = static_cast<int>(std::floor(q->y));
    if (x < 0 || y < 0 || x >= out.width || y >= out.height) continue;
    float surface = depth[static_cast<std::size_t>(y) * out.width + x];
    if (glm::length(p - camera.location()) <= surface * (1.0f + kDepthTolerance))
      out.at(x, y) = line_colour(base.at(x, y), exposure);
  }
}

}  // namespace

Image sample_count_image(const std::vector<SampleCounts>& per_pixel, int width, int height, int points_per_pixel,
                         int samples_N) {
  Image image(width, height);
  double scale = 1.0 / (static_cast<double>(std::max(1, points_per_pixel)) * std::max(1, samples_N));
  for (std::size_t i = 0; i < per_pixel.size() && i < image.pixels.size(); ++i)
    image.pixels[i] = glm::vec3(static_cast<float>(per_pixel[i].visibility * scale),
                                static_cast<float>(per_pixel[i].form_factor * scale), 0.0f);
  return image;
}

std::vector<float> leaf_depth_buffer(const LeafMeshView& view, const Camera& camera, int width, int height) {
  std::vector<float> depth(static_cast<std::size_t>(std::max(0, width)) * std::max(0, height),
                           std::numeric_limits<float>::infinity());
  for_each_pixel(width, height, "mesh", scene::silent_progress(), [&](int x, int y) {
    LeafHit hit = view.intersect(camera.ray({static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f}));
    if (hit.valid) depth[static_cast<std::size_t>(y) * width + x] = hit.t;
  });
  return depth;
}

Image draw_leaf_mesh(const Image& base, const LeafMeshView& view, const Camera& camera,
                     const std::vector<float>& depth, float exposure) {
  Image out = base;
  if (!(exposure > 0.0f) || !std::isfinite(exposure)) exposure = 1.0f;
  const solver::LeafMesh& mesh = view.mesh();
  for (std::uint64_t edge : unique_edges(mesh))
    draw_edge(mesh.positions[edge >> 32], mesh.positions[edge & 0xffffffffu], camera, depth, base, exposure, out);
  return out;
}

}  // namespace thrifty::gather
