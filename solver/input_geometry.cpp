#include "solver/input_geometry.h"

#include <algorithm>
#include <cmath>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>

namespace thrifty::solver {
namespace {

bool finite(glm::vec3 p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

std::string mesh_label(const scene::Mesh& mesh, std::size_t index) {
  return mesh.name.empty() ? "object " + std::to_string(index + 1) : "object '" + mesh.name + "'";
}

// Appends the mesh's usable triangles; returns how many were dropped as degenerate or non-finite.
std::size_t append_mesh(const scene::Scene& scene, std::uint32_t mesh_index, std::vector<InputTriangle>& out) {
  const scene::Mesh& mesh = scene.meshes[mesh_index];
  const scene::Material& material = scene.materials.at(mesh.material);
  std::size_t dropped = 0;
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    InputTriangle tri;
    for (int k = 0; k < 3; ++k) tri.p[k] = mesh.positions.at(mesh.indices[t + k]);
    glm::vec3 c = glm::cross(tri.p[1] - tri.p[0], tri.p[2] - tri.p[0]);
    float twice_area = glm::length(c);
    // Relative test: a sliver whose area is tiny against its longest edge squared has no usable normal.
    float longest = std::max({glm::length(tri.p[1] - tri.p[0]), glm::length(tri.p[2] - tri.p[1]),
                              glm::length(tri.p[0] - tri.p[2])});
    if (!finite(tri.p[0]) || !finite(tri.p[1]) || !finite(tri.p[2]) || !std::isfinite(twice_area) ||
        !(twice_area > 1e-12f * longest * longest)) {
      ++dropped;
      continue;
    }
    tri.normal = c / twice_area;
    tri.area = 0.5f * twice_area;
    tri.rho = material.diffuse;
    tri.Be = glm::pi<float>() * material.emission;
    tri.mesh = mesh_index;
    tri.material = mesh.material;
    tri.casts_shadow = mesh.casts_shadow;
    if (!mesh.double_sided) {
      out.push_back(tri);
      continue;
    }
    // The back side: reverse winding, no emission (emission is front-only).
    InputTriangle back = tri;
    std::swap(back.p[1], back.p[2]);
    back.normal = -tri.normal;
    back.Be = glm::vec3(0.0f);
    tri.twin = static_cast<std::uint32_t>(out.size() + 1);
    back.twin = static_cast<std::uint32_t>(out.size());
    out.push_back(tri);
    out.push_back(back);
  }
  return dropped;
}

std::vector<glm::vec3> corners_of(const std::vector<InputTriangle>& triangles) {
  std::vector<glm::vec3> corners;
  corners.reserve(3 * triangles.size());
  for (const InputTriangle& t : triangles) corners.insert(corners.end(), {t.p[0], t.p[1], t.p[2]});
  return corners;
}

}  // namespace

InputGeometry build_input_geometry(const scene::Scene& scene, scene::Diagnostics& diagnostics) {
  std::vector<InputTriangle> triangles;
  triangles.reserve(scene.triangle_count());
  for (std::uint32_t m = 0; m < scene.meshes.size(); ++m) {
    std::size_t dropped = append_mesh(scene, m, triangles);
    if (dropped > 0)
      diagnostics.warning(scene.meshes[m].where, mesh_label(scene.meshes[m], m) + " has " + std::to_string(dropped) +
                                                     " degenerate or non-finite triangle(s); they are ignored");
  }
  std::vector<glm::vec3> corners = corners_of(triangles);
  std::vector<std::uint8_t> front_only(triangles.size());
  std::vector<std::uint8_t> no_shadow(triangles.size());
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    front_only[t] = triangles[t].twin != kNoTwin ? 1 : 0;
    no_shadow[t] = triangles[t].casts_shadow ? 0 : 1;
  }
  glm::vec3 lo(0.0f), hi(0.0f);
  if (!corners.empty()) lo = hi = corners[0];
  for (const glm::vec3& p : corners) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  return InputGeometry{std::move(triangles), RayTracer(corners, front_only, no_shadow), lo, hi};
}

}  // namespace thrifty::solver
