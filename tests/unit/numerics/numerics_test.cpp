// The numerics kernel: each shared piece tested once, here.
#include <algorithm>
#include <cmath>
#include <set>
#include <vector>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "lang/numerics/counter_stream.h"
#include "lang/numerics/hash.h"
#include "lang/numerics/luminance.h"
#include "lang/numerics/square_maps.h"

namespace thrifty::numerics {
namespace {

TEST(Hash, SplitmixMatchesTheReferenceOutputs) {
  // splitmix64 seeded with 0 yields finalise(gamma), finalise(2 gamma), ...: the reference generator's first words.
  EXPECT_EQ(splitmix64_finalise(kGoldenGamma), 0xe220a8397b1dcdafull);
  EXPECT_EQ(splitmix64_finalise(2 * kGoldenGamma), 0x6e789e6aa1b965f4ull);
  EXPECT_EQ(splitmix64_finalise(0), 0u);  // the finaliser fixes 0
}

TEST(Hash, PairKeysDependOnOrder) {
  // Swapping the pair gives another key; neighbouring indices give unrelated keys.
  EXPECT_NE(stream_key(1, 2), stream_key(2, 1));
  EXPECT_NE(hash_combine(1, 2), hash_combine(2, 1));
  std::set<std::uint64_t> keys;
  for (std::uint64_t i = 0; i < 64; ++i) keys.insert(stream_key(7, i) >> 58);
  EXPECT_GT(keys.size(), 30u);  // the top 6 bits of 64 neighbours spread over most of the 64 values
}

TEST(CounterStream, DrawKIsTheHashOfItsCounter) {
  // A stream is its formula: draw k = finalise(base + k * stride), from counter `first`.
  CounterStream s(123, kGoldenGamma, 1);
  EXPECT_EQ(s.next_bits(), splitmix64_finalise(123 + kGoldenGamma));
  EXPECT_EQ(s.next_bits(), splitmix64_finalise(123 + 2 * kGoldenGamma));
  CounterStream t(5, 1, 0), u(5, 1, 0);
  for (int k = 0; k < 8; ++k) EXPECT_EQ(t.uniform(), u.uniform());
}

TEST(CounterStream, UniformInUnitIntervalWithMeanOneHalf) {
  // 24-bit uniforms lie in [0, 1) with mean 1/2; below(n) is in [0, n).
  CounterStream s(42, kGoldenGamma, 1);
  double sum = 0.0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    float x = s.uniform();
    ASSERT_GE(x, 0.0f);
    ASSERT_LT(x, 1.0f);
    sum += x;
  }
  EXPECT_NEAR(sum / n, 0.5, 0.01);
  for (int i = 0; i < 100; ++i) EXPECT_LT(s.below(7), 7u);
}

TEST(Luminance, Rec709Weights) {
  // White has luminance 1; green carries most of it.
  EXPECT_FLOAT_EQ(luminance(glm::vec3(1.0f)), 1.0f);
  EXPECT_FLOAT_EQ(luminance(glm::vec3(0.0f, 1.0f, 0.0f)), 0.7152f);
  EXPECT_FLOAT_EQ(luminance(glm::vec3(2.0f, 0.0f, 1.0f)), 2.0f * 0.2126f + 0.0722f);
}

// Chi-square of 16 equal-area cells of the unit triangle over barycentrics (b1, b2) from a 64 x 64 grid.
template <class Map>
double triangle_chi2(Map map) {
  std::vector<int> count(16, 0);
  const int g = 64;
  for (int i = 0; i < g; ++i)
    for (int j = 0; j < g; ++j) {
      glm::vec2 b = map(glm::vec2((i + 0.5f) / g, (j + 0.5f) / g));
      EXPECT_GE(b.x, 0.0f);
      EXPECT_GE(b.y, 0.0f);
      EXPECT_LE(b.x + b.y, 1.0f + 1e-6f);
      // Cells in (s, t), s = b1 + b2 (area-uniform as s^2) and t = b1 / s (uniform).
      float s = b.x + b.y, t = s > 0 ? b.x / s : 0.0f;
      int cs = std::min(3, static_cast<int>(s * s * 4)), ct = std::min(3, static_cast<int>(t * 4));
      ++count[cs * 4 + ct];
    }
  double chi2 = 0, expect = g * g / 16.0;
  for (int c : count) chi2 += (c - expect) * (c - expect) / expect;
  return chi2;
}

TEST(SquareMaps, HeitzMapInsideAndAreaUniform) {
  // Mapped points land inside the triangle, and equal-area cells get equal counts.
  EXPECT_LT(triangle_chi2(heitz_triangle_map), 30.6);  // 15 degrees of freedom, p = 0.01
  glm::vec3 p = point_on_triangle({0.3f, 0.6f}, glm::vec3(0.0f), glm::vec3(2, 0, 0), glm::vec3(0.5f, 1.5f, 0));
  glm::vec2 b = heitz_triangle_map({0.3f, 0.6f});
  EXPECT_NEAR(glm::length(p - (b.x * glm::vec3(2, 0, 0) + b.y * glm::vec3(0.5f, 1.5f, 0))), 0.0f, 1e-6f);
}

TEST(SquareMaps, SquareRootMapInsideAndAreaUniform) {
  // The square-root map on the unit right triangle: b1 = x, b2 = y of the point.
  const glm::vec3 tri[3] = {glm::vec3(0.0f), glm::vec3(1, 0, 0), glm::vec3(0, 1, 0)};
  EXPECT_LT(triangle_chi2([&](glm::vec2 u) {
              glm::vec3 p = sqrt_triangle_point(tri, u);
              return glm::vec2(p.x, p.y);
            }),
            30.6);
}

TEST(SquareMaps, CosineDirectionsAreUnitAndAboveTheSurface) {
  // Every direction is unit and in the normal's hemisphere; the mean cosine is 2/3 (pdf cos / pi).
  for (glm::vec3 n : {glm::vec3(0, 0, 1), glm::vec3(0, 0, -1), glm::normalize(glm::vec3(1, -2, 0.5f))}) {
    double mean = 0.0;
    const int g = 32;
    for (int i = 0; i < g; ++i)
      for (int j = 0; j < g; ++j) {
        glm::vec3 d = cosine_direction(n, glm::vec2((i + 0.5f) / g, (j + 0.5f) / g));
        ASSERT_NEAR(glm::length(d), 1.0f, 1e-5f);
        ASSERT_GE(glm::dot(d, n), -1e-6f);
        mean += glm::dot(d, n);
      }
    EXPECT_NEAR(mean / (g * g), 2.0 / 3.0, 0.01);
  }
}

}  // namespace
}  // namespace thrifty::numerics
