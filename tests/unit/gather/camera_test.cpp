#include <atomic>
#include <cmath>
#include <string>

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>
#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include "gather/screen/camera.h"
#include "gather/screen/pixel_loop.h"
#include "test_scenes.h"

namespace thrifty::gather {
namespace {

TEST(Camera, CentreRayFollowsTheViewDirection) {
  // The ray through the image centre points from location to look_at.
  scene::Camera c = test::camera_at({1, 2, 3}, {4, 6, 3});
  Camera camera(c, 64, 48);
  Ray ray = camera.ray({32.0f, 24.0f});
  glm::vec3 expected = glm::normalize(c.look_at - c.location);
  EXPECT_NEAR(glm::dot(ray.direction, expected), 1.0f, 1e-6f);
  EXPECT_EQ(ray.origin, c.location);
}

TEST(Camera, RowZeroIsTopAndColumnZeroIsLeft) {
  // Left-handed like POV-Ray: looking along +z with y up, screen right is +x, so pixel (0, 0) looks to -x, +y.
  Camera camera(test::camera_at({0, 0, 0}, {0, 0, 1}), 16, 16);
  EXPECT_NEAR(glm::dot(camera.right(), glm::vec3(1, 0, 0)), 1.0f, 1e-6f);
  glm::vec3 top_left = camera.ray({0.5f, 0.5f}).direction;
  glm::vec3 bottom_right = camera.ray({15.5f, 15.5f}).direction;
  EXPECT_LT(top_left.x, 0.0f);
  EXPECT_GT(top_left.y, 0.0f);
  EXPECT_GT(bottom_right.x, 0.0f);
  EXPECT_LT(bottom_right.y, 0.0f);
}

TEST(Camera, FovIsVerticalAndAspectWidens) {
  // The top edge's ray is fov/2 off the view axis; the left edge's tangent is tan(fov/2) * width/height.
  double fov = 50.0;
  Camera camera(test::camera_at({0, 0, 0}, {0, 0, 1}, fov), 40, 20);
  glm::vec3 top = camera.ray({20.0f, 0.0f}).direction;
  float half = static_cast<float>(0.5 * fov * glm::pi<double>() / 180.0);
  EXPECT_NEAR(std::acos(top.z), half, 1e-5f);
  glm::vec3 left = camera.ray({0.0f, 10.0f}).direction;
  EXPECT_NEAR(-left.x / left.z, 2.0f * std::tan(half), 1e-5f);
}

TEST(Camera, ProjectInvertsRay) {
  // A point along a pixel ray projects back onto that pixel position, with its depth along the view axis.
  Camera camera(test::camera_at({1, 1, -3}, {0, 0.5f, 2}), 30, 20);
  glm::vec2 position(7.25f, 13.5f);
  Ray ray = camera.ray(position);
  auto projected = camera.project(ray.origin + 4.0f * ray.direction);
  ASSERT_TRUE(projected.has_value());
  EXPECT_NEAR(projected->x, position.x, 1e-3f);
  EXPECT_NEAR(projected->y, position.y, 1e-3f);
  EXPECT_NEAR(projected->z, 4.0f * glm::dot(ray.direction, camera.forward()), 1e-4f);
  EXPECT_FALSE(camera.project(ray.origin - ray.direction).has_value());
}

// POV-Ray's mirrored camera (a negative right): the same view with left and right swapped, and project() still
// inverts ray().
TEST(Camera, MirroredSwapsLeftAndRight) {
  scene::Camera plain = test::camera_at({0, 1, -5}, {0.3f, 0.2f, 1});
  scene::Camera mirrored = plain;
  mirrored.mirrored = true;
  const Camera a(plain, 40, 30), b(mirrored, 40, 30);
  for (glm::vec2 p : {glm::vec2(0.5f, 0.5f), glm::vec2(10.25f, 20.5f), glm::vec2(39.5f, 3.0f)}) {
    const glm::vec3 da = a.ray(p).direction, db = b.ray({40.0f - p.x, p.y}).direction;
    EXPECT_NEAR(glm::dot(da, db), 1.0f, 1e-6f) << p.x << ", " << p.y;
    const glm::vec3 q = b.ray(p).origin + 3.0f * b.ray(p).direction;
    std::optional<glm::vec3> back = b.project(q);
    ASSERT_TRUE(back.has_value());
    EXPECT_NEAR(back->x, p.x, 1e-3f);
    EXPECT_NEAR(back->y, p.y, 1e-3f);
  }
  EXPECT_NEAR(glm::dot(a.up(), b.up()), 1.0f, 1e-6f);
}

TEST(PixelLoop, SamplesAreCentredOrStratified) {
  // antialias 1 samples the pixel centre; antialias 3 puts sample k inside stratum k mod 9 of a 3 x 3 grid.
  SampleRng rng(1, 2, 3);
  EXPECT_EQ(sample_position(4, 5, 0, 1, rng), glm::vec2(4.5f, 5.5f));
  for (int k = 0; k < 18; ++k) {
    SampleRng r(1, 2, static_cast<std::uint64_t>(k));
    glm::vec2 p = sample_position(4, 5, k, 3, r);
    int sx = (k % 9) % 3, sy = (k % 9) / 3;
    EXPECT_GE(p.x, 4.0f + sx / 3.0f);
    EXPECT_LT(p.x, 4.0f + (sx + 1) / 3.0f);
    EXPECT_GE(p.y, 5.0f + sy / 3.0f);
    EXPECT_LT(p.y, 5.0f + (sy + 1) / 3.0f);
  }
}

TEST(PixelLoop, ShadesEveryPixelOnce) {
  // Every pixel of an image that is not a multiple of the tile size is shaded exactly once.
  std::vector<int> hits(37 * 21, 0);
  EXPECT_TRUE(for_each_pixel(37, 21, "test", scene::silent_progress(), [&](int x, int y) { ++hits[y * 37 + x]; }));
  for (int h : hits) EXPECT_EQ(h, 1);
}


// Records the phases and units reported, and cancels after `cancel_after` units.
class RecordingProgress : public scene::Progress {
 public:
  explicit RecordingProgress(std::uint64_t cancel_after) : cancel_after_(cancel_after) {}
  void begin(std::string_view phase, std::uint64_t total) override { phase_ = phase, total_ = total; }
  void advance(std::uint64_t units) override {
    if ((done_ += units) >= cancel_after_) cancel();
  }
  std::string phase_;
  std::uint64_t total_ = 0;
  std::atomic<std::uint64_t> done_{0};

 private:
  std::uint64_t cancel_after_;
};

TEST(PixelLoop, ReportsOneUnitPerTile) {
  // A 40 x 20 image is 3 x 2 tiles of 16 x 16: the phase has 6 units and all 6 are reported.
  RecordingProgress progress(1000);
  EXPECT_TRUE(for_each_pixel(40, 20, "gather", progress, [](int, int) {}));
  EXPECT_EQ(progress.phase_, "gather");
  EXPECT_EQ(progress.total_, 6u);
  EXPECT_EQ(progress.done_.load(), 6u);
}

TEST(PixelLoop, StopsWhenCancelled) {
  // Once the user cancels, no further tile starts and the loop says it did not finish.
  RecordingProgress progress(1);
  std::atomic<int> shaded{0};
  tbb::task_arena(1).execute([&] {
    EXPECT_FALSE(for_each_pixel(64, 64, "gather", progress, [&](int, int) { ++shaded; }));
  });
  EXPECT_EQ(shaded.load(), 16 * 16);
}

}  // namespace
}  // namespace thrifty::gather
