// CSG through lang/csg.h (CGAL corefinement): watertight results of the right area and volume, every triangle
// tagged with the operand surface it lies on, clear errors for operands that bound no solid.
#include <gtest/gtest.h>

#include "lang/csg.h"
#include "tests/unit/lang/shapes/measure.h"

namespace thrifty::lang {
namespace {

using test::area;
using test::enclosed_volume;

CsgPiece box(glm::vec3 lo, glm::vec3 hi, std::uint32_t tag) { return {make_box(lo, hi).triangles, tag}; }

/// The part of `result` whose triangles carry `tag`.
TriangleSet with_tag(const CsgResult& result, std::uint32_t tag) {
  TriangleSet out;
  out.positions = result.triangles.positions;
  for (std::size_t t = 0; t < result.tags.size(); ++t)
    if (result.tags[t] == tag)
      out.indices.insert(out.indices.end(), result.triangles.indices.begin() + 3 * t,
                         result.triangles.indices.begin() + 3 * t + 3);
  return out;
}

TEST(Csg, WallMinusWindowIsWatertightWithTheCutterOnTheReveal) {
  // A 4 x 3 x 0.2 wall with a 1 x 1 window through it: volume 2.4 - 0.2, area 24 - 2 + 2.8 + the reveal's 0.8;
  // the reveal (four faces of 1 x 0.2) lies on the window box's surface and keeps its tag.
  CsgResult r = compute_csg(CsgOperation::difference,
                            {{box({0, 0, 0}, {4, 3, 0.2f}, 7)}, {box({1, 1, -1}, {2, 2, 1}, 9)}});
  ASSERT_FALSE(r.error) << *r.error;
  EXPECT_TRUE(test::closed_and_consistent(r.triangles));
  EXPECT_NEAR(enclosed_volume(r.triangles), 2.2, 1e-5);
  EXPECT_NEAR(area(r.triangles), 25.6, 1e-4);
  EXPECT_NEAR(area(with_tag(r, 9)), 0.8, 1e-5);
  EXPECT_NEAR(area(with_tag(r, 7)), 24.8, 1e-4);
  EXPECT_EQ(r.tags.size(), r.triangles.indices.size() / 3);
  EXPECT_EQ(r.dropped, 0u);
}

TEST(Csg, IntersectionAndMergeOfOverlappingBoxes) {
  // Unit cubes overlapping by half along x, with coplanar faces: their intersection holds 0.5, their merge is the
  // 1.5 x 1 x 1 box (area 8) without the inner faces.
  const CsgOperand a{box({0, 0, 0}, {1, 1, 1}, 0)}, b{box({0.5f, 0, 0}, {1.5f, 1, 1}, 1)};
  CsgResult both = compute_csg(CsgOperation::intersection, {a, b});
  ASSERT_FALSE(both.error) << *both.error;
  EXPECT_NEAR(enclosed_volume(both.triangles), 0.5, 1e-6);
  EXPECT_NEAR(area(both.triangles), 4.0, 1e-5);
  CsgResult merged = compute_csg(CsgOperation::merge, {a, b});
  ASSERT_FALSE(merged.error) << *merged.error;
  EXPECT_TRUE(test::closed_and_consistent(merged.triangles));
  EXPECT_NEAR(enclosed_volume(merged.triangles), 1.5, 1e-6);
  EXPECT_NEAR(area(merged.triangles), 8.0, 1e-5);
}

TEST(Csg, OverlappingPiecesOfOneOperandAreUnitedFirst) {
  // A difference's first operand made of two overlapping boxes (a union in POV-Ray) minus a third: 1.5 - 0.25.
  CsgResult r = compute_csg(CsgOperation::difference,
                            {{box({0, 0, 0}, {1, 1, 1}, 0), box({0.5f, 0, 0}, {1.5f, 1, 1}, 1)},
                             {box({1.25f, -1, -1}, {2, 2, 2}, 2)}});
  ASSERT_FALSE(r.error) << *r.error;
  EXPECT_TRUE(test::closed_and_consistent(r.triangles));
  EXPECT_NEAR(enclosed_volume(r.triangles), 1.25, 1e-6);
}

TEST(Csg, SphereCutByAHalfSpaceKeepsHalfItsVolume) {
  // The icosphere is symmetric about z = 0, so the half below the plane holds exactly half its volume.
  const ShapeResult sphere = make_sphere({0, 0, 0}, 1.0f, 3);
  CsgResult r = compute_csg(CsgOperation::intersection,
                            {{{sphere.triangles, 0}}, {box({-2, -2, -2}, {2, 2, 0}, 1)}});
  ASSERT_FALSE(r.error) << *r.error;
  EXPECT_TRUE(test::closed_and_consistent(r.triangles));
  EXPECT_NEAR(enclosed_volume(r.triangles), enclosed_volume(sphere.triangles) / 2.0, 1e-5);
}

TEST(Csg, DisjointDifferenceAndEmptyIntersection) {
  // A cutter that misses leaves the box whole; disjoint boxes intersect in nothing, which is no error.
  CsgResult miss = compute_csg(CsgOperation::difference, {{box({0, 0, 0}, {1, 1, 1}, 0)}, {box({3, 3, 3}, {4, 4, 4}, 1)}});
  ASSERT_FALSE(miss.error) << *miss.error;
  EXPECT_NEAR(enclosed_volume(miss.triangles), 1.0, 1e-6);
  CsgResult none =
      compute_csg(CsgOperation::intersection, {{box({0, 0, 0}, {1, 1, 1}, 0)}, {box({3, 3, 3}, {4, 4, 4}, 1)}});
  ASSERT_FALSE(none.error) << *none.error;
  EXPECT_TRUE(none.triangles.indices.empty());
}

TEST(Csg, OperandsThatBoundNoSolidAreRefusedByName) {
  // An open disc, a self-intersecting soup and an inside-out box each name the piece at fault.
  CsgResult open = compute_csg(CsgOperation::difference,
                               {{box({0, 0, 0}, {1, 1, 1}, 0)}, {{make_disc({0, 0, 0}, {0, 1, 0}, 1, 16).triangles, 5}}});
  ASSERT_TRUE(open.error);
  EXPECT_EQ(*open.error, "is not closed (16 of its edges border a hole)");
  EXPECT_EQ(open.error_operand, 1u);
  EXPECT_EQ(open.error_tag, 5u);
  TriangleSet soup = make_box({0, 0, 0}, {1, 1, 1}).triangles;
  TriangleSet second = make_box({0.5f, 0.5f, 0.5f}, {2, 2, 2}).triangles;
  for (std::uint32_t i : second.indices) soup.indices.push_back(i + 8);
  soup.positions.insert(soup.positions.end(), second.positions.begin(), second.positions.end());
  CsgResult crossing = compute_csg(CsgOperation::merge, {{{soup, 3}}});
  ASSERT_TRUE(crossing.error);
  EXPECT_EQ(*crossing.error, "intersects itself");
  TriangleSet inside_out = make_box({0, 0, 0}, {1, 1, 1}).triangles;
  for (std::size_t t = 0; t < inside_out.indices.size(); t += 3) std::swap(inside_out.indices[t + 1], inside_out.indices[t + 2]);
  CsgResult inverted = compute_csg(CsgOperation::intersection, {{{inside_out, 4}}});
  ASSERT_TRUE(inverted.error);
  EXPECT_EQ(*inverted.error, "does not bound a volume (it faces inwards, as after inverse, or its parts are nested "
                             "wrongly)");
}

TEST(Csg, ClipKeepsTheSurfaceInsideTheClipperOpen) {
  // The unit cube's surface clipped by a box holding x > 0.5: the face x = 1 and half of four sides, area 3.
  CsgResult r = clip_surface({box({0, 0, 0}, {1, 1, 1}, 2)}, {box({0.5f, -1, -1}, {2, 2, 2}, 3)});
  ASSERT_FALSE(r.error) << *r.error;
  EXPECT_NEAR(area(r.triangles), 3.0, 1e-5);
  EXPECT_FALSE(test::closed_and_consistent(r.triangles));
  for (std::uint32_t tag : r.tags) EXPECT_EQ(tag, 2u);
  CsgResult open_clipper = clip_surface({box({0, 0, 0}, {1, 1, 1}, 2)}, {{make_disc({0, 0, 0}, {0, 1, 0}, 1, 8).triangles, 6}});
  ASSERT_TRUE(open_clipper.error);
  EXPECT_EQ(open_clipper.error_operand, 1u);
}

}  // namespace
}  // namespace thrifty::lang
