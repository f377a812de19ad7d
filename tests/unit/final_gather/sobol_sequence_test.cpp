#include "gather/final_gather/sobol_sequence.h"

#include <cmath>
#include <set>
#include <vector>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "lang/numerics/hash.h"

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

TEST(SobolSequence, SobolPrefixesAreNets) {
  // Every 2^k prefix of the plain and the scrambled sequence has one point per elementary interval.
  for (std::uint32_t m = 1; m <= 8; ++m) {
    EXPECT_TRUE(is_02_net(m, 0, false)) << m;
    EXPECT_TRUE(is_02_net(m, 7, true)) << m;
    EXPECT_TRUE(is_02_net(m, 123456789, true)) << m;
  }
}

TEST(SobolSequence, KnownSobolPoints) {
  // The first points of the 2D Sobol' sequence: (0,0), (1/2,1/2), (1/4,3/4), (3/4,1/4).
  EXPECT_EQ(sobol_2d(0), glm::vec2(0.0f, 0.0f));
  EXPECT_EQ(sobol_2d(1), glm::vec2(0.5f, 0.5f));
  EXPECT_EQ(sobol_2d(2), glm::vec2(0.25f, 0.75f));
  EXPECT_EQ(sobol_2d(3), glm::vec2(0.75f, 0.25f));
}

TEST(SobolSequence, DeterministicPerSenderAndDecorrelated) {
  // The same seed gives the same points; two seeds give different points with no correlation to speak of.
  const int n = 256;
  double sx = 0, sy = 0, sxy = 0, sxx = 0, syy = 0;
  int same = 0;
  for (int i = 0; i < n; ++i) {
    glm::vec2 a = scrambled_sobol_2d(i, numerics::hash_combine(1, 10));
    glm::vec2 b = scrambled_sobol_2d(i, numerics::hash_combine(1, 11));
    EXPECT_EQ(a, scrambled_sobol_2d(i, numerics::hash_combine(1, 10)));
    same += a == b;
    sx += a.x, sy += b.x, sxy += a.x * b.x, sxx += a.x * a.x, syy += b.x * b.x;
  }
  EXPECT_EQ(same, 0);
  double cov = sxy / n - sx / n * sy / n;
  double corr = cov / std::sqrt((sxx / n - sx * sx / n / n) * (syy / n - sy * sy / n / n));
  EXPECT_LT(std::fabs(corr), 0.2);
  // The scrambled first point differs from seed to seed (unlike plain Sobol', always at the origin).
  std::set<float> firsts;
  for (std::uint64_t s = 0; s < 16; ++s) firsts.insert(scrambled_sobol_2d(0, numerics::hash_combine(s, 3)).x);
  EXPECT_EQ(firsts.size(), 16u);
}

TEST(SobolSequence, CdfSelectionAndRemainder) {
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
