// Shadow rays: a blocker halfway between a light and a floor hides the expected fraction; nothing leaks out of
// a closed box.
#include <gtest/gtest.h>

#include "solver/hierarchy.h"
#include "solver/visibility.h"
#include "test_scenes.h"

namespace thrifty::solver {
namespace {

using namespace testing;

// A triangle symmetric about x = 0 at height y, facing `front`.
void add_symmetric_triangle(scene::Mesh& m, float y, glm::vec3 front) {
  auto base = static_cast<std::uint32_t>(m.positions.size());
  m.positions.insert(m.positions.end(), {{-1, y, -1}, {1, y, -1}, {0, y, 1}});
  bool up = glm::dot(glm::cross(m.positions[base + 1] - m.positions[base], m.positions[base + 2] - m.positions[base]),
                     front) > 0;
  m.indices.insert(m.indices.end(), {base, up ? base + 1 : base + 2, up ? base + 2 : base + 1});
}

struct LightAndFloor {
  scene::Scene scene;
  explicit LightAndFloor(bool blocker) {
    std::uint32_t white = add_material(scene, glm::vec3(0.5f));
    std::uint32_t lamp = add_material(scene, glm::vec3(0.0f), glm::vec3(1.0f));
    add_symmetric_triangle(add_mesh(scene, white), 0.0f, glm::vec3(0, 1, 0));  // floor, facing up
    add_symmetric_triangle(add_mesh(scene, lamp), 2.0f, glm::vec3(0, -1, 0));  // light, facing down
    // A wide blocker at half height covering x < 0: a ray is blocked iff the mean of its two ends' x is < 0.
    if (blocker) add_quad(add_mesh(scene, white), {-5, 1, -5}, {5, 0, 0}, {0, 0, 10}, glm::vec3(0, -1, 0));
  }
};

VisibilityEstimate floor_from_light(const scene::Scene& s, int rays) {
  InputGeometry g = geometry_of(s);
  scene::RadiositySettings settings;
  settings.shadow_rays = rays;
  Solution sol;
  SolverState state{g, settings, 1, sol, {}, {}, 0.0, {}};
  build_hierarchy(state);
  return estimate_visibility(state, sol.triangle_root[0], sol.triangle_root[1]);
}

TEST(Visibility, UnblockedLinkIsFullyVisible) {
  // Nothing between the light and the floor: every shadow ray arrives.
  VisibilityEstimate v = floor_from_light(LightAndFloor(false).scene, 16);
  EXPECT_EQ(v.V, 1.0f);
  EXPECT_FALSE(v.partial);
  EXPECT_EQ(v.rays, 16u);
}

TEST(Visibility, HalfBlockerHidesHalf) {
  // By symmetry exactly half of the segment pairs cross the blocker; 64 stratified rays get within 0.1.
  VisibilityEstimate v = floor_from_light(LightAndFloor(true).scene, 64);
  EXPECT_NEAR(v.V, 0.5f, 0.1f);
  EXPECT_TRUE(v.partial);
}

TEST(Visibility, HalfBlockerHalvesTheFloorsIrradiance) {
  // The solved floor receives about half the irradiance it receives without the blocker.
  scene::RadiositySettings settings;
  settings.min_area = 0.05;
  settings.error = 1e-4;
  auto floor_H = [&](bool blocker) {
    InputGeometry g = geometry_of(LightAndFloor(blocker).scene);
    Solution sol = solve_quietly(g, settings);
    double power = 0;
    for (const Node& n : sol.nodes)
      if (n.kind == NodeKind::surface && n.is_leaf() && n.input_triangle == 0) power += (n.B.x - n.Be.x) / 0.5 * n.area;
    return power;
  };
  double open = floor_H(false), half = floor_H(true);
  EXPECT_GT(open, 0.0);
  EXPECT_NEAR(half / open, 0.5, 0.08);
}

TEST(Visibility, NoLightLeavesAClosedBox) {
  // A light inside a closed box: a floor outside receives exactly nothing.
  scene::Scene s;
  std::uint32_t white = add_material(s, glm::vec3(0.7f));
  std::uint32_t lamp = add_material(s, glm::vec3(0.0f), glm::vec3(5.0f));
  add_box(add_mesh(s, white), glm::vec3(-1, 0, -1), glm::vec3(1, 2, 1), true);
  add_quad(add_mesh(s, lamp), {-0.3f, 1.9f, -0.3f}, {0.6f, 0, 0}, {0, 0, 0.6f}, glm::vec3(0, -1, 0));
  add_quad(add_mesh(s, white), {-4, -0.5f, -4}, {8, 0, 0}, {0, 0, 8}, glm::vec3(0, 1, 0));  // floor outside
  add_quad(add_mesh(s, white, true), {-4, 0, 2}, {8, 0, 0}, {0, 3, 0}, glm::vec3(0, 0, -1));  // a wall outside
  InputGeometry g = geometry_of(s);
  scene::RadiositySettings settings;
  settings.min_area = 0.05;
  Solution sol = solve_quietly(g, settings);
  double inside = 0;
  for (const Node& n : sol.nodes) {
    if (n.kind != NodeKind::surface || !n.is_leaf()) continue;
    std::uint32_t mesh = g.triangles[n.input_triangle].mesh;
    if (mesh >= 2) EXPECT_EQ(n.B, glm::vec3(0.0f)) << "mesh " << mesh;
    else if (mesh == 0) inside += n.B.x;
  }
  EXPECT_GT(inside, 0.0);
}

}  // namespace
}  // namespace thrifty::solver
