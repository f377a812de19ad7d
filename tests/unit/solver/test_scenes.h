#pragma once
// Small scenes assembled in code for the solver tests.
#include <cstdint>

#include <glm/geometric.hpp>

#include "lang/scene/scene.h"
#include "solver/input_geometry.h"
#include "solver/solution.h"

namespace thrifty::solver::testing {

inline std::uint32_t add_material(scene::Scene& s, glm::vec3 diffuse, glm::vec3 emission = glm::vec3(0.0f)) {
  s.materials.push_back({"", diffuse, emission, {}});
  return static_cast<std::uint32_t>(s.materials.size() - 1);
}

// A quad o, o+u, o+u+v, o+v as two triangles; its front faces along `front` (u and v are swapped if needed).
inline void add_quad(scene::Mesh& m, glm::vec3 o, glm::vec3 u, glm::vec3 v, glm::vec3 front) {
  if (glm::dot(glm::cross(u, v), front) < 0.0f) std::swap(u, v);
  auto base = static_cast<std::uint32_t>(m.positions.size());
  m.positions.insert(m.positions.end(), {o, o + u, o + u + v, o + v});
  m.indices.insert(m.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
}

inline scene::Mesh& add_mesh(scene::Scene& s, std::uint32_t material, bool double_sided = false) {
  s.meshes.emplace_back();
  s.meshes.back().material = material;
  s.meshes.back().double_sided = double_sided;
  return s.meshes.back();
}

// The six faces of the box [lo, hi], facing inwards or outwards.
inline void add_box(scene::Mesh& m, glm::vec3 lo, glm::vec3 hi, bool inward) {
  glm::vec3 e = hi - lo, c = 0.5f * (lo + hi);
  for (int axis = 0; axis < 3; ++axis) {
    glm::vec3 u(0.0f), v(0.0f);
    u[(axis + 1) % 3] = e[(axis + 1) % 3];
    v[(axis + 2) % 3] = e[(axis + 2) % 3];
    for (int side = 0; side < 2; ++side) {
      glm::vec3 o = lo;
      if (side == 1) o[axis] = hi[axis];
      glm::vec3 face_centre = o + 0.5f * (u + v);
      glm::vec3 out = face_centre - c;
      add_quad(m, o, u, v, inward ? -out : out);
    }
  }
}

inline InputGeometry geometry_of(const scene::Scene& s) {
  scene::Diagnostics d;
  return build_input_geometry(s, d);
}

inline Solution solve_quietly(const InputGeometry& g, const scene::RadiositySettings& settings,
                              scene::Statistics* stats_out = nullptr, std::uint64_t seed = 1) {
  scene::Statistics stats;
  Solution sol = solve(g, settings, seed, stats, scene::silent_progress());
  if (stats_out) *stats_out = stats;
  return sol;
}

}  // namespace thrifty::solver::testing
