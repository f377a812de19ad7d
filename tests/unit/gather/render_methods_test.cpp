#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include "gather/render.h"
#include "hand_solution.h"
#include "test_scenes.h"

namespace thrifty::gather {
namespace {

// The gather tests' hand-built floor under one square light with a black occluder, seen from below the occluder.
struct ShadowScene {
  testing::HandScene hand;
  scene::Scene scene;
};

ShadowScene shadow_scene() {
  testing::HandSceneSpec spec;
  spec.lights.push_back({glm::vec3(0.1f, 0.0f, 1.0f), 0.5f, glm::vec3(1.0f)});
  spec.occluder_centre = glm::vec3(0.1f, 0.0f, 0.4f);
  ShadowScene s{testing::make_hand_scene(spec), {}};
  s.scene.camera = test::camera_at({0.1f, 0.0f, 0.35f}, {0.1f, 0.0f, 0.0f}, 90.0);
  return s;
}

RenderOutput render_with(const ShadowScene& s, scene::Settings settings, scene::Statistics& stats) {
  RenderRequest request{&s.scene, settings, s.hand.geometry.get(), &s.hand.solution, false};
  return render(request, stats, scene::silent_progress());
}

float max_x(const Image& image) {
  float m = 0.0f;
  for (const glm::vec3& p : image.pixels) m = std::max(m, p.x);
  return m;
}

TEST(RenderMethods, BruteAgreesWithThePathTracedDirectLight) {
  // Direct light only: the brute final gather over the links and the path tracer at depth 1 see the same
  // shadowed irradiance: per pixel within Monte Carlo noise (5% of the brightest pixel), on average within 1%.
  ShadowScene s = shadow_scene();
  scene::Settings path = test::small_settings(scene::GatherMethod::path, 8, 4096);
  path.gather.path_depth = 1;
  scene::Settings brute = test::small_settings(scene::GatherMethod::brute, 8);
  brute.gather.samples = 400;
  scene::Statistics path_stats, brute_stats;
  RenderOutput reference = render_with(s, path, path_stats);
  RenderOutput gathered = render_with(s, brute, brute_stats);
  ASSERT_TRUE(gathered.error.empty()) << gathered.error;
  float scale = max_x(reference.image);
  ASSERT_GT(scale, 0.01f);
  float darkest = scale;
  double sum_reference = 0.0, sum_gathered = 0.0;
  for (std::size_t i = 0; i < reference.image.pixels.size(); ++i) {
    EXPECT_NEAR(gathered.image.pixels[i].x, reference.image.pixels[i].x, 0.05f * scale) << i;
    darkest = std::min(darkest, reference.image.pixels[i].x);
    sum_reference += reference.image.pixels[i].x;
    sum_gathered += gathered.image.pixels[i].x;
  }
  EXPECT_NEAR(sum_gathered / sum_reference, 1.0, 0.01);
  EXPECT_LT(darkest, 0.5f * scale);  // the view really contains shadow
  EXPECT_GT(brute_stats.get("gather.avg_vis_samples"), 0.0);
  EXPECT_GT(gathered.sample_counts.at(4, 4).x, 0.0f);
  EXPECT_TRUE(brute_stats.has("time.gather.total"));
}

TEST(RenderMethods, ThriftyStaysCloseToBruteAndIsDeterministic) {
  // The thrifty gather matches brute within a few percent and gives the same image with 2 threads and with 1.
  ShadowScene s = shadow_scene();
  scene::Settings brute = test::small_settings(scene::GatherMethod::brute, 8);
  scene::Settings thrifty = test::small_settings(scene::GatherMethod::thrifty, 8);
  scene::Statistics a, b, c;
  RenderOutput reference = render_with(s, brute, a);
  RenderOutput first, second;
  tbb::task_arena(2).execute([&] { first = render_with(s, thrifty, b); });
  tbb::task_arena(1).execute([&] { second = render_with(s, thrifty, c); });
  ASSERT_TRUE(first.error.empty()) << first.error;
  float scale = max_x(reference.image);
  for (std::size_t i = 0; i < reference.image.pixels.size(); ++i)
    EXPECT_NEAR(first.image.pixels[i].x, reference.image.pixels[i].x, 0.05f * scale) << i;
  EXPECT_TRUE(test::bit_identical(first.image, second.image));
  EXPECT_TRUE(test::bit_identical(first.sample_counts, second.sample_counts));
  EXPECT_LE(b.get("gather.avg_vis_samples"), a.get("gather.avg_vis_samples"));
}

}  // namespace
}  // namespace thrifty::gather
