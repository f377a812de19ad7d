#pragma once
// A hand-built HR solution for gather tests, independent of the solver: a floor grid of leaf triangles lit
// directly by square area lights, every floor leaf linked to every light triangle, visibility measured with
// stratified rays, an optional black square occluder between them.
#include <memory>
#include <optional>
#include <vector>

#include <glm/vec3.hpp>

#include "solver/input_geometry.h"
#include "solver/solution.h"

namespace thrifty::gather::testing {

struct SquareLight {
  glm::vec3 centre;
  float size;          // edge length; the light faces -z
  glm::vec3 radiance;  // L_e
};

struct HandSceneSpec {
  int grid = 12;                   // floor cells per side, [-1, 1]^2 at z = 0, two triangles per cell
  glm::vec3 rho{0.5f};
  std::vector<SquareLight> lights;
  std::optional<glm::vec3> occluder_centre;  // a black square facing +z
  float occluder_size = 0.3f;
  int shadow_rays = 16;
};

struct HandScene {
  std::unique_ptr<solver::InputGeometry> geometry;
  solver::Solution solution;
  std::vector<std::uint32_t> floor_triangles;  // leaf-mesh triangle index == floor triangle index
};

HandScene make_hand_scene(const HandSceneSpec& spec);

/// A surface node over triangle (a, b, c) with its derived fields (normal, area, centroid, ball, box) and
/// reflectance 0.5, for solutions built by hand.
solver::Node surface(glm::vec3 a, glm::vec3 b, glm::vec3 c, solver::NodeId parent, std::uint32_t input);

}  // namespace thrifty::gather::testing
