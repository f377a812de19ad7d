// Same scene, settings and seed give a bit-identical image with 1 and with 2 threads, for every method and both
// oracles, the radiosity solve included (each run solves afresh inside its own thread arena); and a render that
// reuses the sender lists of earlier renders of its solution (RenderReuse) is bit-identical to one without.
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

// Renders the room from `camera` with the given reuse (or none); the image and how many lists were reused.
std::pair<Image, double> render_from(const scene::Scene& s, const scene::Settings& settings,
                                     const solver::InputGeometry& geometry, const solver::Solution& solution,
                                     const scene::Camera& camera, RenderReuse* reuse) {
  RenderRequest request{&s, settings, &geometry, &solution, false, &camera, reuse};
  RenderOutput out = render(request, scene::silent_progress());
  EXPECT_TRUE(out.error.empty()) << out.error;
  return {std::move(out.image), out.figures.gather ? out.figures.gather->preparation.vertices_reused : -1.0};
}

void expect_reuse_changes_no_pixel(scene::GatherMethod method, scene::Oracle oracle) {
  scene::Scene s = shadowed_room();
  scene::Settings settings = test::small_settings(method, 12, 8);
  settings.gather.oracle = oracle;
  settings.gather.samples = 64;
  solver::InputGeometry geometry = test::geometry_of(s);
  scene::Statistics stats;
  solver::Solution solution = solver::solve(geometry, settings.radiosity, settings.seed, stats, scene::silent_progress());
  const scene::Camera first = *s.camera, second = test::camera_at({0.3f, 0.1f, -0.9f}, {-0.1f, -0.7f, 0.2f}, 75.0);
  RenderReuse reuse;
  EXPECT_EQ(render_from(s, settings, geometry, solution, first, &reuse).second, 0.0);
  auto [again, reused] = render_from(s, settings, geometry, solution, second, &reuse);
  EXPECT_GT(reused, 0.0) << "the second view lists vertices the first one did";
  Image alone = render_from(s, settings, geometry, solution, second, nullptr).first;
  EXPECT_TRUE(test::bit_identical(again, alone)) << to_string(method) << " / " << to_string(oracle);
  // Other sample numbers make other lists: the cache starts afresh rather than hand over the old ones.
  settings.gather.samples = 48;
  auto [other, none] = render_from(s, settings, geometry, solution, second, &reuse);
  EXPECT_EQ(none, 0.0);
  EXPECT_TRUE(test::bit_identical(other, render_from(s, settings, geometry, solution, second, nullptr).first));
  EXPECT_FALSE(test::bit_identical(other, alone));
}

TEST(Determinism, ReuseAcrossRendersThriftyVertexOracle) {
  expect_reuse_changes_no_pixel(scene::GatherMethod::thrifty, scene::Oracle::vertex);
}
TEST(Determinism, ReuseAcrossRendersThriftyLinkOracle) {
  expect_reuse_changes_no_pixel(scene::GatherMethod::thrifty, scene::Oracle::link);
}
TEST(Determinism, ReuseAcrossRendersBrute) {
  expect_reuse_changes_no_pixel(scene::GatherMethod::brute, scene::Oracle::vertex);
}

}  // namespace
}  // namespace thrifty::gather
