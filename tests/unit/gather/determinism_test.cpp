// Same scene, settings and seed give a bit-identical image with 1 and with 2 threads, for every method and both
// oracles, the radiosity solve included (each run solves afresh inside its own thread arena).
#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include "gather/render.h"
#include "solver/solution.h"
#include "test_scenes.h"

namespace thrifty::gather {
namespace {

// A room with a small ceiling light and a box on the floor: shadows, indirect light and clusters.
scene::Scene shadowed_room() {
  scene::Scene s;
  std::uint32_t wall = test::add_material(s, glm::vec3(0.7f, 0.6f, 0.5f), glm::vec3(0.0f));
  std::uint32_t light = test::add_material(s, glm::vec3(0.5f), glm::vec3(4.0f));
  test::add_closed_box(s, wall);
  test::add_quad(s, light, {-0.3f, 0.99f, -0.3f}, {0.3f, 0.99f, -0.3f}, {0.3f, 0.99f, 0.3f}, {-0.3f, 0.99f, 0.3f},
                 {0, -1, 0});
  float lo = -0.3f, hi = 0.1f, top = -0.6f;
  test::add_quad(s, wall, {lo, top, lo}, {hi, top, lo}, {hi, top, hi}, {lo, top, hi}, {0, 1, 0});
  test::add_quad(s, wall, {lo, -1.0f, lo}, {hi, -1.0f, lo}, {hi, top, lo}, {lo, top, lo}, {0, 0, -1});
  test::add_quad(s, wall, {lo, -1.0f, lo}, {lo, top, lo}, {lo, top, hi}, {lo, -1.0f, hi}, {-1, 0, 0});
  s.camera = test::camera_at({0.0f, 0.2f, -0.95f}, {0.0f, -0.6f, 0.3f}, 70.0);
  return s;
}

Image render_in_arena(int threads, const scene::Scene& s, const scene::Settings& settings) {
  Image image;
  tbb::task_arena(threads).execute([&] {
    solver::InputGeometry geometry = test::geometry_of(s);
    scene::Statistics stats;
    solver::Solution solution =
        solver::solve(geometry, settings.radiosity, settings.seed, stats, scene::silent_progress());
    RenderRequest request{&s, settings, &geometry, &solution, false};
    RenderOutput out = render(request, stats, scene::silent_progress());
    EXPECT_TRUE(out.error.empty()) << out.error;
    image = std::move(out.image);
  });
  return image;
}

void expect_thread_count_independent(scene::GatherMethod method, scene::Oracle oracle, int coherence = 0) {
  scene::Scene s = shadowed_room();
  scene::Settings settings = test::small_settings(method, 12, 8);
  settings.gather.oracle = oracle;
  settings.gather.coherence = coherence;
  settings.gather.samples = 64;
  settings.gather.antialias = 2;
  settings.seed = 7;
  Image one = render_in_arena(1, s, settings), two = render_in_arena(2, s, settings);
  ASSERT_EQ(one.pixels.size(), 144u);
  EXPECT_TRUE(test::bit_identical(one, two)) << to_string(method) << " / " << to_string(oracle);
  float brightest = 0.0f;
  for (const glm::vec3& p : one.pixels) brightest = std::max(brightest, p.x);
  EXPECT_GT(brightest, 0.0f);  // the image is not trivially black
}

TEST(Determinism, ThriftyVertexOracle) {
  expect_thread_count_independent(scene::GatherMethod::thrifty, scene::Oracle::vertex);
}
TEST(Determinism, ThriftyLinkOracle) {
  expect_thread_count_independent(scene::GatherMethod::thrifty, scene::Oracle::link);
}
TEST(Determinism, ThriftyWithImageSpaceCoherence) {
  expect_thread_count_independent(scene::GatherMethod::thrifty, scene::Oracle::vertex, 3);
}
TEST(Determinism, Brute) { expect_thread_count_independent(scene::GatherMethod::brute, scene::Oracle::vertex); }
TEST(Determinism, Radiosity) { expect_thread_count_independent(scene::GatherMethod::radiosity, scene::Oracle::vertex); }
TEST(Determinism, Path) { expect_thread_count_independent(scene::GatherMethod::path, scene::Oracle::vertex); }

}  // namespace
}  // namespace thrifty::gather
