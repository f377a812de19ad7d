#include "gather/final_gather/sobol_sequence.h"

#include <cmath>
#include <set>
#include <vector>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

namespace thrifty::gather {
namespace {

// True if the first 2^m points put exactly one point into each elementary interval of shape 2^-j x 2^-(m-j).
bool is_02_net(std::uint32_t m, std::uint64_t seed, bool scrambled) {
  std::uint32_t n = 1u << m;
  for (std::uint32_t j = 0; j <= m; ++j) {
    std::set<std::uint64_t> cells;
    for (std::uint32_t i = 0; i < n; ++i) {
      glm::vec2 p = scrambled ? scrambled_sobol_2d(i, seed) : sobol_2d(i);
      auto cx = static_cast<std::uint64_t>(p.x * static_cast<float>(1u << j));
      auto cy = static_cast<std::uint64_t>(p.y * static_cast<float>(1u << (m - j)));
      cells.insert(cx << 32 | cy);
    }
    if (cells.size() != n) return false;
  }
  return true;
}

TEST(SampleSequence, SobolPrefixesAreNets) {
  // Every 2^k prefix of the plain and the scrambled sequence has one point per elementary interval.
  for (std::uint32_t m = 1; m <= 8; ++m) {
    EXPECT_TRUE(is_02_net(m, 0, false)) << m;
    EXPECT_TRUE(is_02_net(m, 7, true)) << m;
    EXPECT_TRUE(is_02_net(m, 123456789, true)) << m;
  }
}

TEST(SampleSequence, KnownSobolPoints) {
  // The first points of the 2D Sobol' sequence: (0,0), (1/2,1/2), (1/4,3/4), (3/4,1/4).
  EXPECT_EQ(sobol_2d(0), glm::vec2(0.0f, 0.0f));
  EXPECT_EQ(sobol_2d(1), glm::vec2(0.5f, 0.5f));
  EXPECT_EQ(sobol_2d(2), glm::vec2(0.25f, 0.75f));
  EXPECT_EQ(sobol_2d(3), glm::vec2(0.75f, 0.25f));
}

TEST(SampleSequence, DeterministicPerSenderAndDecorrelated) {
  // The same seed gives the same points; two seeds give different points with no correlation to speak of.
  const int n = 256;
  double sx = 0, sy = 0, sxy = 0, sxx = 0, syy = 0;
  int same = 0;
  for (int i = 0; i < n; ++i) {
    glm::vec2 a = scrambled_sobol_2d(i, hash_combine(1, 10)), b = scrambled_sobol_2d(i, hash_combine(1, 11));
    EXPECT_EQ(a, scrambled_sobol_2d(i, hash_combine(1, 10)));
    same += a == b;
    sx += a.x, sy += b.x, sxy += a.x * b.x, sxx += a.x * a.x, syy += b.x * b.x;
  }
  EXPECT_EQ(same, 0);
  double cov = sxy / n - sx / n * sy / n;
  double corr = cov / std::sqrt((sxx / n - sx * sx / n / n) * (syy / n - sy * sy / n / n));
  EXPECT_LT(std::fabs(corr), 0.2);
  // The scrambled first point differs from seed to seed (unlike plain Sobol', always at the origin).
  std::set<float> firsts;
  for (std::uint64_t s = 0; s < 16; ++s) firsts.insert(scrambled_sobol_2d(0, hash_combine(s, 3)).x);
  EXPECT_EQ(firsts.size(), 16u);
}

TEST(SampleSequence, HeitzMapInsideAndAreaUniform) {
  // Mapped points land inside the triangle, and 4^k equal-area sub-triangles get equal counts (chi-square).
  glm::vec3 p0(0, 0, 0), p1(2, 0, 0), p2(0.5f, 1.5f, 0);
  const int n = 4096;
  // Count in the 4 midpoint sub-triangles, each twice (16 cells by sub-sub-division is overkill): use barycentrics.
  std::vector<int> count(16, 0);
  for (int i = 0; i < n; ++i) {
    glm::vec2 b = heitz_triangle_map(scrambled_sobol_2d(i, 99));
    ASSERT_GE(b.x, 0.0f);
    ASSERT_GE(b.y, 0.0f);
    ASSERT_LE(b.x + b.y, 1.0f + 1e-6f);
    glm::vec3 p = point_on_triangle(scrambled_sobol_2d(i, 99), p0, p1, p2);
    ASSERT_NEAR(p.z, 0.0f, 1e-6f);
    // Cell of a 4 x 4 grid in (b1, b1 + b2): equal areas in the unit triangle need the map (s, t) with
    // s = b1 + b2 area-uniform as s^2 and b1 / s uniform.
    float s = b.x + b.y, t = s > 0 ? b.x / s : 0.0f;
    int cs = std::min(3, static_cast<int>(s * s * 4)), ct = std::min(3, static_cast<int>(t * 4));
    ++count[cs * 4 + ct];
  }
  double chi2 = 0, expect = n / 16.0;
  for (int c : count) chi2 += (c - expect) * (c - expect) / expect;
  EXPECT_LT(chi2, 30.6);  // 15 degrees of freedom, p = 0.01
}

TEST(SampleSequence, CdfSelectionAndRemainder) {
  // Weights 1, 3: u below 1/4 picks entry 0, above picks 1; the rescaled u spans the bin.
  std::vector<float> cdf = {1.0f, 4.0f};
  float u = 0.125f;
  EXPECT_EQ(select_from_cdf(cdf, u), 0u);
  EXPECT_NEAR(u, 0.5f, 1e-6f);
  u = 0.625f;
  EXPECT_EQ(select_from_cdf(cdf, u), 1u);
  EXPECT_NEAR(u, 0.5f, 1e-6f);
}

}  // namespace
}  // namespace thrifty::gather
