#include "gather/final_gather/final_gather.h"

#include <cmath>
#include <cstdio>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <glm/gtc/constants.hpp>
#include <gtest/gtest.h>

#include "hand_solution.h"
#include "solver/form_factor.h"

namespace thrifty::gather {
namespace {

using testing::HandScene;
using testing::HandSceneSpec;
using testing::SquareLight;

scene::Settings gather_settings(scene::GatherMethod method, double jnd, int N = 64) {
  scene::Settings s;
  s.gather.method = method;
  s.gather.jnd = jnd;
  s.gather.samples = N;
  s.image.exposure = 1.0;
  return s;
}


// Floor point of leaf triangle t at barycentrics (u, v).
glm::vec3 point_of(const solver::Solution& s, std::uint32_t t, float u, float v) {
  const auto& m = s.leaf_mesh;
  return (1 - u - v) * m.positions[m.indices[3 * t]] + u * m.positions[m.indices[3 * t + 1]] +
         v * m.positions[m.indices[3 * t + 2]];
}

HandScene one_light(bool occluder, float size = 0.5f) {
  HandSceneSpec spec;
  spec.lights.push_back({glm::vec3(0.1f, 0.0f, 1.0f), size, glm::vec3(1.0f)});
  if (occluder) spec.occluder_centre = glm::vec3(0.1f, 0.0f, 0.4f);
  return testing::make_hand_scene(spec);
}

TEST(FinalGather, BruteMatchesAnalyticUnoccluded) {
  // No occluder: brute uses the analytic form factor and every shadow ray is free, so the radiance is
  // rho * L_e * (F to both light triangles) exactly.
  HandScene hs = one_light(false);
  FinalGather fg(*hs.geometry, hs.solution, gather_settings(scene::GatherMethod::brute, 1.0),
                 scene::silent_progress());
  const auto& nodes = hs.solution.nodes;
  for (std::uint32_t t : {0u, 37u, 100u, 250u}) {
    glm::vec3 x = point_of(hs.solution, t, 0.3f, 0.2f);
    float F = 0.0f;
    for (std::size_t i = 1; i < nodes.size(); ++i)
      if (nodes[i].Be.y > 0.0f)
        F += solver::point_to_triangle_form_factor(x, glm::vec3(0, 0, 1), nodes[i].corner[0], nodes[i].corner[1],
                                                   nodes[i].corner[2]);
    SampleCounts c;
    glm::vec3 L = fg.radiance(t, 0.3f, 0.2f, c);
    EXPECT_NEAR(L.y, 0.5f * F, 1e-4f * std::max(1.0f, F)) << t;
    EXPECT_GT(c.visibility, 0.0);
  }
}

}  // namespace
}  // namespace thrifty::gather

