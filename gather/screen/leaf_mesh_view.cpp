#include "gather/screen/leaf_mesh_view.h"

#include <vector>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>

namespace thrifty::gather {
namespace {

std::vector<glm::vec3> leaf_corners(const solver::LeafMesh& mesh) {
  std::vector<glm::vec3> corners;
  corners.reserve(mesh.indices.size());
  for (std::uint32_t index : mesh.indices) corners.push_back(mesh.positions[index]);
  return corners;
}

}  // namespace

LeafMeshView::LeafMeshView(const solver::Solution& solution)
    : solution_(solution), tracer_(leaf_corners(solution.leaf_mesh), solution.leaf_mesh.front_only) {}

LeafHit LeafMeshView::intersect(const Ray& ray) const {
  LeafHit result;
  solver::Hit hit = tracer_.intersect(ray.origin, ray.direction);
  if (!hit.valid) return result;
  const solver::LeafMesh& mesh = solution_.leaf_mesh;
  result.valid = true;
  result.t = hit.t;
  result.triangle = hit.triangle;
  result.u = hit.u;
  result.v = hit.v;
  result.point = ray.origin + hit.t * ray.direction;
  const glm::vec3& p0 = mesh.positions[mesh.indices[3 * hit.triangle]];
  const glm::vec3& p1 = mesh.positions[mesh.indices[3 * hit.triangle + 1]];
  const glm::vec3& p2 = mesh.positions[mesh.indices[3 * hit.triangle + 2]];
  result.front = glm::dot(glm::cross(p1 - p0, p2 - p0), ray.direction) < 0.0f;
  return result;
}

glm::vec3 LeafMeshView::gouraud_radiance(const LeafHit& hit) const {
  if (!hit.shaded()) return glm::vec3(0.0f);
  const solver::LeafMesh& mesh = solution_.leaf_mesh;
  const std::uint32_t* corner = &mesh.indices[3 * hit.triangle];
  glm::vec3 B = (1.0f - hit.u - hit.v) * mesh.vertex_B[corner[0]] + hit.u * mesh.vertex_B[corner[1]] +
                hit.v * mesh.vertex_B[corner[2]];
  return B * glm::one_over_pi<float>();
}

}  // namespace thrifty::gather
