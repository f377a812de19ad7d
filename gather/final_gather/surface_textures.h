#pragma once
/// The scene's textures at the shading points of the gathers (docs/rendering.md, "Textures"): the radiosity
/// solution reflects each element's mean reflectance; thrifty, brute and the path tracer compute
/// B = Be + rho(x) E with rho(x) the texture's reflectance at the point (lang/scene/texture.h).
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
    if (!scene_ || scene_->textures.empty() || triangle >= geometry_->triangles.size()) return mean;
    const std::uint32_t mesh = geometry_->triangles[triangle].mesh;
    if (mesh >= scene_->meshes.size()) return mean;
    const std::uint32_t texture = scene_->meshes[mesh].texture;
    if (texture >= scene_->textures.size()) return mean;
    return scene::texture_reflectance(scene_->textures[texture], x);
  }

 private:
  const scene::Scene* scene_ = nullptr;
  const solver::InputGeometry* geometry_ = nullptr;
};

}  // namespace thrifty::gather
