// The shaft test of the push and of the point shader (leaf_links.h, shaft_occupied; docs/gather.md, "Shadows
// between the vertices"): conservative (a blocker of some segment between receiver and sender is always found), and
// its speed-ups (the index of smallest altitudes, the hint, the tetrahedron's faces asked of whole clusters) change
// no answer.
#include <cmath>
#include <cstdint>
#include <vector>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "gather/final_gather/leaf_links.h"
#include "hand_solution.h"
#include "lang/numerics/hash.h"
#include "solver/solution.h"

namespace thrifty::gather {
namespace {

using testing::surface;

// A cluster over the surface nodes [first, first + count) of `nodes`, with the solver's bounds (area-weighted
// centroid, the ball about it and the box over the member corners).
void finish_cluster(std::vector<solver::Node>& nodes, solver::NodeId id, solver::NodeId first, std::uint32_t count) {
  solver::Node& c = nodes[id];
  c.kind = solver::NodeKind::cluster;
  c.first_child = first;
  c.child_count = count;
  c.box_lo = glm::vec3(1e30f), c.box_hi = glm::vec3(-1e30f);
  glm::vec3 weighted(0.0f);
  c.area = 0.0f;
  for (std::uint32_t k = 0; k < count; ++k) {
    const solver::Node& q = nodes[first + k];
    weighted += q.area * q.centroid, c.area += q.area;
    c.box_lo = glm::min(c.box_lo, q.box_lo), c.box_hi = glm::max(c.box_hi, q.box_hi);
  }
  c.centroid = weighted / c.area;
  c.radius = 0.0f;
  for (std::uint32_t k = 0; k < count; ++k)
    for (const glm::vec3& p : nodes[first + k].corner) c.radius = std::max(c.radius, glm::length(p - c.centroid));
}

// Node 0: the root over 1 (the sender: a triangle, or a cluster over the triangles `sender`) and 2 (the blocker);
// a cluster sender's triangles are nodes 3 on.
solver::Solution scene_of(const std::vector<glm::vec3>& sender, glm::vec3 b0, glm::vec3 b1, glm::vec3 b2) {
  solver::Solution sol;
  sol.nodes.resize(3);
  const bool cluster = sender.size() > 3;
  if (!cluster) sol.nodes[1] = surface(sender[0], sender[1], sender[2], 0, 0);
  sol.nodes[2] = surface(b0, b1, b2, 0, 1);
  if (cluster) {
    for (std::size_t i = 0; i + 2 < sender.size(); i += 3)
      sol.nodes.push_back(surface(sender[i], sender[i + 1], sender[i + 2], 1, static_cast<std::uint32_t>(2 + i / 3)));
    finish_cluster(sol.nodes, 1, 3, static_cast<std::uint32_t>(sol.nodes.size() - 3));
    sol.nodes[1].parent = 0;
  }
  finish_cluster(sol.nodes, 0, 1, 2);
  sol.nodes[0].parent = solver::kNoNode;
  sol.root = 0;
  return sol;
}

LeafReceiver receiver(glm::vec3 a, glm::vec3 b, glm::vec3 c) {
  LeafReceiver r;
  r.corner[0] = a, r.corner[1] = b, r.corner[2] = c;
  r.centroid = (a + b + c) / 3.0f;
  r.normal = glm::normalize(glm::cross(b - a, c - a));
  r.longest_edge = std::max({glm::length(b - a), glm::length(c - b), glm::length(a - c)});
  return r;
}

// Whether the segment (p, q) meets triangle (a, b, c) (Moller-Trumbore, ends included).
bool segment_meets(glm::vec3 p, glm::vec3 q, glm::vec3 a, glm::vec3 b, glm::vec3 c) {
  const glm::vec3 d = q - p, e1 = b - a, e2 = c - a, h = glm::cross(d, e2);
  const float det = glm::dot(e1, h);
  if (std::fabs(det) < 1e-12f) return false;
  const glm::vec3 s = p - a;
  const float u = glm::dot(s, h) / det;
  if (u < 0.0f || u > 1.0f) return false;
  const glm::vec3 k = glm::cross(s, e1);
  const float v = glm::dot(d, k) / det;
  if (v < 0.0f || u + v > 1.0f) return false;
  const float t = glm::dot(e2, k) / det;
  return t >= 0.0f && t <= 1.0f;
}

float unit(std::uint64_t key) { return static_cast<float>(numerics::splitmix64_finalise(key) >> 40) / 16777216.0f; }

glm::vec3 on_triangle(glm::vec3 a, glm::vec3 b, glm::vec3 c, float u, float v) {
  if (u + v > 1.0f) u = 1.0f - u, v = 1.0f - v;
  return a + u * (b - a) + v * (c - a);
}

// The unit receiver triangle at z = 0 facing up, the same triangle at z = 4 facing down as the sender.
const glm::vec3 kR0{0, 0, 0}, kR1{1, 0, 0}, kR2{0, 1, 0};
const std::vector<glm::vec3> kSender{{0, 0, 4}, {0, 1, 4}, {1, 0, 4}};

TEST(Shaft, ABlockerInsideTheShaftIsFound) {
  const LeafReceiver r = receiver(kR0, kR1, kR2);
  // A small triangle halfway up, over the middle of the receiver: it cuts segments from r to s.
  const glm::vec3 c{0.3f, 0.3f, 2.0f};
  solver::Solution sol = scene_of(kSender, c, c + glm::vec3(0.05f, 0, 0), c + glm::vec3(0, 0.05f, 0));
  EXPECT_TRUE(shaft_occupied(sol, 1, r, false));
  // Its shadow there is wider than r (the penumbra of eq. 5 at half the height is as wide as the sender), so the
  // push's narrow-only test does not count it; low over r it casts a narrow shadow and counts.
  EXPECT_FALSE(shaft_occupied(sol, 1, r));
  const glm::vec3 low{0.3f, 0.3f, 0.2f};
  solver::Solution near = scene_of(kSender, low, low + glm::vec3(0.05f, 0, 0), low + glm::vec3(0, 0.05f, 0));
  EXPECT_TRUE(shaft_occupied(near, 1, r));
  EXPECT_TRUE(shaft_occupied(near, 1, r, true, nullptr));
  const ShaftIndex index = make_shaft_index(near);
  EXPECT_TRUE(shaft_occupied(near, 1, r, true, &index));
  // Seen from a point under it, too (the point shader's test), and not from a point whose tetrahedron misses it.
  EXPECT_TRUE(point_shaft_occupied(sol, 1, {0.3f, 0.3f, 0.0f}, {0, 0, 1}));
  EXPECT_FALSE(point_shaft_occupied(sol, 1, {0.9f, 0.05f, 0.0f}, {0, 0, 1}));
}

TEST(Shaft, APointsShaftToATriangleIsTheirTetrahedron) {
  // Over (0.7, 0.7) at half the height: inside the cone from the point (0.6, 0.6) to the sender's bounding ball
  // (0.33 from its axis, radius 0.37 there), but beyond the tetrahedron of the point and the sender triangle
  // (x + y <= 1.1 there): no segment from the point to the sender meets it. Seen from the receiver triangle, the
  // hull of the two bounding balls holds it.
  const glm::vec3 x{0.6f, 0.6f, 0.0f}, c{0.7f, 0.7f, 2.0f};
  solver::Solution sol = scene_of(kSender, c, c + glm::vec3(0.03f, 0, 0), c + glm::vec3(0, 0.03f, 0));
  EXPECT_FALSE(point_shaft_occupied(sol, 1, x, {0, 0, 1}));
  EXPECT_TRUE(shaft_occupied(sol, 1, receiver(kR0, kR1, kR2), false));
  // A cluster sender over the same triangle split in two: the point's cone to its ball meets the blocker.
  const std::vector<glm::vec3> split{{0, 0, 4}, {0, 1, 4}, {0.5f, 0.5f, 4}, {0, 0, 4}, {0.5f, 0.5f, 4}, {1, 0, 4}};
  solver::Solution clustered = scene_of(split, c, c + glm::vec3(0.03f, 0, 0), c + glm::vec3(0, 0.03f, 0));
  EXPECT_TRUE(point_shaft_occupied(clustered, 1, x, {0, 0, 1}));
}

// Random receivers, senders (a triangle, or a cluster of two) and blockers: whenever the test says free, no
// segment from a point of r to a point of the sender meets the blocker (2,000 segments each, corners included).
TEST(Shaft, FreeMeansNoSegmentMeetsTheBlocker) {
  int free = 0, occupied = 0, blocked_found = 0;
  for (std::uint64_t trial = 0; trial < 4000; ++trial) {
    auto rnd = [&](std::uint64_t k) { return unit(trial * 1000 + k); };
    const glm::vec3 r0{rnd(1), rnd(2), 0.0f}, r1{rnd(3) + 0.5f, rnd(4), 0.0f}, r2{rnd(5), rnd(6) + 0.5f, 0.0f};
    LeafReceiver r = receiver(r0, r1, r2);
    if (r.normal.z < 0.0f) r = receiver(r0, r2, r1);
    const float h = 2.0f + 2.0f * rnd(7);
    std::vector<glm::vec3> sender{{2 * rnd(8) - 0.5f, 2 * rnd(9) - 0.5f, h + rnd(10)},
                                  {2 * rnd(11) - 0.5f, 2 * rnd(12) - 0.5f, h + rnd(13)},
                                  {2 * rnd(14) - 0.5f, 2 * rnd(15) - 0.5f, h + rnd(16)}};
    // Facing down, towards the receiver.
    if (glm::cross(sender[1] - sender[0], sender[2] - sender[0]).z > 0.0f) std::swap(sender[1], sender[2]);
    if (trial % 3 == 0) {
      const glm::vec3 m = 0.5f * (sender[0] + sender[1]);
      sender = {sender[0], m, sender[2], m, sender[1], sender[2]};
    }
    const glm::vec3 b{3 * rnd(17) - 1.0f, 3 * rnd(18) - 1.0f, 0.3f + (h - 0.5f) * rnd(19)};
    const float size = 0.05f + 0.8f * rnd(20);
    const glm::vec3 b0 = b, b1 = b + size * glm::vec3(rnd(21) - 0.5f, rnd(22) - 0.5f, rnd(23) - 0.5f),
                    b2 = b + size * glm::vec3(rnd(24) - 0.5f, rnd(25) - 0.5f, rnd(26) - 0.5f);
    const solver::Solution sol = scene_of(sender, b0, b1, b2);
    const bool says = shaft_occupied(sol, 1, r, false);
    const bool says_point = point_shaft_occupied(sol, 1, r.corner[0], r.normal);
    // The push's narrow-only test gives the same answer with the index as without it (the index only skips
    // subtrees that hold no narrow blocker), and with any hint (a hint counts only where the walk reaches it).
    const ShaftIndex index = make_shaft_index(sol);
    const bool narrow = shaft_occupied(sol, 1, r, true);
    EXPECT_EQ(shaft_occupied(sol, 1, r, true, &index), narrow) << "trial " << trial;
    for (solver::NodeId h : {solver::NodeId(0), solver::NodeId(1), solver::NodeId(2), solver::NodeId(3), solver::kNoNode}) {
      solver::NodeId hint = h;
      EXPECT_EQ(shaft_occupied(sol, 1, r, true, &index, &hint), narrow) << "trial " << trial << " hint " << h;
      hint = h;
      EXPECT_EQ(shaft_occupied(sol, 1, r, false, nullptr, &hint), says) << "trial " << trial << " hint " << h;
      hint = h;  // the point shader's hint, per sender (point_shader.cpp)
      EXPECT_EQ(point_shaft_occupied(sol, 1, r.corner[0], r.normal, &hint), says_point)
          << "trial " << trial << " point hint " << h;
      // The index's compact copies of the clusters (ShaftIndex::nodes, which the shader's walks read) give every
      // test the same answer.
      hint = h;
      EXPECT_EQ(shaft_occupied(sol, 1, r, false, &index, &hint), says) << "trial " << trial << " index, hint " << h;
      hint = h;
      EXPECT_EQ(point_shaft_occupied(sol, 1, r.corner[0], r.normal, &hint, &index), says_point)
          << "trial " << trial << " point, index, hint " << h;
    }
    // Only points in front of a triangle sender receive from it (one-sided senders, docs/gather.md "Sender
    // radiosity"); a cluster sender has no plane.
    const solver::Node& sn = sol.nodes[1];
    auto receives = [&](glm::vec3 x) {
      return sn.kind != solver::NodeKind::surface || glm::dot(x - sn.centroid, sn.normal) > 0.0f;
    };
    bool meets = false, meets_point = false;
    for (std::uint64_t k = 0; k < 2000 && !(meets && meets_point); ++k) {
      const glm::vec3 x = k < 3 ? r.corner[k]
                                : on_triangle(r0, r1, r2, unit(trial * 7919 + 3 * k), unit(trial * 7919 + 3 * k + 1));
      const std::size_t tri = 3 * (numerics::splitmix64_finalise(trial * 104729 + k) % (sender.size() / 3));
      const float u = unit(trial * 7919 + 3 * k + 2), v = unit(trial * 6007 + k);
      const glm::vec3 y = on_triangle(sender[tri], sender[tri + 1], sender[tri + 2], u, v);
      meets = meets || (receives(x) && segment_meets(x, y, b0, b1, b2));
      meets_point = meets_point || (receives(r.corner[0]) && segment_meets(r.corner[0], y, b0, b1, b2));
    }
    if (meets) {
      EXPECT_TRUE(says) << "trial " << trial << ": a segment meets the blocker, the shaft was called free";
    }
    if (meets_point) {
      EXPECT_TRUE(says_point) << "trial " << trial << ": the point's shaft was called free";
    }
    free += says ? 0 : 1;
    occupied += says ? 1 : 0;
    blocked_found += meets ? 1 : 0;
  }
  // The trials must test both answers.
  EXPECT_GT(free, 300);
  EXPECT_GT(blocked_found, 150);
  EXPECT_GT(occupied, blocked_found);
}

}  // namespace
}  // namespace thrifty::gather
