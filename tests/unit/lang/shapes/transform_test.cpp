// POV-Ray transforms: rotation direction and order, translation, scale, and winding under mirrors.
#include <cmath>

#include <gtest/gtest.h>

#include "tests/unit/lang/shapes/measure.h"

namespace thrifty::lang {
namespace {

glm::vec3 apply(const glm::mat4& m, glm::vec3 p) { return glm::vec3(m * glm::vec4(p, 1.0f)); }

void expect_near(glm::vec3 actual, glm::vec3 expected) {
  EXPECT_NEAR(actual.x, expected.x, 1e-6f);
  EXPECT_NEAR(actual.y, expected.y, 1e-6f);
  EXPECT_NEAR(actual.z, expected.z, 1e-6f);
}

TEST(Transform, RotateFollowsPovRaysLeftHandRule) {
  // Expect POV-Ray's rotations: left thumb along the axis, fingers curl positive, so with x right, y up and
  // z into the screen, rotate <0, 90, 0> takes +x to -z (clockwise seen from above); likewise y to z, x to y.
  expect_near(apply(rotate_matrix({0, 90, 0}), {1, 0, 0}), {0, 0, -1});
  expect_near(apply(rotate_matrix({0, 90, 0}), {0, 0, 1}), {1, 0, 0});
  expect_near(apply(rotate_matrix({90, 0, 0}), {0, 1, 0}), {0, 0, 1});
  expect_near(apply(rotate_matrix({0, 0, 90}), {1, 0, 0}), {0, 1, 0});
}

TEST(Transform, RotateTurnsAboutXThenYThenZ) {
  // Expect rotate <90, 90, 0> to turn +y about x first (to +z) and then about y (to +x); the other order
  // would leave +z.
  expect_near(apply(rotate_matrix({90, 90, 0}), {0, 1, 0}), {1, 0, 0});
  expect_near(apply(rotate_matrix({0, 90, 90}), {0, 0, 1}), {0, 1, 0});
}

TEST(Transform, TranslateAndScaleActOnPoints) {
  // Expect translate to add its offset and scale to multiply per axis, composed as T * S.
  expect_near(apply(translate_matrix({1, -2, 3}), {1, 1, 1}), {2, -1, 4});
  expect_near(apply(scale_matrix({2, 3, -1}), {1, 1, 1}), {2, 3, -1});
  expect_near(apply(translate_matrix({1, 0, 0}) * scale_matrix({2, 2, 2}), {1, 1, 1}), {3, 2, 2});
}

TEST(Transform, MovesTheShapeAndScalesItsVolume) {
  // Expect a unit box scaled by <2, 3, 4>, rotated and moved to stay closed and outward with volume 24.
  ShapeResult r = make_box({0, 0, 0}, {1, 1, 1});
  ASSERT_FALSE(r.error);
  const glm::mat4 m = translate_matrix({5, 6, 7}) * rotate_matrix({30, 45, 60}) * scale_matrix({2, 3, 4});
  transform(r.triangles, m);
  EXPECT_NEAR(test::enclosed_volume(r.triangles), 24.0, 1e-4);
  EXPECT_EQ(test::count_facing_inward(r.triangles, apply(m, {0.5f, 0.5f, 0.5f})), 0u);
}

TEST(Transform, MirrorFlipsTheWindingSoClosedShapesStillFaceOut) {
  // Expect a sphere mirrored in x (and one mirrored in all three axes) to keep facing out: positive volume,
  // no inward triangle; a plain rotation keeps the winding as it was.
  for (glm::vec3 factors : {glm::vec3(-1, 1, 1), glm::vec3(-2, -1, -1)}) {
    ShapeResult r = make_sphere({1, 0, 0}, 1.0f, 2);
    ASSERT_FALSE(r.error);
    const double before = test::enclosed_volume(r.triangles);
    transform(r.triangles, scale_matrix(factors));
    EXPECT_NEAR(test::enclosed_volume(r.triangles), before * std::abs(factors.x * factors.y * factors.z), 1e-5);
    EXPECT_EQ(test::count_facing_inward(r.triangles, {factors.x, 0, 0}), 0u);
  }
  ShapeResult r = make_triangle({0, 0, 0}, {1, 0, 0}, {0, 1, 0});
  const std::vector<std::uint32_t> order = r.triangles.indices;
  transform(r.triangles, rotate_matrix({10, 20, 30}));
  EXPECT_EQ(r.triangles.indices, order);
}

TEST(Transform, ShrinkingIntoZeroAreaIsFoundAfterTheTransform) {
  // Expect a box scaled to nothing in single precision to show a degenerate triangle, and an ordinary box none.
  ShapeResult r = make_box({0, 0, 0}, {1, 1, 1});
  EXPECT_EQ(first_degenerate_triangle(r.triangles), std::nullopt);
  transform(r.triangles, scale_matrix({1e-20f, 1e-20f, 1e-20f}));
  EXPECT_EQ(first_degenerate_triangle(r.triangles), std::size_t{0});
}

TEST(Transform, CheckRefusesSingularAndNonFiniteMatrices) {
  // Expect a scale by 0 and a non-finite matrix to be refused, and an ordinary mirror to be accepted.
  EXPECT_EQ(check_transform(scale_matrix({1, 0, 1})),
            "transform is singular (it flattens the shape, e.g. a scale of 0)");
  EXPECT_EQ(check_transform(translate_matrix({NAN, 0, 0})), "transform has a non-finite entry");
  EXPECT_EQ(check_transform(scale_matrix({-1, 1, 1})), std::nullopt);
}

}  // namespace
}  // namespace thrifty::lang
