#include "gather/final_gather/sender_geometry.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>

#include "lang/numerics/luminance.h"
#include "solver/form_factor.h"

namespace thrifty::gather {

float triangle_form_factor(const solver::Node& s, glm::vec3 x, glm::vec3 n) {
  return std::min(solver::point_to_triangle_form_factor(x, n, s.corner[0], s.corner[1], s.corner[2]), 1.0f);
}

float cluster_form_factor(const solver::Node& c, glm::vec3 x, glm::vec3 n) {
  glm::vec3 d = c.centroid - x;
  float dist = glm::length(d);
  if (!(dist > 0.0f)) return 0.0f;
  float cos_x = glm::dot(n, d) / dist;
  cos_x = std::max(0.0f, cos_x);
  float r = std::max(dist, c.radius);
  return std::min(1.0f, c.area * cos_x / (4.0f * glm::pi<float>() * r * r));
}

float sender_form_factor(const solver::Node& s, glm::vec3 x, glm::vec3 n) {
  if (s.kind == solver::NodeKind::surface) return triangle_form_factor(s, x, n);
  return cluster_form_factor(s, x, n);
}

namespace {

constexpr int kOpenBudget = 512;  // nodes one evaluation may open; beyond it, the isotropic formula stands


// Sum of price(node) F over node id at x, opening clusters that x is close to (paper 2.2: F recomputed at the
// receiver; the isotropic formula from the centroid gave 0 at a sphere's flank whose light sat in a cluster
// centred behind it). The price is B for the irradiance, 1 for the view.
template <class Price>
auto opened(const solver::Solution& sol, solver::NodeId id, glm::vec3 x, glm::vec3 n, int& budget, Price price) {
  const solver::Node& s = sol.nodes[id];
  if (s.kind == solver::NodeKind::surface) return price(id) * triangle_form_factor(s, x, n);
  if (!cluster_opens_at(s, x, n) || s.child_count == 0 || budget < static_cast<int>(s.child_count))
    return price(id) * cluster_form_factor(s, x, n);
  budget -= static_cast<int>(s.child_count);
  decltype(price(id)) sum{0.0f};
  for (std::uint32_t k = 0; k < s.child_count; ++k) sum += opened(sol, s.first_child + k, x, n, budget, price);
  return sum;
}

}  // namespace

bool cluster_opens_at(const solver::Node& c, glm::vec3 x, glm::vec3 n) {
  glm::vec3 d = c.centroid - x;
  return glm::length(d) < kClusterOpenRatio * c.radius || std::fabs(glm::dot(n, d)) < c.radius;
}

glm::vec3 opened_irradiance(const solver::Solution& solution, solver::NodeId id, glm::vec3 x, glm::vec3 n) {
  int budget = kOpenBudget;
  return opened(solution, id, x, n, budget, [&](solver::NodeId k) { return solution.nodes[k].B; });
}

float opened_view(const solver::Solution& solution, solver::NodeId id, glm::vec3 x, glm::vec3 n) {
  int budget = kOpenBudget;
  return opened(solution, id, x, n, budget, [](solver::NodeId) { return 1.0f; });
}

float sender_form_factor(const solver::Solution& solution, solver::NodeId id, glm::vec3 x, glm::vec3 n) {
  const solver::Node& s = solution.nodes[id];
  if (s.kind == solver::NodeKind::surface) return triangle_form_factor(s, x, n);
  if (!cluster_opens_at(s, x, n)) return cluster_form_factor(s, x, n);
  const float Y = numerics::luminance(s.B);
  if (!(Y > 0.0f)) return cluster_form_factor(s, x, n);
  return numerics::luminance(opened_irradiance(solution, id, x, n)) / Y;
}

float sender_diameter(const solver::Node& s) {
  if (s.kind == solver::NodeKind::cluster) return glm::length(s.box_hi - s.box_lo);
  return std::max({glm::length(s.corner[1] - s.corner[0]), glm::length(s.corner[2] - s.corner[1]),
                   glm::length(s.corner[0] - s.corner[2])});
}

}  // namespace thrifty::gather