namespace thrifty::gather {
namespace {

// The floor point nearest to (px, py): the leaf triangle and its barycentrics.
struct FloorPoint {
  std::uint32_t t;
  float u, v;
};

FloorPoint floor_point(const solver::Solution& s, float px, float py) {
  const auto& m = s.leaf_mesh;
  for (std::uint32_t t = 0; t < m.triangle_count(); ++t) {
    glm::vec3 a = m.positions[m.indices[3 * t]], b = m.positions[m.indices[3 * t + 1]],
              c = m.positions[m.indices[3 * t + 2]];
    glm::vec2 e1(b - a), e2(c - a), d(px - a.x, py - a.y);
    float det = e1.x * e2.y - e1.y * e2.x;
    float u = (d.x * e2.y - d.y * e2.x) / det, v = (e1.x * d.y - e1.y * d.x) / det;
    if (u >= 0 && v >= 0 && u + v <= 1) return {t, u, v};
  }
  return {0, 0, 0};
}

TEST(FinalGather, ContinuousAcrossEdges) {
  // A point on the edge a-c shared by triangles (a, b, c) and (a, c, d) gets the same value from both, for
  // thrifty with mixed classes (an occluder casts a penumbra) and for brute.
  HandScene hs = one_light(true);
  for (auto method : {scene::GatherMethod::thrifty, scene::GatherMethod::brute}) {
    FinalGather fg(*hs.geometry, hs.solution, gather_settings(method, 1.0), scene::silent_progress());
    const auto& idx = hs.solution.leaf_mesh.indices;
    for (std::uint32_t cell : {50u, 60u, 62u, 75u}) {
      std::uint32_t t1 = 2 * cell, t2 = 2 * cell + 1;  // (a, b, c) and (a, c, d)
      ASSERT_EQ(idx[3 * t1], idx[3 * t2]);
      ASSERT_EQ(idx[3 * t1 + 2], idx[3 * t2 + 1]);
      for (float f : {0.2f, 0.5f, 0.9f}) {
        SampleCounts c1, c2;
        glm::vec3 L1 = fg.radiance(t1, 0.0f, f, c1), L2 = fg.radiance(t2, f, 0.0f, c2);
        EXPECT_NEAR(L1.x, L2.x, 1e-4f * std::max(1e-3f, L1.x)) << cell << " " << f;
        EXPECT_EQ(c1.visibility, c2.visibility);
      }
    }
  }
}

// Mean relative difference of two methods' radiance over a grid of floor points.
double mean_relative_difference(const HandScene& hs, const FinalGather& a, const FinalGather& b) {
  double diff = 0.0, sum = 0.0;
  for (float y = -0.9f; y < 0.9f; y += 0.07f)
    for (float x = -0.9f; x < 0.9f; x += 0.07f) {
      FloorPoint p = floor_point(hs.solution, x, y);
      SampleCounts c;
      glm::vec3 La = a.radiance(p.t, p.u, p.v, c), Lb = b.radiance(p.t, p.u, p.v, c);
      diff += std::fabs(La.y - Lb.y);
      sum += Lb.y;
    }
  return diff / sum;
}

TEST(FinalGather, JndZeroMatchesBrute) {
  // With JND 0 every varying term is resampled, so thrifty equals brute up to the senders it drops as invisible.
  HandScene hs = one_light(true);
  FinalGather thrifty(*hs.geometry, hs.solution, gather_settings(scene::GatherMethod::thrifty, 0.0),
                      scene::silent_progress());
  FinalGather brute(*hs.geometry, hs.solution, gather_settings(scene::GatherMethod::brute, 0.0),
                    scene::silent_progress());
  EXPECT_LT(mean_relative_difference(hs, thrifty, brute), 0.01);
  EXPECT_GT(thrifty.preparation().fraction_vis_sampled, 0.0);
}

TEST(FinalGather, SmoothLightingIsInterpolated) {
  // One large light, no occluder: the variations stay below 1 JND, so almost nothing is resampled and the
  // result still matches brute closely.
  HandSceneSpec spec;
  spec.grid = 24;
  spec.lights.push_back({glm::vec3(0.0f, 0.0f, 3.0f), 2.5f, glm::vec3(1.0f)});
  HandScene hs = testing::make_hand_scene(spec);
  FinalGather thrifty(*hs.geometry, hs.solution, gather_settings(scene::GatherMethod::thrifty, 1.0),
                      scene::silent_progress());
  FinalGather brute(*hs.geometry, hs.solution, gather_settings(scene::GatherMethod::brute, 1.0),
                    scene::silent_progress());
  EXPECT_LT(thrifty.preparation().fraction_vis_sampled, 0.1);
  EXPECT_LT(thrifty.preparation().fraction_ff_sampled, 0.1);
  EXPECT_LT(mean_relative_difference(hs, thrifty, brute), 0.01);
}

TEST(FinalGather, OccluderResamplesVisibilityOnlyNearShadow) {
  // A small occluder: shadow rays are traced in its penumbra, none far from the shadow; the result matches
  // brute to within a few percent.
  HandScene hs = one_light(true);
  FinalGather thrifty(*hs.geometry, hs.solution, gather_settings(scene::GatherMethod::thrifty, 1.0),
                      scene::silent_progress());
  FinalGather brute(*hs.geometry, hs.solution, gather_settings(scene::GatherMethod::brute, 1.0),
                    scene::silent_progress());
  SampleCounts far, near;
  for (auto [x, y] : {std::pair{-0.85f, -0.8f}, {0.85f, 0.8f}, {-0.8f, 0.85f}}) {
    FloorPoint p = floor_point(hs.solution, x, y);
    thrifty.radiance(p.t, p.u, p.v, far);
  }
  FloorPoint p = floor_point(hs.solution, 0.1f + 0.3f, 0.01f);
  thrifty.radiance(p.t, p.u, p.v, near);
  EXPECT_EQ(far.visibility, 0.0);
  EXPECT_GT(near.visibility, 0.0);
  double f = thrifty.preparation().fraction_vis_sampled;
  EXPECT_GT(f, 0.0);
  EXPECT_LT(f, 0.6);
  EXPECT_LT(mean_relative_difference(hs, thrifty, brute), 0.03);
}

TEST(FinalGather, DeterministicWhateverTheOrder) {
  // The same point asked twice, before and after other points, gives the bit-identical value.
  HandScene hs = one_light(true);
  FinalGather fg(*hs.geometry, hs.solution, gather_settings(scene::GatherMethod::thrifty, 1.0),
                 scene::silent_progress());
  SampleCounts c;
  glm::vec3 first = fg.radiance(70, 0.3f, 0.3f, c);
  for (std::uint32_t t = 0; t < 40; ++t) fg.radiance(t, 0.2f, 0.1f, c);
  EXPECT_EQ(first, fg.radiance(70, 0.3f, 0.3f, c));
}

}  // namespace
}  // namespace thrifty::gather

