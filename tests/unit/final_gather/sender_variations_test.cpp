#include "gather/final_gather/sender_variations.h"

#include <vector>

#include <gtest/gtest.h>

#include "gather/image/cielab.h"

namespace thrifty::gather {
namespace {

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
