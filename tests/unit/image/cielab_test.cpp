#include "gather/image/cielab.h"

#include <vector>

#include <gtest/gtest.h>

namespace thrifty::gather {
namespace {

TEST(Cielab, WhiteIsL100Neutral) {
  // Display white (linear sRGB 1,1,1) is the D65 white: L* = 100, a* = b* = 0.
  Lab w = to_lab(glm::vec3(1.0f));
  EXPECT_NEAR(w.L, 100.0f, 0.01f);
  EXPECT_NEAR(w.a, 0.0f, 0.05f);
  EXPECT_NEAR(w.b, 0.0f, 0.05f);
}

TEST(Cielab, MidGreyAndBlack) {
  // Linear 0.18 grey has L* = 116 * 0.18^(1/3) - 16 = 49.50; black is L* = 0.
  EXPECT_NEAR(to_lab(glm::vec3(0.18f)).L, 49.50f, 0.02f);
  EXPECT_NEAR(to_lab(glm::vec3(0.0f)).L, 0.0f, 1e-4f);
  // Below (6/29)^3 the curve is linear: Y = 0.001 gives L* = 903.3 * 0.001.
  EXPECT_NEAR(to_lab(glm::vec3(0.001f)).L, 0.9033f, 0.001f);
}

TEST(Cielab, PrimaryRed) {
  // sRGB red in CIELAB (D65) is about (53.2, 80.1, 67.2).
  Lab r = to_lab(glm::vec3(1.0f, 0.0f, 0.0f));
  EXPECT_NEAR(r.L, 53.24f, 0.1f);
  EXPECT_NEAR(r.a, 80.09f, 0.3f);
  EXPECT_NEAR(r.b, 67.20f, 0.3f);
}

TEST(Cielab, DeltaEIsEuclidean) {
  // Delta E*ab is the Euclidean distance in Lab: a 3-4-0 difference is 5.
  EXPECT_FLOAT_EQ(delta_e({50, 3, 0}, {50, 0, 4}), 5.0f);
  EXPECT_FLOAT_EQ(delta_e({20, 1, 1}, {20, 1, 1}), 0.0f);
}

TEST(SortedSubtraction, RemovesLargestUntilBelowJnd) {
  // Grey Bref 0.5: entries 0.2, 0.05, 0.01, 0.001 (grey). The total 0.261 and 0.061 exceed 1 JND, 0.011 does not:
  // exactly the two largest are sampled.
  std::vector<VariationEntry> e = {{glm::vec3(0.01f), 2, 0}, {glm::vec3(0.2f), 0, 1}, {glm::vec3(0.001f), 3, 1},
                                   {glm::vec3(0.05f), 1, 0}};
  float k = 1.0f;
  glm::vec3 Bref(0.5f);
  ASSERT_GT(delta_e(to_lab(Bref), to_lab(Bref - glm::vec3(0.061f))), 1.0f);
  ASSERT_LT(delta_e(to_lab(Bref), to_lab(Bref + glm::vec3(0.011f))), 1.0f);
  mark_sampled_entries(e, Bref, k, 1.0f);
  for (const VariationEntry& x : e) EXPECT_EQ(x.sampled, x.sender == 0 || x.sender == 1) << x.sender;
}

TEST(SortedSubtraction, JndZeroSamplesEveryVariationAndLargeJndNone) {
  // With JND 0 every entry with a variation is sampled (a zero one stays interpolated); with JND 100 none is.
  std::vector<VariationEntry> e = {{glm::vec3(1e-6f), 0, 0}, {glm::vec3(0.0f), 1, 1}, {glm::vec3(0.3f), 2, 0}};
  mark_sampled_entries(e, glm::vec3(0.5f), 1.0f, 0.0f);
  for (const VariationEntry& x : e) EXPECT_EQ(x.sampled, x.sender != 1);
  mark_sampled_entries(e, glm::vec3(0.5f), 1.0f, 100.0f);
  for (const VariationEntry& x : e) EXPECT_FALSE(x.sampled);
}

TEST(SortedSubtraction, ExposureMakesDarkChangesVisible) {
  // The same absolute variation 0.01 on Bref 0.05 is invisible at exposure 0.01 and visible at exposure 1.
  std::vector<VariationEntry> e = {{glm::vec3(0.01f), 0, 1}};
  mark_sampled_entries(e, glm::vec3(0.05f), 0.01f, 1.0f);
  EXPECT_FALSE(e[0].sampled);
  mark_sampled_entries(e, glm::vec3(0.05f), 1.0f, 1.0f);
  EXPECT_TRUE(e[0].sampled);
}

}  // namespace
}  // namespace thrifty::gather
