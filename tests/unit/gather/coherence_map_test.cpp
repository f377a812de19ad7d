// Image-space coherence on synthetic images: a plane whose radiance is known at every point, so the interpolated
// image can be checked against the exact one, and the evaluations counted.
#include "gather/screen/coherence_map.h"

#include <atomic>
#include <cmath>
#include <cstring>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <tbb/task_arena.h>

namespace thrifty::gather {
namespace {

// Every position hits one plane facing the eye (normal +z, 5 units away); `edge_x` > 0 puts a second plane, at
// another depth, right of that pixel position.
SurfaceSample plane_at(glm::vec2 p, float edge_x) {
  SurfaceSample s;
  s.hit.valid = true;
  s.hit.front = true;
  bool far = edge_x > 0.0f && p.x > edge_x;
  s.hit.t = far ? 8.0f : 5.0f;
  s.hit.point = glm::vec3(p.x * 0.01f, p.y * 0.01f, s.hit.t);
  s.normal = glm::vec3(0.0f, 0.0f, 1.0f);
  return s;
}

// The same plane, but the scene is missed (background) left of `sky_x`.
SurfaceSample plane_or_sky(glm::vec2 p, float sky_x) {
  SurfaceSample s = plane_at(p, 0.0f);
  if (p.x < sky_x) s.hit.valid = false;
  return s;
}

struct Rendered {
  Image image;
  std::vector<SampleCounts> costs;
  CoherenceReport report;
  int shaded = 0;
};

// Renders width x height with `radiance(position)` as the exact shading (one visibility sample per call).
template <class Radiance>
Rendered run(int width, int height, int antialias, int block, float jnd, float edge_x, Radiance radiance) {
  Rendered r;
  r.image = Image(width, height);
  r.costs.assign(static_cast<std::size_t>(width) * height, SampleCounts{});
  std::atomic<int> calls{0};
  CoherenceInput in;
  in.width = width;
  in.height = height;
  in.antialias = antialias;
  in.block = block;
  in.jnd = jnd;
  in.exposure = 1.0f;
  in.surface = [edge_x](glm::vec2 p) { return plane_at(p, edge_x); };
  in.shade = [&](const SurfaceSample& s, SampleCounts& cost) {
    ++calls;
    cost.visibility += 1.0;
    return radiance(glm::vec2(s.hit.point) / 0.01f);
  };
  r.report = render_coherent(in, r.image, r.costs, scene::silent_progress());
  r.shaded = calls.load();
  return r;
}

// The exact image: the mean of the radiance at the n x n stratum centres of each pixel.
template <class Radiance>
Image exact(int width, int height, int n, Radiance radiance) {
  Image image(width, height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      glm::vec3 sum(0.0f);
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) sum += radiance(subsample_position(x * n + i, y * n + j, n));
      image.at(x, y) = sum / static_cast<float>(n * n);
    }
  return image;
}

TEST(CoherenceMap, LinearShadingOnOnePlaneIsInterpolatedExactlyFromTheLattice) {
  // Radiance linear in the image position: bilinear interpolation is exact, and only the lattice (one point per
  // 4 x 4 pixels of 3 x 3 subsamples, plus the border row and column) and each block's centre are evaluated.
  auto linear = [](glm::vec2 p) { return glm::vec3(0.2f + 0.001f * p.x, 0.3f + 0.0005f * p.y, 0.25f); };
  Rendered r = run(40, 24, 3, 4, 1.0f, 0.0f, linear);
  Image want = exact(40, 24, 3, linear);
  for (std::size_t i = 0; i < want.pixels.size(); ++i)
    for (int c = 0; c < 3; ++c) ASSERT_NEAR(r.image.pixels[i][c], want.pixels[i][c], 1e-5f) << i;
  EXPECT_EQ(r.report.coherent_blocks, r.report.blocks);
  EXPECT_EQ(r.shaded, 11 * 7 + 10 * 6);
  EXPECT_DOUBLE_EQ(r.report.evaluated, 11.0 * 7.0 + 10.0 * 6.0);
  double spent = 0.0;
  for (const SampleCounts& c : r.costs) spent += c.visibility;
  EXPECT_DOUBLE_EQ(spent, 11.0 * 7.0 + 10.0 * 6.0);
}

TEST(CoherenceMap, ASteepGradientIsInterpolatedButASpotNoCornerSeesIsNot) {
  // A gradient of about 2 JNDs per block still fits the corners' bilinear interpolation, so it is interpolated;
  // a bright spot at one block's centre, which none of its corners sees, fails the centre test, and that block
  // is evaluated (the spot appears in the image at its exact value).
  auto steep = [](glm::vec2 p) { return glm::vec3(0.05f + 0.002f * p.x); };
  Rendered gradient = run(40, 24, 2, 4, 1.0f, 0.0f, steep);
  EXPECT_EQ(gradient.report.coherent_blocks, gradient.report.blocks);
  auto spot = [](glm::vec2 p) {
    glm::vec2 d = p - glm::vec2(22.25f, 10.25f);  // the centre subsample of block (5, 2)
    return glm::vec3(glm::dot(d, d) < 1.0f ? 0.8f : 0.2f);
  };
  Rendered r = run(40, 24, 2, 4, 1.0f, 0.0f, spot);
  Image want = exact(40, 24, 2, spot);
  EXPECT_EQ(r.report.coherent_blocks, r.report.blocks - 1);
  EXPECT_NEAR(r.image.at(22, 10).x, want.at(22, 10).x, 1e-6f);
  EXPECT_GT(want.at(22, 10).x, 0.3f);
}

TEST(CoherenceMap, BlocksAcrossAColourStepAreEvaluatedExactly) {
  // A step in colour at x = 21 (far above 1 JND): the blocks it crosses are evaluated at every subsample, so the
  // image equals the exact one everywhere; the others are still interpolated.
  auto step = [](glm::vec2 p) { return p.x < 21.0f ? glm::vec3(0.1f) : glm::vec3(0.6f, 0.2f, 0.2f); };
  Rendered r = run(40, 24, 2, 4, 1.0f, 0.0f, step);
  Image want = exact(40, 24, 2, step);
  for (std::size_t i = 0; i < want.pixels.size(); ++i) ASSERT_NEAR(r.image.pixels[i].x, want.pixels[i].x, 1e-6f) << i;
  EXPECT_LT(r.report.coherent_blocks, r.report.blocks);
  EXPECT_GT(r.report.coherent_blocks, 0.5 * r.report.blocks);
}

TEST(CoherenceMap, ADepthEdgeIsNeverInterpolatedOverEvenWhenColoursAgree) {
  // Two planes of the same colour at different depths: no colour step, but the blocks across the edge are not
  // one surface, so they are evaluated; the uniform image stays exact.
  auto flat = [](glm::vec2) { return glm::vec3(0.3f); };
  Rendered with_edge = run(40, 24, 2, 4, 1.0f, 19.5f, flat);
  Rendered without = run(40, 24, 2, 4, 1.0f, 0.0f, flat);
  EXPECT_LT(with_edge.report.coherent_blocks, without.report.coherent_blocks);
  EXPECT_GT(with_edge.shaded, without.shaded);
  for (const glm::vec3& p : with_edge.image.pixels) ASSERT_NEAR(p.x, 0.3f, 1e-6f);
}

TEST(CoherenceMap, BackgroundIsBlackAndNeverShaded) {
  // Left of x = 13 the rays miss the scene: those samples are black and the shading is never asked about them,
  // not even for a block's centre; the blocks there are coherent (all missing).
  CoherenceInput in;
  in.width = 30;
  in.height = 12;
  in.antialias = 2;
  in.block = 3;
  in.surface = [](glm::vec2 p) { return plane_or_sky(p, 13.0f); };
  std::atomic<int> misses{0};
  in.shade = [&](const SurfaceSample& s, SampleCounts&) {
    if (!s.hit.shaded()) ++misses;
    return glm::vec3(0.4f);
  };
  Image image(30, 12);
  std::vector<SampleCounts> costs(30 * 12);
  CoherenceReport report = render_coherent(in, image, costs, scene::silent_progress());
  EXPECT_EQ(misses.load(), 0);
  for (int y = 0; y < 12; ++y) {
    EXPECT_EQ(image.at(0, y), glm::vec3(0.0f)) << y;
    EXPECT_EQ(image.at(11, y), glm::vec3(0.0f)) << y;
    EXPECT_NEAR(image.at(20, y).x, 0.4f, 1e-6f) << y;
  }
  EXPECT_GT(report.coherent_blocks, 0.0);
}

TEST(CoherenceMap, JndZeroEvaluatesEverySubsample) {
  // JND 0: nothing is interpolated; every subsample is shaded once, lattice points only once.
  auto linear = [](glm::vec2 p) { return glm::vec3(0.001f * p.x); };
  Rendered r = run(10, 6, 2, 3, 0.0f, 0.0f, linear);
  EXPECT_EQ(r.report.coherent_blocks, 0.0);
  EXPECT_EQ(r.shaded, 10 * 6 * 4);
  EXPECT_DOUBLE_EQ(r.report.evaluated, r.report.subsamples);
}

TEST(CoherenceMap, SameImageWhateverTheThreadCount) {
  // Blocks write only their own pixels and read only the lattice: 1 and 2 threads give the same bits.
  auto wavy = [](glm::vec2 p) { return glm::vec3(0.3f + 0.2f * std::sin(0.3f * p.x) * std::cos(0.2f * p.y)); };
  Rendered one, two;
  tbb::task_arena(1).execute([&] { one = run(37, 23, 3, 5, 1.0f, 17.3f, wavy); });
  tbb::task_arena(2).execute([&] { two = run(37, 23, 3, 5, 1.0f, 17.3f, wavy); });
  ASSERT_EQ(one.image.pixels.size(), two.image.pixels.size());
  EXPECT_EQ(std::memcmp(one.image.pixels.data(), two.image.pixels.data(), one.image.pixels.size() * sizeof(glm::vec3)),
            0);
  EXPECT_EQ(one.shaded, two.shaded);
}

}  // namespace
}  // namespace thrifty::gather
