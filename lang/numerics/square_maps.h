#pragma once
/// Maps of a uniform point of the unit square onto triangles and the hemisphere, shared by the solver's shadow
/// rays, the final gather's sender samples and the path tracer. Pure; thread-safe.
#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace thrifty::numerics {

/// Heitz (2019) low-distortion map of the unit square to barycentrics (b1, b2) of a triangle: the point is
/// p0 + b1 (p1 - p0) + b2 (p2 - p0). Area-uniform, and it keeps strata of the square compact on the triangle.
inline glm::vec2 heitz_triangle_map(glm::vec2 u) {
  if (u.y > u.x) return {0.5f * u.x, u.y - 0.5f * u.x};
  return {u.x - 0.5f * u.y, 0.5f * u.y};
}

/// The point of triangle (p0, p1, p2) for the unit-square sample `u` (Heitz map).
inline glm::vec3 point_on_triangle(glm::vec2 u, glm::vec3 p0, glm::vec3 p1, glm::vec3 p2) {
  glm::vec2 b = heitz_triangle_map(u);
  return p0 + b.x * (p1 - p0) + b.y * (p2 - p0);
}

/// A uniform point of triangle (p0, p1, p2) from `u` by the classic square-root map (Shirley): cheaper than
/// Heitz's map, with more distortion near p0.
inline glm::vec3 sqrt_triangle_point(const glm::vec3 (&p)[3], glm::vec2 u) {
  float su = std::sqrt(u.x);
  return (1.0f - su) * p[0] + su * (1.0f - u.y) * p[1] + su * u.y * p[2];
}

/// Cosine-weighted direction about unit normal `n` from `u`; pdf = cos / pi.
inline glm::vec3 cosine_direction(glm::vec3 n, glm::vec2 u) {
  // Orthonormal frame from n without branches on the axis (Duff et al.'s construction).
  float sign = n.z >= 0.0f ? 1.0f : -1.0f;
  float a = -1.0f / (sign + n.z);
  float b = n.x * n.y * a;
  glm::vec3 t(1.0f + sign * n.x * n.x * a, sign * b, -sign * n.x);
  glm::vec3 s(b, sign + n.y * n.y * a, -n.y);
  float r = std::sqrt(u.x);
  float phi = 2.0f * glm::pi<float>() * u.y;
  float z = std::sqrt(std::max(0.0f, 1.0f - u.x));
  return glm::normalize(r * std::cos(phi) * t + r * std::sin(phi) * s + z * n);
}

}  // namespace thrifty::numerics
