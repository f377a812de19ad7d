#pragma once
/// Measurements of triangle sets for the shape tests: area, enclosed volume, closedness, outwardness.
#include <cmath>
#include <map>
#include <utility>

#include <glm/geometric.hpp>

#include "lang/shapes.h"

namespace thrifty::lang::test {

inline glm::dvec3 corner(const TriangleSet& set, std::size_t t, int k) {
  return glm::dvec3(set.positions[set.indices[3 * t + k]]);
}

inline std::size_t triangle_count(const TriangleSet& set) { return set.indices.size() / 3; }

/// Twice the area vector of triangle t: cross(b - a, c - a), along its front normal.
inline glm::dvec3 area_vector(const TriangleSet& set, std::size_t t) {
  const glm::dvec3 a = corner(set, t, 0);
  return glm::cross(corner(set, t, 1) - a, corner(set, t, 2) - a);
}

/// Total surface area.
inline double area(const TriangleSet& set) {
  double sum = 0.0;
  for (std::size_t t = 0; t < triangle_count(set); ++t) sum += glm::length(area_vector(set, t)) / 2.0;
  return sum;
}

/// Divergence theorem with F = x: sum of dot(centroid, normal) * area / 3, the enclosed volume when closed and
/// facing out (negative when facing in).
inline double enclosed_volume(const TriangleSet& set) {
  double sum = 0.0;
  for (std::size_t t = 0; t < triangle_count(set); ++t) {
    const glm::dvec3 centroid = (corner(set, t, 0) + corner(set, t, 1) + corner(set, t, 2)) / 3.0;
    const glm::dvec3 doubled = area_vector(set, t);
    const double a = glm::length(doubled) / 2.0;
    sum += glm::dot(centroid, doubled / glm::length(doubled)) * a / 3.0;
  }
  return sum;
}

/// True when every directed edge (by index) is matched by exactly one opposite edge: closed and consistently
/// wound.
inline bool closed_and_consistent(const TriangleSet& set) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> edges;
  for (std::size_t t = 0; t < triangle_count(set); ++t) {
    for (int k = 0; k < 3; ++k) ++edges[{set.indices[3 * t + k], set.indices[3 * t + (k + 1) % 3]}];
  }
  for (const auto& [edge, count] : edges) {
    auto opposite = edges.find({edge.second, edge.first});
    if (count != 1 || opposite == edges.end() || opposite->second != 1) return false;
  }
  return true;
}

/// Number of triangles whose front faces away from `inside` (for convex shapes: those not facing out).
inline std::size_t count_facing_inward(const TriangleSet& set, glm::dvec3 inside) {
  std::size_t inward = 0;
  for (std::size_t t = 0; t < triangle_count(set); ++t) {
    const glm::dvec3 centroid = (corner(set, t, 0) + corner(set, t, 1) + corner(set, t, 2)) / 3.0;
    if (glm::dot(centroid - inside, area_vector(set, t)) <= 0.0) ++inward;
  }
  return inward;
}

/// True when every position is finite.
inline bool all_finite(const TriangleSet& set) {
  for (const glm::vec3& p : set.positions) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) return false;
  }
  return true;
}

}  // namespace thrifty::lang::test
