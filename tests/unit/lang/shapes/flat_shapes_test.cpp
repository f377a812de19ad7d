// Triangles, polygons and boxes: counts, areas, outward fronts and the exact error texts.
#include <cmath>
#include <limits>
#include <numbers>

#include <gtest/gtest.h>

#include "tests/unit/lang/shapes/measure.h"

namespace thrifty::lang {
namespace {

using test::area;
using test::area_vector;
using test::enclosed_volume;
using test::triangle_count;

TEST(Triangle, KeepsTheGivenWinding) {
  // Expect one triangle whose front is cross(b - a, c - a), here +z.
  const ShapeResult r = make_triangle({0, 0, 0}, {2, 0, 0}, {0, 3, 0});
  ASSERT_FALSE(r.error) << *r.error;
  ASSERT_EQ(triangle_count(r.triangles), 1u);
  EXPECT_DOUBLE_EQ(area(r.triangles), 3.0);
  EXPECT_GT(area_vector(r.triangles, 0).z, 0.0);
}

TEST(Triangle, RefusesZeroArea) {
  // Expect collinear or coincident corners to be refused rather than give a NaN normal.
  EXPECT_EQ(make_triangle({0, 0, 0}, {1, 1, 1}, {2, 2, 2}).error, "triangle is degenerate (zero area)");
  EXPECT_EQ(make_triangle({1, 2, 3}, {1, 2, 3}, {1, 2, 3}).error, "triangle is degenerate (zero area)");
  const float nan = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(make_triangle({0, 0, 0}, {1, 0, 0}, {0, nan, 0}).error, "triangle has a non-finite corner");
}

TEST(Polygon, SquareFansIntoTwoTrianglesAlongItsWinding) {
  // Expect a counter-clockwise unit square in the xy plane to give 2 triangles of total area 1 facing +z.
  const ShapeResult r = make_polygon({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}});
  ASSERT_FALSE(r.error) << *r.error;
  ASSERT_EQ(triangle_count(r.triangles), 2u);
  EXPECT_DOUBLE_EQ(area(r.triangles), 1.0);
  for (std::size_t t = 0; t < 2; ++t) EXPECT_GT(area_vector(r.triangles, t).z, 0.0);
}

TEST(Polygon, RegularHexagonHasItsArea) {
  // Expect a regular hexagon of circumradius 2 to have area (3 sqrt 3 / 2) r^2 in 4 triangles.
  std::vector<glm::vec3> points;
  for (int k = 0; k < 6; ++k) {
    const double angle = k * std::numbers::pi / 3.0;
    points.emplace_back(2.0 * std::cos(angle), 0.0, 2.0 * std::sin(angle));
  }
  const ShapeResult r = make_polygon(points);
  ASSERT_FALSE(r.error) << *r.error;
  EXPECT_EQ(triangle_count(r.triangles), 4u);
  EXPECT_NEAR(area(r.triangles), 1.5 * std::sqrt(3.0) * 4.0, 1e-5);
}

TEST(Polygon, IgnoresARepeatedClosingPointAndStraightCorners) {
  // Expect POV-Ray's closing point to be ignored and a corner on a straight edge to add no zero-area triangle.
  const ShapeResult closed = make_polygon({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 0}});
  ASSERT_FALSE(closed.error) << *closed.error;
  EXPECT_EQ(triangle_count(closed.triangles), 2u);
  const ShapeResult straight = make_polygon({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {2, 1, 0}, {0, 1, 0}});
  ASSERT_FALSE(straight.error) << *straight.error;
  EXPECT_EQ(triangle_count(straight.triangles), 2u);
  EXPECT_DOUBLE_EQ(area(straight.triangles), 2.0);
}

TEST(Polygon, AcceptsTheCornellBoxFacesThatAreAlmostPlanar) {
  // Expect the measured Cornell box's red wall (twisted by 3.2 mm, its corners 0.8 mm off the best-fit plane)
  // and the tall block's side to be accepted as planar quads.
  const ShapeResult wall = make_polygon({{552.8f, 0, 0}, {549.6f, 0, 559.2f}, {556, 548.8f, 559.2f}, {556, 548.8f, 0}});
  ASSERT_FALSE(wall.error) << *wall.error;
  EXPECT_EQ(triangle_count(wall.triangles), 2u);
  const ShapeResult side = make_polygon({{423, 0, 247}, {423, 330, 247}, {472, 330, 406}, {472, 0, 406}});
  ASSERT_FALSE(side.error) << *side.error;
  EXPECT_NEAR(area(side.triangles), 330.0 * std::hypot(49.0, 159.0), 1e-2);
}

