#pragma once
/// The scene's textures at the shading points of the gathers (docs/rendering.md, "Textures"): the radiosity
/// solution reflects each element's mean reflectance; thrifty, brute and the path tracer compute
/// B = Be(x) + rho(x) E with rho(x) the texture's reflectance at the point and Be(x) its emitted exitance there
/// (lang/scene/texture.h; the solution emitted the mean).
#include <cstdint>

#include <glm/vec3.hpp>

#include "lang/scene/scene.h"
#include "solver/input_geometry.h"

namespace thrifty::gather {

class SurfaceTextures {
 public:
  /// No textures: every point reflects its triangle's material.
  SurfaceTextures() = default;
  /// Both must outlive this; `geometry` must be built from `scene` (its triangles name the scene's meshes).
  SurfaceTextures(const scene::Scene& scene, const solver::InputGeometry& geometry)
      : scene_(&scene), geometry_(&geometry) {}

  /// The reflectance at world point x of input triangle `triangle`: its mesh's texture's there, or `mean` (its
  /// material's) when the mesh has none. Pure, so images stay the same whatever the thread count.
  glm::vec3 rho(std::uint32_t triangle, glm::vec3 x, glm::vec3 mean) const {
    const scene::Texture* texture = texture_of(triangle);
    return texture ? scene::texture_reflectance(*texture, x) : mean;
  }

  /// The emitted exitance (pi L_e) at world point x of input triangle `triangle`, front side only: its texture's
  /// there where it has an emitting one, else `mean` (the triangle's Be). A triangle whose mean is 0 emits
  /// nothing anywhere (the back copy of a double-sided one among them).
  glm::vec3 Be(std::uint32_t triangle, glm::vec3 x, glm::vec3 mean) const {
    if (mean == glm::vec3(0.0f)) return mean;
    const scene::Texture* texture = texture_of(triangle);
    if (!texture || !scene::texture_emits(*texture)) return mean;
    return 3.14159265f * scene::texture_emission(*texture, x);
  }

 private:
  const scene::Texture* texture_of(std::uint32_t triangle) const {
    if (!scene_ || scene_->textures.empty() || triangle >= geometry_->triangles.size()) return nullptr;
    const std::uint32_t mesh = geometry_->triangles[triangle].mesh;
    if (mesh >= scene_->meshes.size()) return nullptr;
    const std::uint32_t texture = scene_->meshes[mesh].texture;
    return texture < scene_->textures.size() ? &scene_->textures[texture] : nullptr;
  }

  const scene::Scene* scene_ = nullptr;
  const solver::InputGeometry* geometry_ = nullptr;
};

}  // namespace thrifty::gather
