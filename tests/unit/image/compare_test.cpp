#include <gtest/gtest.h>

#include <cmath>

#include "gather/image/compare.h"

namespace thrifty::gather {
namespace {

TEST(Compare, GreyStepsInLightness) {
  // Greys differ only in L*: black against 18% grey is Delta E 116 cbrt(0.18) - 16 = 49.5.
  Image a(3, 2, glm::vec3(0.0f)), b(3, 2, glm::vec3(0.18f));
  std::string error;
  auto d = compare_images(a, b, error);
  ASSERT_TRUE(d);
  EXPECT_NEAR(d->mean_delta_e, 116.0 * std::cbrt(0.18) - 16.0, 0.01);
}

TEST(Compare, IdenticalImagesDifferByNothing) {
  // An image compared with itself has zero error of every kind.
  Image a(8, 4, glm::vec3(0.3f, 0.6f, 0.1f));
  std::string error;
  auto d = compare_images(a, a, error);
  ASSERT_TRUE(d);
  EXPECT_EQ(d->rmse, 0.0);
  EXPECT_EQ(d->mean_delta_e, 0.0);
  EXPECT_EQ(d->p99_delta_e, 0.0);
  EXPECT_EQ(d->max_delta_e, 0.0);
}

TEST(Compare, ConstantOffset) {
  // Black against white everywhere: RMSE 1, Delta E 100 at every pixel.
  Image a(5, 5, glm::vec3(0.0f)), b(5, 5, glm::vec3(1.0f));
  std::string error;
  auto d = compare_images(a, b, error);
  ASSERT_TRUE(d);
  EXPECT_NEAR(d->rmse, 1.0, 1e-12);
  EXPECT_NEAR(d->mean_delta_e, 100.0, 1e-3);
  EXPECT_NEAR(d->p99_delta_e, 100.0, 1e-3);
  EXPECT_NEAR(d->max_delta_e, 100.0, 1e-3);
}

TEST(Compare, OneChannelOffsetRmse) {
  // A 0.3 offset in one channel of every pixel gives RMSE 0.3 / sqrt(3).
  Image a(4, 4, glm::vec3(0.2f)), b(4, 4, glm::vec3(0.2f, 0.5f, 0.2f));
  std::string error;
  auto d = compare_images(a, b, error);
  ASSERT_TRUE(d);
  EXPECT_NEAR(d->rmse, 0.3 / std::sqrt(3.0), 1e-6);
}

TEST(Compare, PercentileByNearestRank) {
  // Of 100 pixels, 2 differ by Delta E 100: the 99th percentile is 100 and the mean 2; with one, p99 is 0.
  Image a(10, 10, glm::vec3(0.0f));
  Image two = a, one = a;
  two.at(3, 3) = two.at(7, 1) = one.at(5, 5) = glm::vec3(1.0f);
  std::string error;
  auto d2 = compare_images(a, two, error);
  auto d1 = compare_images(a, one, error);
  ASSERT_TRUE(d2 && d1);
  EXPECT_NEAR(d2->p99_delta_e, 100.0, 1e-3);
  EXPECT_NEAR(d2->mean_delta_e, 2.0, 1e-4);
  EXPECT_EQ(d1->p99_delta_e, 0.0);
  EXPECT_NEAR(d1->max_delta_e, 100.0, 1e-3);
}

TEST(Compare, SizeMismatchIsAnError) {
  // Images of different sizes are not compared.
  std::string error;
  EXPECT_FALSE(compare_images(Image(2, 3), Image(3, 2), error));
  EXPECT_EQ(error, "the images differ in size: 2 x 3 and 3 x 2");
}

TEST(Compare, DifferenceImageScales) {
  // The difference image is |a - b| * scale per channel.
  Image a(1, 1, glm::vec3(0.5f, 0.2f, 0.0f)), b(1, 1, glm::vec3(0.25f, 0.3f, 0.0f));
  Image d = difference_image(a, b, 10.0);
  EXPECT_NEAR(d.at(0, 0).x, 2.5f, 1e-6f);
  EXPECT_NEAR(d.at(0, 0).y, 1.0f, 1e-6f);
  EXPECT_EQ(d.at(0, 0).z, 0.0f);
}

}  // namespace
}  // namespace thrifty::gather
