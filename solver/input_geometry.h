#pragma once
/// The scene's triangles flattened into one list with their materials, plus a ray tracer over them.
/// Both the radiosity solver and the path tracer start from this.
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "lang/scene/diagnostic.h"
#include "lang/scene/scene.h"
#include "solver/ray_tracer.h"

namespace thrifty::solver {

inline constexpr std::uint32_t kNoTwin = 0xFFFFFFFFu;

/// One input triangle in world space. A double-sided surface is two input triangles at the same place, one per
/// side, each the other's `twin`: the back copy has the reverse winding and no emission. Each side so receives
/// only from its own half-space and has its own radiosity (docs/solver.md, "Double-sided surfaces").
struct InputTriangle {
  glm::vec3 p[3];
  glm::vec3 normal;           ///< front normal, normalize(cross(p1 - p0, p2 - p0))
  float area = 0.0f;
  glm::vec3 rho{0.0f};        ///< diffuse reflectance
  glm::vec3 Be{0.0f};         ///< emitted exitance, pi * L_e (front side only)
  std::uint32_t mesh = 0;     ///< index into Scene::meshes
  std::uint32_t material = 0; ///< index into Scene::materials
  std::uint32_t twin = kNoTwin;  ///< the other side of a double-sided surface, or kNoTwin
  bool casts_shadow = true;   ///< false: its mesh is `no_shadow`, seen by camera rays only (RayTracer)
};

struct InputGeometry {
  std::vector<InputTriangle> triangles;
  RayTracer tracer;           ///< over `triangles`, same order; a ray meets the side of a twin pair facing it
  glm::vec3 box_lo{0.0f}, box_hi{0.0f};
};

/// Flattens the scene. Zero-area or non-finite triangles are dropped with a warning at their mesh's location.
InputGeometry build_input_geometry(const scene::Scene& scene, scene::Diagnostics& diagnostics);

}  // namespace thrifty::solver