namespace thrifty::gather {
namespace {

// Pixel samples per leaf triangle as the visible-triangle pass counts them: `per_triangle` on the two triangles
// of each cell of one row across the floor (cells 60 to 71), none elsewhere.
std::vector<std::uint32_t> one_row_seen(const solver::Solution& sol, std::uint32_t per_triangle) {
  std::vector<std::uint32_t> seen(sol.leaf_mesh.triangle_count(), 0);
  for (std::uint32_t cell = 60; cell < 72; ++cell) seen[2 * cell] = seen[2 * cell + 1] = per_triangle;
  return seen;
}

TEST(FinalGather, PreparesOnlyTheSeenTrianglesAndGivesTheSameValuesThere) {
  // Told which triangles the pixels see (one row of cells across the floor), the gather prepares only their
  // corners and, for the vertex oracle, the 1-ring; there it gives what the fully prepared gather gives (brute
  // bit for bit, thrifty up to the few neighbours whose own neighbours are unknown), and an unseen triangle
  // falls back to its HR radiosity.
  HandScene hs = one_light(true);
  const solver::Solution& sol = hs.solution;
  const std::vector<std::uint32_t> seen = one_row_seen(sol, 100);
  for (auto method : {scene::GatherMethod::brute, scene::GatherMethod::thrifty}) {
    scene::Settings st = gather_settings(method, 1.0);
    FinalGather all(*hs.geometry, sol, st, scene::silent_progress());
    FinalGather some(*hs.geometry, sol, st, scene::silent_progress(), seen);
    if (method == scene::GatherMethod::thrifty) {
      EXPECT_EQ(all.preparation().vertices_prepared, all.preparation().vertices);
    }
    EXPECT_LT(some.preparation().vertices_listed, 0.5 * all.preparation().vertices);
    EXPECT_LT(some.preparation().vertex_shadow_rays, 0.5 * all.preparation().vertex_shadow_rays + 1.0);
    for (std::uint32_t t = 120; t < 144; ++t) {
      SampleCounts c1, c2;
      glm::vec3 a = all.radiance(t, 0.3f, 0.3f, c1), b = some.radiance(t, 0.3f, 0.3f, c2);
      if (method == scene::GatherMethod::brute) {
        EXPECT_EQ(a, b) << t;
      } else {
        EXPECT_NEAR(a.y, b.y, 0.01f * a.y + 1e-5f) << t;
      }
    }
    SampleCounts c;
    const std::uint32_t unseen = 10;
    ASSERT_FALSE(seen[unseen]);
    EXPECT_EQ(some.radiance(unseen, 0.3f, 0.3f, c), sol.nodes[sol.leaf_mesh.element[unseen]].B / glm::pi<float>());
    EXPECT_EQ(c.visibility, 0.0);
  }
}

TEST(FinalGather, CornersSharedByFewSamplesResampleEverySenderAsBruteDoes) {
  // A row of triangles seen by one pixel sample each: no corner is shared by enough samples to repay the vertex
  // pass, so thrifty traces no vertex rays and resamples every sender there, with brute's samples and rays.
  HandScene hs = one_light(true);
  const solver::Solution& sol = hs.solution;
  const std::vector<std::uint32_t> few = one_row_seen(sol, 1);
  FinalGather thrifty(*hs.geometry, sol, gather_settings(scene::GatherMethod::thrifty, 1.0),
                      scene::silent_progress(), few);
  FinalGather brute(*hs.geometry, sol, gather_settings(scene::GatherMethod::brute, 1.0),
                    scene::silent_progress(), few);
  EXPECT_EQ(thrifty.preparation().vertex_shadow_rays, 0.0);
  EXPECT_GT(thrifty.preparation().vertices_resampled, 0.0);
  for (std::uint32_t t = 120; t < 144; ++t) {
    SampleCounts c1, c2;
    glm::vec3 a = thrifty.radiance(t, 0.3f, 0.3f, c1), b = brute.radiance(t, 0.3f, 0.3f, c2);
    EXPECT_NEAR(a.y, b.y, 1e-6f * b.y) << t;  // the same samples, summed per corner instead of once
    EXPECT_EQ(c1.visibility, c2.visibility);
  }
}

}  // namespace
}  // namespace thrifty::gather
