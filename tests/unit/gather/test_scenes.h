#pragma once
// Small scenes built directly as scene::Scene structs for the render tests.
#include <cstring>
#include <utility>

#include <glm/geometric.hpp>

#include "gather/render.h"
#include "lang/scene/diagnostic.h"
#include "lang/scene/progress.h"
#include "lang/scene/scene.h"
#include "solver/input_geometry.h"
#include "solver/solution.h"

namespace thrifty::gather::test {

/// Adds a material and returns its index.
inline std::uint32_t add_material(scene::Scene& s, glm::vec3 rho, glm::vec3 emission) {
  scene::Material m;
  m.diffuse = rho;
  m.emission = emission;
  s.materials.push_back(m);
  return static_cast<std::uint32_t>(s.materials.size() - 1);
}

/// Adds the quad a b c d (a planar parallelogram) as one mesh whose front faces along `front`.
inline void add_quad(scene::Scene& s, std::uint32_t material, glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 d,
                     glm::vec3 front, bool double_sided = false) {
  scene::Mesh mesh;
  mesh.material = material;
  mesh.double_sided = double_sided;
  mesh.positions = {a, b, c, d};
  if (glm::dot(glm::cross(b - a, c - a), front) > 0.0f)
    mesh.indices = {0, 1, 2, 0, 2, 3};
  else
    mesh.indices = {0, 2, 1, 0, 3, 2};
  s.meshes.push_back(std::move(mesh));
}

/// The closed box [-1, 1]^3 with inward-facing walls of one material.
inline void add_closed_box(scene::Scene& s, std::uint32_t material) {
  for (int axis = 0; axis < 3; ++axis)
    for (float side : {-1.0f, 1.0f}) {
      int u = (axis + 1) % 3, v = (axis + 2) % 3;
      glm::vec3 corner[4];
      float du[4] = {-1, 1, 1, -1}, dv[4] = {-1, -1, 1, 1};
      for (int k = 0; k < 4; ++k) {
        corner[k][axis] = side;
        corner[k][u] = du[k];
        corner[k][v] = dv[k];
      }
      glm::vec3 inward(0.0f);
      inward[axis] = -side;
      add_quad(s, material, corner[0], corner[1], corner[2], corner[3], inward);
    }
}

inline scene::Camera camera_at(glm::vec3 location, glm::vec3 look_at, double fov = 60.0) {
  scene::Camera c;
  c.location = location;
  c.look_at = look_at;
  c.fov = fov;
  return c;
}

/// Settings for a small image.
inline scene::Settings small_settings(scene::GatherMethod method, int size, int path_samples = 16) {
  scene::Settings s;
  s.image.width = size;
  s.image.height = size;
  s.gather.method = method;
  s.gather.path_samples = path_samples;
  return s;
}

inline solver::InputGeometry geometry_of(const scene::Scene& s) {
  scene::Diagnostics diagnostics;
  return solver::build_input_geometry(s, diagnostics);
}

/// The fine solution of the furnace-box tests (min_area 0.064, error 1e-5, one thread): fine enough that every
/// leaf of a closed box of one material is within a fraction of a percent of L_e / (1 - rho).
inline solver::Solution solve_fine(const solver::InputGeometry& g) {
  scene::RadiositySettings settings;
  settings.min_area = 0.064;
  settings.error = 1e-5;
  scene::Statistics stats;
  return solver::solve(g, settings, 1, stats, scene::silent_progress());
}

inline bool bit_identical(const Image& a, const Image& b) {
  return a.width == b.width && a.height == b.height &&
         std::memcmp(a.pixels.data(), b.pixels.data(), a.pixels.size() * sizeof(glm::vec3)) == 0;
}

}  // namespace thrifty::gather::test
