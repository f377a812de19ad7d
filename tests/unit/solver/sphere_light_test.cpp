// A curved object: a sphere under a square light and nothing else, so every leaf's B has an analytic answer.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <glm/gtc/constants.hpp>

#include "lang/shapes.h"
#include "solver/form_factor.h"
#include "test_scenes.h"

namespace thrifty::solver {
namespace {

using namespace testing;

constexpr float kLe = 5.0f;                          // the light's radiance
const glm::vec3 kRho(0.7f, 0.3f, 0.2f);              // the sphere's reflectance
const glm::vec3 kCentre(0.0f, 0.5f, 0.0f);           // radius 0.5, the light 1 m square at y = 2.49

// The scene of the README's minimal example without the room.
scene::Scene sphere_under_light() {
  scene::Scene s;
  lang::TriangleSet ball = lang::make_sphere(kCentre, 0.5f, 3).triangles;
  scene::Mesh& sphere = add_mesh(s, add_material(s, kRho));
  sphere.positions = ball.positions;
  sphere.indices = ball.indices;
  add_quad(add_mesh(s, add_material(s, glm::vec3(0.5f), glm::vec3(kLe))), {-0.5f, 2.49f, -0.5f}, {1, 0, 0},
           {0, 0, 1}, {0, -1, 0});
  return s;
}

// rho * Be * F: the exitance the light alone gives a point of the sphere (the sphere never shadows its lit side).
glm::vec3 direct_exitance(const InputGeometry& g, glm::vec3 x, glm::vec3 n) {
  float F = 0.0f;
  for (const InputTriangle& t : g.triangles)
    if (t.Be.y > 0.0f) F += point_to_triangle_form_factor(x, n, t.p[0], t.p[1], t.p[2]);
  return kRho * (glm::pi<float>() * kLe * F);
}

TEST(SphereLight, EveryLeafHasTheAnalyticDirectRadiosity) {
  // Default settings: each leaf's B within 3% (plus 1% of the brightest) of rho Be F at its centroid, lit side and
  // unlit side alike. A cluster that pushed its orientation-averaged irradiance to its members lit the underside
  // and left the top at about a quarter of its value.
  InputGeometry g = geometry_of(sphere_under_light());
  Solution sol = solve_quietly(g, scene::RadiositySettings{});
  float brightest = 0.0f;
  for (const Node& n : sol.nodes)
    if (n.kind == NodeKind::surface && n.is_leaf() && n.Be.y == 0.0f)
      brightest = std::max(brightest, direct_exitance(g, n.centroid, n.normal).x);
  ASSERT_GT(brightest, 1.0f);
  int leaves = 0, lit = 0, bad = 0;
  for (const Node& n : sol.nodes) {
    if (n.kind != NodeKind::surface || !n.is_leaf() || n.Be.y > 0.0f) continue;
    glm::vec3 want = direct_exitance(g, n.centroid, n.normal);
    ++leaves;
    lit += want.x > 0.0f ? 1 : 0;
    for (int c = 0; c < 3; ++c) {
      bool ok = std::fabs(n.B[c] - want[c]) <= 0.03f * want[c] + 0.01f * brightest * kRho[c] / kRho.x;
      if (!ok && ++bad <= 5)
        ADD_FAILURE() << "leaf at (" << n.centroid.x << ", " << n.centroid.y << ", " << n.centroid.z << ") normal y "
                      << n.normal.y << " channel " << c << ": B " << n.B[c] << ", analytic " << want[c];
    }
  }
  EXPECT_GE(leaves, 1280);
  EXPECT_GT(lit, leaves / 3);
  EXPECT_LT(lit, leaves);
  EXPECT_EQ(bad, 0);
}

}  // namespace
}  // namespace thrifty::solver
