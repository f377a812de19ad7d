#include <gtest/gtest.h>

#include "gather/render.h"
#include "solver/solution.h"
#include "test_scenes.h"

namespace thrifty::gather {
namespace {

constexpr float kRho = 0.5f, kLe = 1.0f;

// The closed box [-1, 1]^3 of reflectance rho, every wall emitting L_e, solved by hierarchical radiosity.
struct Furnace {
  scene::Scene scene;
  solver::InputGeometry geometry;
  solver::Solution solution;
};

Furnace make_furnace() {
  scene::Scene s;
  test::add_closed_box(s, test::add_material(s, glm::vec3(kRho), glm::vec3(kLe)));
  s.camera = test::camera_at({0.2f, 0.1f, -0.3f}, {-0.4f, 0.3f, 1.0f}, 100.0);
  solver::InputGeometry g = test::geometry_of(s);
  solver::Solution solution = test::solve_fine(g);
  return Furnace{std::move(s), std::move(g), std::move(solution)};
}

const Furnace& furnace() {
  static const Furnace f = make_furnace();
  return f;
}

void expect_furnace_image(scene::GatherMethod method, float tolerance, bool want_mesh = false) {
  const Furnace& f = furnace();
  scene::Statistics stats;
  RenderRequest request{&f.scene, test::small_settings(method, 12), &f.geometry, &f.solution, want_mesh};
  RenderOutput out = render(request, stats, scene::silent_progress());
  ASSERT_TRUE(out.error.empty()) << out.error;
  const float expected = kLe / (1.0f - kRho);
  for (const glm::vec3& p : out.image.pixels)
    for (int c = 0; c < 3; ++c) ASSERT_NEAR(p[c], expected, tolerance * expected);
  if (want_mesh) {
    ASSERT_TRUE(out.mesh.has_value());
    int lines = 0;
    for (std::size_t i = 0; i < out.mesh->pixels.size(); ++i) lines += out.mesh->pixels[i] != out.image.pixels[i];
    EXPECT_GT(lines, 0);
  }
}

TEST(FurnaceMethods, RadiosityShowsLeOverOneMinusRho) {
  // Gouraud shading of the solved closed box gives L_e / (1 - rho) at every pixel within 1%.
  expect_furnace_image(scene::GatherMethod::radiosity, 0.01f, true);
}

TEST(FurnaceMethods, BruteShowsLeOverOneMinusRho) {
  // The brute final gather over the solved closed box gives L_e / (1 - rho) within 2%.
  expect_furnace_image(scene::GatherMethod::brute, 0.02f);
}

TEST(FurnaceMethods, ThriftyShowsLeOverOneMinusRho) {
  // The thrifty final gather over the solved closed box gives L_e / (1 - rho) within 2%.
  expect_furnace_image(scene::GatherMethod::thrifty, 0.02f);
}

}  // namespace
}  // namespace thrifty::gather
