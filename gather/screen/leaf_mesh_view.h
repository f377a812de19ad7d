#pragma once
/// Primary rays against the leaf mesh of a radiosity solution: the first hit of every leaf-mesh method
/// (radiosity, thrifty, brute, and the coherence map and overlays over them), and the Gouraud-shaded radiance that
/// method radiosity shows: B interpolated from the vertex values with the hit's barycentrics, radiance = B / pi.
#include <cstdint>

#include <glm/vec3.hpp>

#include "gather/screen/camera.h"
#include "solver/ray_tracer.h"
#include "solver/solution.h"

namespace thrifty::gather {

/// Where a primary ray meets the leaf mesh.
struct LeafHit {
  bool valid = false;
  bool front = true;         ///< the ray meets the triangle's front side
  float t = 0.0f;            ///< distance along the (unit) ray direction
  std::uint32_t triangle = 0;
  float u = 0.0f, v = 0.0f;  ///< p = (1 - u - v) v0 + u v1 + v v2
  glm::vec3 point{0.0f};

  /// True if the surface reflects towards the eye: its front. (A double-sided surface is two coincident leaf
  /// triangles, one per side, and the ray meets the one facing it.)
  bool shaded() const { return valid && front; }
};

class LeafMeshView {
 public:
  /// Builds a ray tracer over solution.leaf_mesh (which must outlive the view). Throws std::runtime_error if the
  /// ray tracer cannot be made.
  explicit LeafMeshView(const solver::Solution& solution);

  /// The nearest leaf triangle along the ray. Thread-safe.
  LeafHit intersect(const Ray& ray) const;

  /// Gouraud radiance B / pi at the hit (black for a triangle seen from behind, and for a miss). Thread-safe.
  glm::vec3 gouraud_radiance(const LeafHit& hit) const;

  /// The ray tracer over the leaf mesh (triangle i = leaf-mesh triangle i) and the mesh itself.
  const solver::RayTracer& tracer() const { return tracer_; }
  const solver::LeafMesh& mesh() const { return solution_.leaf_mesh; }

 private:
  const solver::Solution& solution_;
  solver::RayTracer tracer_;
};

}  // namespace thrifty::gather
