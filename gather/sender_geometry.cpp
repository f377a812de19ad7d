#include "gather/sender_geometry.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>

#include "solver/form_factor.h"

namespace thrifty::gather {

glm::vec3 sender_radiosity_towards(const solver::Node& s, glm::vec3 x) {
  if (s.kind == solver::NodeKind::surface && s.double_sided && glm::dot(s.normal, x - s.centroid) < 0.0f)
    return glm::max(s.B - s.Be, glm::vec3(0.0f));
  return s.B;
}

float triangle_form_factor(const solver::Node& s, glm::vec3 x, glm::vec3 n, bool receiver_two_sided) {
  glm::vec3 p1 = s.corner[1], p2 = s.corner[2];
  if (s.double_sided && glm::dot(s.normal, x - s.corner[0]) < 0.0f) std::swap(p1, p2);
  float f = solver::point_to_triangle_form_factor(x, n, s.corner[0], p1, p2);
  if (receiver_two_sided) f += solver::point_to_triangle_form_factor(x, -n, s.corner[0], p1, p2);
  return std::min(f, 1.0f);
}

float cluster_form_factor(const solver::Node& c, glm::vec3 x, glm::vec3 n, bool receiver_two_sided) {
  glm::vec3 d = c.centroid - x;
  float dist = glm::length(d);
  if (!(dist > 0.0f)) return 0.0f;
  float cos_x = glm::dot(n, d) / dist;
  cos_x = receiver_two_sided ? std::fabs(cos_x) : std::max(0.0f, cos_x);
  float r = std::max(dist, c.radius);
  return std::min(1.0f, c.area * cos_x / (4.0f * glm::pi<float>() * r * r));
}

float sender_form_factor(const solver::Node& s, glm::vec3 x, glm::vec3 n, bool receiver_two_sided) {
  if (s.kind == solver::NodeKind::surface) return triangle_form_factor(s, x, n, receiver_two_sided);
  return cluster_form_factor(s, x, n, receiver_two_sided);
}

float sender_diameter(const solver::Node& s) {
  if (s.kind == solver::NodeKind::cluster) return glm::length(s.box_hi - s.box_lo);
  return std::max({glm::length(s.corner[1] - s.corner[0]), glm::length(s.corner[2] - s.corner[1]),
                   glm::length(s.corner[0] - s.corner[2])});
}

}  // namespace thrifty::gather
