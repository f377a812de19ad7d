// The Embree-backed tracer: nearest hits with barycentrics, segment occlusion trimmed at both ends, batches.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include <glm/geometric.hpp>

#include "solver/ray_tracer.h"

namespace thrifty::solver {
namespace {

// A unit square in the plane z = 0 (two triangles) and, above it, a small blocker square at z = 1.
std::vector<glm::vec3> floor_and_blocker() {
  return {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 0, 0}, {1, 1, 0}, {0, 1, 0},
          {0.4f, 0.4f, 1}, {0.6f, 0.4f, 1}, {0.6f, 0.6f, 1}, {0.4f, 0.4f, 1}, {0.6f, 0.6f, 1}, {0.4f, 0.6f, 1}};
}

TEST(RayTracer, NearestHitHasTriangleAndBarycentrics) {
  RayTracer tracer(floor_and_blocker());
  Hit hit = tracer.intersect({0.9f, 0.2f, 5.0f}, {0, 0, -1});
  ASSERT_TRUE(hit.valid);
  EXPECT_EQ(hit.triangle, 0u);
  EXPECT_NEAR(hit.t, 5.0f, 1e-5f);
  // p = (1-u-v) p0 + u p1 + v p2 with p0 = (0,0), p1 = (1,0), p2 = (1,1): u = 0.7, v = 0.2.
  EXPECT_NEAR(hit.u, 0.7f, 1e-5f);
  EXPECT_NEAR(hit.v, 0.2f, 1e-5f);
  Hit blocked = tracer.intersect({0.5f, 0.5f, 5.0f}, {0, 0, -2});
  ASSERT_TRUE(blocked.valid);
  EXPECT_GE(blocked.triangle, 2u);
  EXPECT_NEAR(blocked.t, 2.0f, 1e-5f);
}

TEST(RayTracer, SegmentsEndingOnSurfacesAreNotBlockedByThem) {
  RayTracer tracer(floor_and_blocker());
  // From a floor point to a point on the blocker's underside: neither end counts as a blocker.
  EXPECT_FALSE(tracer.occluded({0.5f, 0.5f, 0.0f}, {0.5f, 0.5f, 1.0f}));
  EXPECT_TRUE(tracer.occluded({0.5f, 0.5f, 0.0f}, {0.5f, 0.5f, 2.0f}));
  EXPECT_FALSE(tracer.occluded({0.1f, 0.1f, 0.0f}, {0.1f, 0.1f, 2.0f}));
}

TEST(RayTracer, BatchAgreesWithSingleQueries) {
  RayTracer tracer(floor_and_blocker());
  std::vector<Segment> segments;
  for (int i = 0; i < 150; ++i) {
    float s = i / 150.0f;
    segments.push_back({{s, 0.5f, 0.0f}, {1.0f - s, 0.5f, 3.0f}});
  }
  std::vector<std::uint8_t> blocked(segments.size());
  tracer.occluded(segments, blocked);
  int count = 0;
  for (std::size_t i = 0; i < segments.size(); ++i) {
    EXPECT_EQ(blocked[i] != 0, tracer.occluded(segments[i].from, segments[i].to)) << i;
    count += blocked[i];
  }
  EXPECT_GT(count, 0);
  EXPECT_LT(count, 150);
}

TEST(RayTracer, NearestBlockerToTheEnd) {
  // Two blockers at z = 1 and z = 2 over the floor; seen from the floor end, z = 1 is nearest.
  std::vector<glm::vec3> corners = floor_and_blocker();
  for (glm::vec3 p : floor_and_blocker()) corners.push_back(p + glm::vec3(0, 0, 1));
  RayTracer tracer(corners);
  glm::vec3 light(0.5f, 0.5f, 4.0f), floor_point(0.5f, 0.5f, 0.0f);
  Hit hit = tracer.nearest_blocker_to_end(light, floor_point);
  ASSERT_TRUE(hit.valid);
  glm::vec3 p = floor_point + hit.t * (light - floor_point);
  EXPECT_NEAR(p.z, 1.0f, 1e-4f);
}

TEST(RayTracer, TheEpsilonIsLocalToThePoint) {
  // Issue 13: a sky sphere of radius 30000 made the scene's epsilon 0.6, the size of the objects. Now the offset
  // at a point scales with its coordinates, not with the scene: the floor and blocker with a huge square far away.
  std::vector<glm::vec3> corners = floor_and_blocker();
  for (glm::vec3 p : {glm::vec3(-3e4f, -3e4f, 5e3f), glm::vec3(3e4f, -3e4f, 5e3f), glm::vec3(3e4f, 3e4f, 5e3f)})
    corners.push_back(p);
  RayTracer tracer(corners);
  EXPECT_LT(tracer.epsilon_at({0.5f, 0.5f, 1.0f}), 1e-4f);
  EXPECT_GT(tracer.epsilon_at({3e4f, 0.0f, 0.0f}), 1e-2f);  // 84 float ulps or so there
  EXPECT_LT(tracer.epsilon_at({0.5f, 0.5f, 0.0f}, 0), 1e-4f);  // a plane along the axes is exact
  // A segment from the floor to a point 1 mm above the blocker is blocked; so is one whose end is 1 mm past it.
  EXPECT_TRUE(tracer.occluded({0.5f, 0.5f, 0.0f}, {0.5f, 0.5f, 1.001f}, 0));
  EXPECT_TRUE(tracer.occluded({0.5f, 0.5f, 0.999f}, {0.5f, 0.5f, 1.001f}));
  // A ray 1 mm under the blocker meets it.
  const Hit hit = tracer.intersect({0.5f, 0.5f, 0.999f}, {0, 0, 1});
  ASSERT_TRUE(hit.valid);
  EXPECT_GE(hit.triangle, 2u);
  EXPECT_NEAR(hit.t, 0.001f, 1e-5f);
  // Leaving a surface, a ray never meets that surface again: from points on the floor (with
  // the triangle it lies on), rays in many directions into the upper half space.
  for (int i = 0; i < 200; ++i) {
    const float a = (i % 20 + 0.5f) / 20.0f, b = (i / 20 + 0.5f) / 10.0f;
    const glm::vec3 d(std::cos(6.2832f * a) * b, std::sin(6.2832f * a) * b, 1.0f);
    const glm::vec3 p(0.05f + 0.9f * a, 0.1f + 0.8f * b, 0.0f);
    const Hit up = tracer.intersect(p, d, 0.5f, p.x > p.y ? 0u : 1u);
    EXPECT_FALSE(up.valid && up.triangle < 2u) << i;
  }
}

TEST(RayTracer, ATiltedHugeTriangleWidensTheEpsilonOnItOnly) {
  // Near the origin a tilted triangle 60000 across is known to float precision of its corners' size only:
  // points on it get an epsilon of that size (a ray leaving it does not meet it again), other points do not.
  const std::vector<glm::vec3> corners = {{-3e4f, -3e4f, -3e4f}, {3e4f, -3e4f, 3e4f}, {0.0f, 3e4f, 0.0f},
                                          {0, 0, 1}, {1, 0, 1}, {1, 1, 1}};
  RayTracer tracer(corners);
  EXPECT_GT(tracer.epsilon_at({0.0f, 0.0f, 0.0f}, 0), 1e-2f);
  EXPECT_LT(tracer.epsilon_at({0.0f, 0.0f, 0.0f}, 1), 1e-4f);
  EXPECT_LT(tracer.epsilon_at({0.0f, 0.0f, 0.0f}), 1e-4f);
  const glm::vec3 n = glm::normalize(glm::cross(corners[1] - corners[0], corners[2] - corners[0]));
  for (int i = 0; i < 100; ++i) {
    const glm::vec3 p(0.013f * i - 0.6f, 0.0f, 0.013f * i - 0.6f);  // on the plane x = z through the origin
    const glm::vec3 d = glm::normalize(n + glm::vec3(0.01f * (i % 7), 0.01f * (i % 5), 0.0f));
    const Hit again = tracer.intersect(p, d, 10.0f, 0);
    EXPECT_FALSE(again.valid && again.triangle == 0u) << i;
  }
}

TEST(RayTracer, BackAtFindsABackCoincidentWithTheReportedFront) {
  // Two coincident unit squares at z = 1: one faces down (-z), one up (+z). A ray going up meets the first's front
  // and the second's back at t = 1, and intersect() may report either; back_at() finds the back all the same.
  const std::vector<glm::vec3> down = {{0, 0, 1}, {1, 1, 1}, {1, 0, 1}, {0, 0, 1}, {0, 1, 1}, {1, 1, 1}};
  const std::vector<glm::vec3> up = {{0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  std::vector<glm::vec3> both = down;
  both.insert(both.end(), up.begin(), up.end());
  const glm::vec3 o(0.3f, 0.6f, 0.0f), d(0.0f, 0.0f, 1.0f);
  const float tol = 1e-4f;
  EXPECT_TRUE(RayTracer(both).back_at(o, d, 1.0f, tol));
  EXPECT_TRUE(RayTracer(up).back_at(o, d, 1.0f, tol));
  EXPECT_FALSE(RayTracer(down).back_at(o, d, 1.0f, tol));  // a front alone
  EXPECT_FALSE(RayTracer(both).back_at(o, d, 0.5f, tol));  // nothing at that distance
  EXPECT_FALSE(RayTracer(both).back_at(o, -d, 1.0f, tol)); // behind the origin
  // The back of a front-only triangle (one side of a double-sided surface) never counts, as in intersect().
  const std::vector<std::uint8_t> front_only = {0, 0, 1, 1};
  EXPECT_FALSE(RayTracer(both, front_only).back_at(o, d, 1.0f, tol));
}

TEST(RayTracer, EmptySceneBlocksNothing) {
  RayTracer tracer(std::vector<glm::vec3>{});
  EXPECT_FALSE(tracer.occluded({0, 0, 0}, {1, 1, 1}));
  EXPECT_FALSE(tracer.intersect({0, 0, 0}, {1, 0, 0}).valid);
}

// A no_shadow blocker (POV-Ray's no_shadow, docs/povray.md): camera queries meet it, every other query passes
// through it, front-only or not; the floor under it stays an ordinary blocker.
TEST(RayTracer, NoShadowTrianglesAreSeenByCameraQueriesOnly) {
  const std::vector<std::uint8_t> no_shadow{0, 0, 1, 1};
  for (const std::vector<std::uint8_t>& front_only :
       {std::vector<std::uint8_t>{}, std::vector<std::uint8_t>{0, 0, 1, 1}}) {
    RayTracer tracer(floor_and_blocker(), front_only, no_shadow);
    EXPECT_FALSE(tracer.occluded({0.5f, 0.5f, 0.0f}, {0.5f, 0.5f, 2.0f}));
    std::vector<Segment> segments{{{0.5f, 0.5f, 0.0f}, {0.5f, 0.5f, 2.0f}}, {{0.5f, 0.5f, 2.0f}, {0.5f, 0.5f, -1.0f}}};
    std::vector<std::uint8_t> blocked(2);
    tracer.occluded(segments, blocked);
    EXPECT_EQ(blocked[0], 0);
    EXPECT_EQ(blocked[1], 1);  // the floor still blocks
    const Hit through = tracer.intersect({0.5f, 0.5f, 5.0f}, {0, 0, -1});
    ASSERT_TRUE(through.valid);
    EXPECT_LT(through.triangle, 2u);
    EXPECT_NEAR(through.t, 5.0f, 1e-5f);
    const Hit seen = tracer.intersect_seen({0.5f, 0.5f, 5.0f}, {0, 0, -1});
    ASSERT_TRUE(seen.valid);
    EXPECT_GE(seen.triangle, 2u);
    EXPECT_NEAR(seen.t, 4.0f, 1e-5f);
    EXPECT_FALSE(tracer.nearest_blocker_to_end({0.5f, 0.5f, 0.0f}, {0.5f, 0.5f, 2.0f}).valid);
    EXPECT_FALSE(tracer.back_at({0.5f, 0.5f, 0.5f}, {0, 0, 1}, 0.5f, 0.01f));  // the blocker's back is not met
  }
  // Without the flags the same blocker blocks (the test's own check).
  EXPECT_TRUE(RayTracer(floor_and_blocker()).occluded({0.5f, 0.5f, 0.0f}, {0.5f, 0.5f, 2.0f}));
}

}  // namespace
}  // namespace thrifty::solver