TEST(Polygon, PlanarityToleranceIsTwoThousandthsOfTheSize) {
  // Expect a 10 x 10 square with one corner lifted by 0.1 (best-fit deviation 0.025, under 2e-3 of its 14.1
  // diagonal) to pass, and lifted by 0.15 (deviation 0.0375) to be refused.
  EXPECT_FALSE(make_polygon({{0, 0, 0}, {10, 0, 0}, {10, 10, 0}, {0, 10, 0.1f}}).error);
  EXPECT_EQ(make_polygon({{0, 0, 0}, {10, 0, 0}, {10, 10, 0}, {0, 10, 0.15f}}).error,
            "polygon is not planar: vertex 4 lies 0.15 units off the plane of the others");
}

TEST(Polygon, ErrorTexts) {
  // Expect each kind of bad polygon to be refused with its own exact message.
  EXPECT_EQ(make_polygon({{0, 0, 0}, {1, 0, 0}}).error, "polygon has 2 vertices; it needs at least 3");
  EXPECT_EQ(make_polygon({{0, 0, 0}, {1, 0, 0}, {3, 0, 0}}).error, "polygon is degenerate (zero area)");
  EXPECT_EQ(make_polygon({{0, 0, 0}, {1, 0, 0}, {0, 0, 0}}).error, "polygon is degenerate (zero area)");
  EXPECT_EQ(make_polygon({{0, 0, 0}, {10, 0, 0}, {10, 10, 0}, {0, 10, 2.5f}}).error,
            "polygon is not planar: vertex 4 lies 2.5 units off the plane of the others");
  EXPECT_EQ(make_polygon({{0, 0, 0}, {4, 0, 0}, {2, 1, 0}, {4, 4, 0}, {0, 4, 0}}).error,
            "polygon is not convex at vertex 3");
  const float inf = std::numeric_limits<float>::infinity();
  EXPECT_EQ(make_polygon({{0, 0, 0}, {inf, 0, 0}, {0, 1, 0}}).error, "polygon vertex 2 is not finite");
}

TEST(Polygon, NamesTheOneCornerOffTheOthersPlane) {
  // Expect the third corner of a pentagon, lifted by 1.5, to be named even though it is not the last.
  const ShapeResult r = make_polygon({{0, 0, 0}, {10, 0, 0}, {12, 6, 1.5f}, {5, 10, 0}, {-2, 6, 0}});
  EXPECT_EQ(r.error, "polygon is not planar: vertex 3 lies 1.5 units off the plane of the others");
}

TEST(Polygon, RefusesAStarThatWindsTwice) {
  // Expect a pentagram (every turn the same way, but two full turns) to be refused as not convex.
  std::vector<glm::vec3> points;
  for (int k = 0; k < 5; ++k) {
    const double angle = 2.0 * std::numbers::pi * (2 * k % 5) / 5.0;
    points.emplace_back(std::cos(angle), std::sin(angle), 0.0);
  }
  EXPECT_EQ(make_polygon(points).error, "polygon is not convex at vertex 3");
}

TEST(Box, TwelveOutwardTrianglesWithTheBoxsAreaAndVolume) {
  // Expect a 1 x 2 x 3 box, corners in any order, to be closed, face out and enclose volume 6, area 22.
  const ShapeResult r = make_box({1, 3, 4}, {0, 1, 1});
  ASSERT_FALSE(r.error) << *r.error;
  EXPECT_EQ(triangle_count(r.triangles), 12u);
  EXPECT_TRUE(test::closed_and_consistent(r.triangles));
  EXPECT_EQ(test::count_facing_inward(r.triangles, {0.5, 2, 2.5}), 0u);
  EXPECT_NEAR(area(r.triangles), 22.0, 1e-9);
  EXPECT_NEAR(enclosed_volume(r.triangles), 6.0, 1e-9);
}

TEST(Box, RefusesAFlatBox) {
  // Expect a box with no extent along one axis to be refused, naming the axis.
  EXPECT_EQ(make_box({0, 1, 0}, {2, 1, 3}).error, "box is flat: both corners have y = 1");
}

}  // namespace
}  // namespace thrifty::lang
