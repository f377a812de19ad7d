// Energy balance in an open scene: emitted power = absorbed power + power escaping, with analytic form factors.
#include <gtest/gtest.h>

#include <cmath>

#include "solver/form_factor.h"
#include "test_scenes.h"

namespace thrifty::solver {
namespace {

using namespace testing;

// Form factor between two parallel, directly opposed unit squares at distance 1 (Howell's catalogue).
double parallel_unit_squares() {
  const double X = 1, Y = 1;
  double a = std::log(std::sqrt((1 + X * X) * (1 + Y * Y) / (1 + X * X + Y * Y)));
  double b = X * std::sqrt(1 + Y * Y) * std::atan(X / std::sqrt(1 + Y * Y));
  double c = Y * std::sqrt(1 + X * X) * std::atan(Y / std::sqrt(1 + X * X));
  return 2 / (M_PI * X * Y) * (a + b + c - X * std::atan(X) - Y * std::atan(Y));
}

struct Absorbed {
  double light = 0, grey = 0;
  double grey_to_light = 0;  ///< sum over the grey leaves of B A F(leaf -> light square), F from its centroid
};

// Power absorbed by each square, (1 - rho) H A summed over the leaves, H taken from B = Be + rho H.
Absorbed absorbed_power(float rho_light, float rho_grey, float Le) {
  scene::Scene s;
  std::uint32_t lamp = add_material(s, glm::vec3(rho_light), glm::vec3(Le));
  std::uint32_t grey = add_material(s, glm::vec3(rho_grey));
  add_quad(add_mesh(s, lamp), {0, 1, 0}, {1, 0, 0}, {0, 0, 1}, glm::vec3(0, -1, 0));
  add_quad(add_mesh(s, grey), {0, 0, 0}, {1, 0, 0}, {0, 0, 1}, glm::vec3(0, 1, 0));
  InputGeometry g = geometry_of(s);
  scene::RadiositySettings settings;
  settings.min_area = 0.004;
  settings.error = 1e-4;
  Solution sol = solve_quietly(g, settings);
  Absorbed a;
  for (const Node& n : sol.nodes) {
    if (n.kind != NodeKind::surface || !n.is_leaf()) continue;
    double H = (n.B.x - n.Be.x) / n.rho.x;
    (g.triangles[n.input_triangle].mesh == 0 ? a.light : a.grey) += (1.0 - n.rho.x) * H * n.area;
    if (g.triangles[n.input_triangle].mesh != 1) continue;
    double F = 0;  // the light square, two triangles, seen from this leaf's centroid
    for (const InputTriangle& t : g.triangles)
      if (t.mesh == 0) F += point_to_triangle_form_factor(n.centroid, n.normal, t.p[0], t.p[1], t.p[2]);
    a.grey_to_light += n.B.x * n.area * F;
  }
  return a;
}

TEST(Energy, TheReceiverAbsorbsWhatTheFormFactorSends) {
  // A light facing a grey unit square 1 away: the square absorbs (1 - rho) P F; the rest of P escapes.
  const double rho = 0.5, P = M_PI, F = parallel_unit_squares();
  ASSERT_NEAR(F, 0.19982, 1e-4);
  Absorbed a = absorbed_power(1e-4f, static_cast<float>(rho), 1.0f);
  double escaping = P * (1 - F) + rho * P * F;  // what misses the square, plus all it reflects (to first order)
  EXPECT_NEAR(a.grey, (1 - rho) * P * F, 0.01 * (1 - rho) * P * F);
  EXPECT_NEAR(a.grey + escaping, P, 0.01 * P);
}

TEST(Energy, EmittedEqualsAbsorbedPlusEscapingWithInterreflection) {
  // Both squares reflect (rho = 0.5): with near-uniform B, B1 = Be / (1 - rho^2 F^2), B2 = rho F B1, each square
  // absorbs (1 - rho) F times the other's B and the rest, (B1 + B2)(1 - F), escapes. Within 1%.
  const double rho = 0.5, P = M_PI, F = parallel_unit_squares();
  Absorbed a = absorbed_power(static_cast<float>(rho), static_cast<float>(rho), 1.0f);
  double B1 = P / (1 - rho * rho * F * F), B2 = rho * F * B1;
  double escaping = (B1 + B2) * (1 - F);
  EXPECT_NEAR(a.grey, (1 - rho) * F * B1, 0.01 * (1 - rho) * F * B1);
  // The grey square's B is far from uniform (its middle faces the light): the light absorbs (1 - rho) times what
  // each grey leaf sends it, B A F(leaf -> light), more than F times the grey mean (docs/solver.md S6, the part
  // of a sender a receiver sees: the light's middle sees the grey's bright middle best).
  EXPECT_NEAR(a.light, (1 - rho) * a.grey_to_light, 0.01 * (1 - rho) * a.grey_to_light);
  EXPECT_GT(a.grey_to_light, F * B2);
  EXPECT_NEAR(a.light + a.grey + escaping, P, 0.01 * P);
}

}  // namespace
}  // namespace thrifty::solver
