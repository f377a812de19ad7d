#include "gather/image/cielab.h"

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

}  // namespace
}  // namespace thrifty::gather
