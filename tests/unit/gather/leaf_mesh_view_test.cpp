#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>
#include <gtest/gtest.h>

#include <optional>

#include "gather/render.h"
#include "gather/screen/camera.h"
#include "gather/screen/leaf_mesh_view.h"
#include "test_scenes.h"

namespace thrifty::gather::test {

/// A solution whose leaf mesh is the quad [-1, 1]^2 at z = 2 facing -z (two triangles, one leaf node each), with
/// vertex radiosity B(p) = `b0` + `slope` * p.x. With a `back` radiosity, the quad is double-sided: two more
/// triangles at the same place facing +z, with constant B `back`, as the solver makes them.
solver::Solution linear_quad_solution(glm::vec3 b0, glm::vec3 slope, std::optional<glm::vec3> back = {}) {
  solver::Solution s;
  solver::LeafMesh& mesh = s.leaf_mesh;
  mesh.positions = {{-1, -1, 2}, {-1, 1, 2}, {1, 1, 2}, {1, -1, 2}};
  mesh.indices = {0, 1, 2, 0, 2, 3};
  for (const glm::vec3& p : mesh.positions) mesh.vertex_B.push_back(b0 + slope * p.x);
  if (back) {
    mesh.positions.insert(mesh.positions.end(), {{-1, -1, 2}, {-1, 1, 2}, {1, 1, 2}, {1, -1, 2}});
    mesh.indices.insert(mesh.indices.end(), {4, 6, 5, 4, 7, 6});
    mesh.vertex_B.insert(mesh.vertex_B.end(), 4, *back);
  }
  for (std::uint32_t t = 0; t < mesh.indices.size() / 3; ++t) {
    solver::Node node;
    node.normal = {0, 0, t < 2 ? -1.0f : 1.0f};
    s.nodes.push_back(node);
    mesh.element.push_back(t);
    mesh.front_only.push_back(back ? 1 : 0);
  }
  return s;
}

}  // namespace thrifty::gather::test

namespace thrifty::gather {
namespace {

TEST(LeafMeshView, GouraudReproducesLinearRadiosity) {
  // Barycentric interpolation is exact for a linear B: each pixel shows B(hit) / pi.
  solver::Solution solution = test::linear_quad_solution({1, 2, 3}, {0.5f, -0.25f, 1});
  LeafMeshView view(solution);
  Camera camera(test::camera_at({0, 0, 0}, {0, 0, 1}, 40.0), 9, 9);
  for (int y = 0; y < 9; ++y)
    for (int x = 0; x < 9; ++x) {
      Ray ray = camera.ray({x + 0.5f, y + 0.5f});
      LeafHit hit = view.intersect(ray);
      ASSERT_TRUE(hit.valid && hit.front);
      glm::vec3 p = ray.origin + 2.0f / ray.direction.z * ray.direction;
      glm::vec3 expected = (glm::vec3(1, 2, 3) + glm::vec3(0.5f, -0.25f, 1) * p.x) / glm::pi<float>();
      glm::vec3 got = view.gouraud_radiance(hit);
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], expected[c], 1e-5f);
    }
}

TEST(LeafMeshView, SingleSidedBackIsBlackDoubleSidedShowsItsOtherSide) {
  // Seen from behind, a single-sided leaf shows black; a double-sided surface shows the radiosity of the side
  // that faces the eye, each side its own.
  Ray from_behind{{0, 0, 4}, {0, 0, -1}}, from_front{{0, 0, 0}, {0, 0, 1}};
  solver::Solution single = test::linear_quad_solution({1, 1, 1}, {0, 0, 0});
  solver::Solution both = test::linear_quad_solution({1, 1, 1}, {0, 0, 0}, glm::vec3(0.25f));
  LeafMeshView single_view(single), both_view(both);
  LeafHit a = single_view.intersect(from_behind), b = both_view.intersect(from_behind);
  ASSERT_TRUE(a.valid && !a.front);
  EXPECT_EQ(single_view.gouraud_radiance(a), glm::vec3(0.0f));
  ASSERT_TRUE(b.valid && b.front && b.triangle >= 2);
  EXPECT_NEAR(both_view.gouraud_radiance(b).x, 0.25f * glm::one_over_pi<float>(), 1e-6f);
  LeafHit c = both_view.intersect(from_front);
  ASSERT_TRUE(c.valid && c.front && c.triangle < 2);
  EXPECT_NEAR(both_view.gouraud_radiance(c).x, glm::one_over_pi<float>(), 1e-6f);
}

TEST(LeafMeshView, RenderMethodRadiosityUsesTheLeafMesh) {
  // render() with method radiosity shows the constant B / pi of the leaf mesh and black where rays miss.
  scene::Scene s;
  s.camera = test::camera_at({0, 0, 0}, {0, 0, 1}, 120.0);
  solver::InputGeometry g = test::geometry_of(s);
  solver::Solution solution = test::linear_quad_solution({2, 2, 2}, {0, 0, 0});
  scene::Statistics stats;
  RenderRequest request{&s, test::small_settings(scene::GatherMethod::radiosity, 16), &g, &solution, false};
  RenderOutput out = render(request, stats, scene::silent_progress());
  ASSERT_TRUE(out.error.empty()) << out.error;
  EXPECT_NEAR(out.image.at(8, 8).x, 2.0f / glm::pi<float>(), 1e-6f);
  EXPECT_EQ(out.image.at(0, 0), glm::vec3(0.0f));
  EXPECT_EQ(stats.get("gather.primary_rays"), 256.0);
  EXPECT_FALSE(out.mesh.has_value());
}

TEST(LeafMeshView, MissingSolutionIsAnError) {
  // Methods other than path need a solution; without one render() says so and returns a black image.
  scene::Scene s;
  s.camera = test::camera_at({0, 0, 0}, {0, 0, 1});
  solver::InputGeometry g = test::geometry_of(s);
  scene::Statistics stats;
  RenderRequest request{&s, test::small_settings(scene::GatherMethod::radiosity, 4), &g, nullptr, false};
  RenderOutput out = render(request, stats, scene::silent_progress());
  EXPECT_FALSE(out.error.empty());
  EXPECT_EQ(out.image.width, 4);
}

}  // namespace
}  // namespace thrifty::gather
