#include "solver/form_factor.h"

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>

namespace thrifty::solver {
namespace {

// Keeps the part of the polygon strictly in front of x's tangent plane (one Sutherland-Hodgman pass).
// A triangle clipped by one plane has at most 4 corners.
int clip_to_tangent_plane(glm::vec3 x, glm::vec3 n, const glm::vec3 (&in)[3], glm::vec3 (&out)[4]) {
  constexpr float kEps = 1e-7f;
  float h[3];
  for (int i = 0; i < 3; ++i) h[i] = glm::dot(n, in[i] - x);
  int count = 0;
  for (int i = 0; i < 3; ++i) {
    int j = (i + 1) % 3;
    bool in_i = h[i] > kEps, in_j = h[j] > kEps;
    if (in_i) out[count++] = in[i];
    if (in_i != in_j) {
      float t = (h[i] - kEps) / (h[i] - h[j]);
      out[count++] = in[i] + t * (in[j] - in[i]);
    }
  }
  return count;
}

}  // namespace

float point_to_triangle_form_factor(glm::vec3 x, glm::vec3 n_x, glm::vec3 p0, glm::vec3 p1, glm::vec3 p2) {
  glm::vec3 n_s = glm::cross(p1 - p0, p2 - p0);
  if (glm::dot(n_s, x - p0) <= 0.0f) return 0.0f;  // x is behind the sender
  const glm::vec3 corners[3] = {p0, p1, p2};
  glm::vec3 poly[4];
  int n = clip_to_tangent_plane(x, n_x, corners, poly);
  if (n < 3) return 0.0f;
  // Lambert's formula: sum of edge angles times the cosine of each edge plane's normal with n_x.
  double sum = 0.0;
  for (int i = 0; i < n; ++i) {
    glm::dvec3 a = glm::dvec3(poly[i] - x), b = glm::dvec3(poly[(i + 1) % n] - x);
    glm::dvec3 c = glm::cross(b, a);
    double len = glm::length(c);
    if (len < 1e-20) continue;
    double gamma = std::atan2(len, glm::dot(a, b));
    sum += gamma * glm::dot(glm::dvec3(n_x), c / len);
  }
  return static_cast<float>(std::fabs(sum) / (2.0 * glm::pi<double>()));
}

float point_to_point_kernel(glm::vec3 x, glm::vec3 n_x, glm::vec3 y, glm::vec3 n_y) {
  glm::vec3 d = y - x;
  float r2 = glm::dot(d, d);
  if (r2 <= 0.0f) return 0.0f;
  float cos_x = glm::dot(n_x, d), cos_y = -glm::dot(n_y, d);
  if (cos_x <= 0.0f || cos_y <= 0.0f) return 0.0f;
  return cos_x * cos_y / (glm::pi<float>() * r2 * r2);
}

}  // namespace thrifty::solver
