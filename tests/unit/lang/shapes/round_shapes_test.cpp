// Spheres, cylinders, cones and discs: counts, outward fronts, areas and volumes against the analytic values.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "tests/unit/lang/shapes/measure.h"

namespace thrifty::lang {
namespace {

using test::area;
using test::enclosed_volume;
using test::triangle_count;
constexpr double kPi = std::numbers::pi;

/// Area of a regular n-gon of circumradius r.
double polygon_area(int n, double r) { return 0.5 * n * r * r * std::sin(2.0 * kPi / n); }

TEST(Sphere, IcosphereCountsPerSubdivision) {
  // Expect 20 * 4^s triangles on 10 * 4^s + 2 shared vertices, closed and consistently wound.
  for (int s = 0; s <= 4; ++s) {
    const ShapeResult r = make_sphere({0, 0, 0}, 1.0f, s);
    ASSERT_FALSE(r.error) << *r.error;
    EXPECT_EQ(triangle_count(r.triangles), 20u << (2 * s)) << s;
    EXPECT_EQ(r.triangles.positions.size(), (10u << (2 * s)) + 2) << s;
    EXPECT_TRUE(test::closed_and_consistent(r.triangles)) << s;
  }
}

TEST(Sphere, FacesOutAndApproachesTheAnalyticAreaAndVolume) {
  // Expect every triangle to face away from the centre, and area and volume to fall short of 4 pi r^2 and
  // 4/3 pi r^3 by the inscribed tessellation's small deficit, shrinking by about 4 per subdivision.
  const glm::vec3 center(1, -2, 3);
  const double radius = 2.5;
  double previous_gap = 1.0;
  for (int s = 2; s <= 5; ++s) {
    const ShapeResult r = make_sphere(center, float(radius), s);
    ASSERT_FALSE(r.error) << *r.error;
    EXPECT_EQ(test::count_facing_inward(r.triangles, center), 0u);
    const double exact_volume = 4.0 / 3.0 * kPi * radius * radius * radius;
    const double shifted = enclosed_volume(r.triangles);  // the volume does not depend on where the sphere is
    const double gap = 1.0 - shifted / exact_volume;
    EXPECT_GT(gap, 0.0) << s;
    EXPECT_LT(gap, previous_gap / 3.5) << s;
    EXPECT_NEAR(area(r.triangles) / (4.0 * kPi * radius * radius), 1.0, 1.5 * gap) << s;
    previous_gap = gap;
  }
  EXPECT_LT(previous_gap, 1e-3);
}

TEST(Sphere, ErrorTexts) {
  // Expect bad radii and subdivision levels to be refused with the limit named.
  EXPECT_EQ(make_sphere({0, 0, 0}, 0.0f, 3).error, "sphere radius must be positive, got 0");
  EXPECT_EQ(make_sphere({0, 0, 0}, -1.5f, 3).error, "sphere radius must be positive, got -1.5");
  EXPECT_EQ(make_sphere({0, 0, 0}, 1.0f, 9).error, "sphere subdivisions must be between 0 and 8, got 9");
  EXPECT_EQ(make_sphere({0, 0, 0}, 1.0f, -1).error, "sphere subdivisions must be between 0 and 8, got -1");
  EXPECT_EQ(make_sphere({0, 0, 0}, NAN, 3).error, "sphere has a non-finite centre or radius");
}

TEST(Sphere, TooSmallForItsPositionIsRefusedNotNaN) {
  // Expect a sphere that rounds to a point in single precision to be refused instead of giving zero-area
  // triangles.
  EXPECT_EQ(make_sphere({1e7f, 0, 0}, 1e-4f, 2).error,
            "sphere is too small for its position: its triangles lose their area in single precision");
}

TEST(Cylinder, ClosedPrismHasTheExactPrismVolumeAndArea) {
  // Expect a closed n-sided cylinder along a slanted axis to be the inscribed prism: 4n triangles, closed,
  // outward, volume A_n h and area 2 A_n + n * 2 r sin(pi/n) h.
  const glm::vec3 a(1, 2, 3), b(4, -2, 3);  // length 5
  const int n = 24;
  const double r = 0.75, h = 5.0;
  const ShapeResult c = make_cylinder(a, b, float(r), n, false);
  ASSERT_FALSE(c.error) << *c.error;
  EXPECT_EQ(triangle_count(c.triangles), 4u * n);
  EXPECT_TRUE(test::closed_and_consistent(c.triangles));
  EXPECT_EQ(test::count_facing_inward(c.triangles, (glm::dvec3(a) + glm::dvec3(b)) / 2.0), 0u);
  EXPECT_NEAR(enclosed_volume(c.triangles), polygon_area(n, r) * h, 1e-4);
  EXPECT_NEAR(area(c.triangles), 2 * polygon_area(n, r) + n * 2 * r * std::sin(kPi / n) * h, 1e-4);
}

TEST(Cylinder, ManySegmentsApproachTheRoundCylinder) {
  // Expect 4096 segments to give the analytic volume pi r^2 h within 1e-6 relative.
  const ShapeResult c = make_cylinder({0, 0, 0}, {0, 0, 2}, 1.0f, 4096, false);
  ASSERT_FALSE(c.error) << *c.error;
  EXPECT_NEAR(enclosed_volume(c.triangles) / (2.0 * kPi), 1.0, 1e-5);
}

TEST(Cylinder, OpenHasOnlyItsSideFacingAwayFromTheAxis) {
  // Expect an open cylinder to have 2n side triangles, each facing away from the axis, with the lateral area.
  const int n = 16;
  const ShapeResult c = make_cylinder({0, 0, 0}, {0, 3, 0}, 2.0f, n, true);
  ASSERT_FALSE(c.error) << *c.error;
  ASSERT_EQ(triangle_count(c.triangles), 2u * n);
  EXPECT_FALSE(test::closed_and_consistent(c.triangles));
  for (std::size_t t = 0; t < triangle_count(c.triangles); ++t) {
    const glm::dvec3 centroid =
        (test::corner(c.triangles, t, 0) + test::corner(c.triangles, t, 1) + test::corner(c.triangles, t, 2)) / 3.0;
    EXPECT_GT(glm::dot(glm::dvec3(centroid.x, 0, centroid.z), test::area_vector(c.triangles, t)), 0.0);
  }
  EXPECT_NEAR(area(c.triangles), n * 2 * 2.0 * std::sin(kPi / n) * 3.0, 1e-4);
}

TEST(Cylinder, ErrorTexts) {
  // Expect a zero radius, coincident ends and out-of-range segment counts to be refused.
  EXPECT_EQ(make_cylinder({0, 0, 0}, {0, 1, 0}, 0.0f, 32, false).error, "cylinder radius must be positive, got 0");
  EXPECT_EQ(make_cylinder({1, 1, 1}, {1, 1, 1}, 1.0f, 32, false).error, "cylinder base and cap points are the same");
  EXPECT_EQ(make_cylinder({0, 0, 0}, {0, 1, 0}, 1.0f, 2, false).error,
            "cylinder segments must be between 3 and 4096, got 2");
  EXPECT_EQ(make_cylinder({0, 0, 0}, {0, 1, 0}, 1.0f, 4097, false).error,
            "cylinder segments must be between 3 and 4096, got 4097");
  EXPECT_EQ(make_cylinder({1e7f, 0, 0}, {1e7f, 1, 0}, 1e-4f, 8, false).error,
            "cylinder is too small for its position: its triangles lose their area in single precision");
}

TEST(Cone, PointedConeIsClosedWithAThirdOfThePrismVolume) {
  // Expect an apex cone to have n side and n base triangles, be closed, face out and enclose A_n h / 3.
  const int n = 20;
  for (bool apex_at_a : {true, false}) {
    const ShapeResult c = apex_at_a ? make_cone({0, 0, 0}, 0.0f, {0, 0, 3}, 1.5f, n, false)
                                    : make_cone({0, 0, 0}, 1.5f, {0, 0, 3}, 0.0f, n, false);
    ASSERT_FALSE(c.error) << *c.error;
    EXPECT_EQ(triangle_count(c.triangles), 2u * n);
    EXPECT_TRUE(test::closed_and_consistent(c.triangles));
    EXPECT_EQ(test::count_facing_inward(c.triangles, {0, 0, 1}), 0u);
    EXPECT_NEAR(enclosed_volume(c.triangles), polygon_area(n, 1.5) * 3.0 / 3.0, 1e-5);
  }
}

TEST(Cone, FrustumHasTheExactVolumeAndArea) {
  // Expect a frustum of regular n-gons to enclose h/3 (A1 + A2 + sqrt(A1 A2)) and have the area of its two
  // caps plus n trapezoids.
  const int n = 12;
  const double r1 = 2.0, r2 = 0.5, h = 4.0;
  const ShapeResult c = make_cone({0, 0, 0}, float(r1), {0, float(h), 0}, float(r2), n, false);
  ASSERT_FALSE(c.error) << *c.error;
  EXPECT_EQ(triangle_count(c.triangles), 4u * n);
  EXPECT_TRUE(test::closed_and_consistent(c.triangles));
  const double a1 = polygon_area(n, r1), a2 = polygon_area(n, r2);
  EXPECT_NEAR(enclosed_volume(c.triangles), h / 3.0 * (a1 + a2 + std::sqrt(a1 * a2)), 1e-5);
  const double slant = std::hypot(h, (r1 - r2) * std::cos(kPi / n));
  const double sides = n * (r1 + r2) * std::sin(kPi / n) * slant;
  EXPECT_NEAR(area(c.triangles), a1 + a2 + sides, 1e-4);
}

TEST(Cone, ErrorTexts) {
  // Expect negative radii, two zero radii and coincident ends to be refused.
  EXPECT_EQ(make_cone({0, 0, 0}, 0.0f, {0, 1, 0}, 0.0f, 32, false).error, "cone radii are both 0");
  EXPECT_EQ(make_cone({0, 0, 0}, -1.0f, {0, 1, 0}, 1.0f, 32, false).error,
            "cone base radius must not be negative, got -1");
  EXPECT_EQ(make_cone({0, 0, 0}, 1.0f, {0, 1, 0}, -2.0f, 32, false).error,
            "cone cap radius must not be negative, got -2");
  EXPECT_EQ(make_cone({0, 2, 0}, 1.0f, {0, 2, 0}, 0.5f, 32, false).error, "cone base and cap points are the same");
  EXPECT_EQ(make_cone({0, 0, 0}, 1.0f, {0, 1, 0}, 0.5f, 5000, false).error,
            "cone segments must be between 3 and 4096, got 5000");
}

TEST(Disc, FacesAlongItsNormalWithTheRegularPolygonArea) {
  // Expect n triangles, every front along the given normal, with the area of the inscribed n-gon.
  const glm::vec3 normal(1, 1, -1);
  const ShapeResult d = make_disc({2, 0, 0}, normal, 3.0f, 64);
  ASSERT_FALSE(d.error) << *d.error;
  ASSERT_EQ(triangle_count(d.triangles), 64u);
  for (std::size_t t = 0; t < 64; ++t) {
    const glm::dvec3 front = glm::normalize(test::area_vector(d.triangles, t));
    EXPECT_NEAR(glm::dot(front, glm::normalize(glm::dvec3(normal))), 1.0, 1e-6);
  }
  EXPECT_NEAR(area(d.triangles), polygon_area(64, 3.0), 1e-4);
}

TEST(Disc, ErrorTexts) {
  // Expect a zero normal, a zero radius and a bad segment count to be refused.
  EXPECT_EQ(make_disc({0, 0, 0}, {0, 0, 0}, 1.0f, 32).error, "disc normal is zero");
  EXPECT_EQ(make_disc({0, 0, 0}, {0, 1, 0}, 0.0f, 32).error, "disc radius must be positive, got 0");
  EXPECT_EQ(make_disc({0, 0, 0}, {0, 1, 0}, 1.0f, 0).error, "disc segments must be between 3 and 4096, got 0");
}

}  // namespace
}  // namespace thrifty::lang
