// Issue 10: a small far emitter keeps its shadows in thrifty, as in brute, with both oracles
// (docs/gather.md, "Shadows between the vertices"). Scene: tests/unit/final_gather/data/far-sun.scene.
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "gather/final_gather/final_gather.h"
#include "lang/parse.h"
#include "solver/input_geometry.h"
#include "solver/solution.h"
#include "tests/unit/solved_file.h"

namespace thrifty::gather {
namespace {

using Solved = thrifty::test::SolvedFile;

Solved solve_far_sun() { return thrifty::test::solve_file("tests/unit/final_gather/data/far-sun.scene"); }

struct FloorPoint {
  std::uint32_t triangle;
  float u, v;
};

// Points of a grid on the floor (y = 0, facing up) outside the block, with the leaf triangle holding each.
std::vector<FloorPoint> floor_points(const solver::Solution& sol, float lo, float hi, float step) {
  const solver::LeafMesh& m = sol.leaf_mesh;
  std::vector<FloorPoint> out;
  for (float x = lo; x <= hi; x += step)
    for (float z = lo; z <= hi; z += step) {
      if (std::fabs(x) <= 1.05f && std::fabs(z) <= 1.05f) continue;  // under the block
      for (std::uint32_t t = 0; t < m.triangle_count(); ++t) {
        const solver::Node& e = sol.nodes[m.element[t]];
        if (e.normal.y < 0.99f || std::fabs(e.centroid.y) > 1e-4f) continue;
        glm::vec3 a = m.positions[m.indices[3 * t]], b = m.positions[m.indices[3 * t + 1]],
                  c = m.positions[m.indices[3 * t + 2]];
        // Barycentrics in the xz plane.
        float det = (b.x - a.x) * (c.z - a.z) - (c.x - a.x) * (b.z - a.z);
        float u = ((x - a.x) * (c.z - a.z) - (c.x - a.x) * (z - a.z)) / det;
        float v = ((b.x - a.x) * (z - a.z) - (x - a.x) * (b.z - a.z)) / det;
        if (u < 0.0f || v < 0.0f || u + v > 1.0f) continue;
        out.push_back({t, u, v});
        break;
      }
    }
  return out;
}

scene::Settings with(const scene::Settings& base, scene::GatherMethod method, scene::Oracle oracle) {
  scene::Settings s = base;
  s.gather.method = method;
  s.gather.oracle = oracle;
  return s;
}

TEST(FarEmitter, ThriftyKeepsTheShadowsBruteShowsWithBothOracles) {
  Solved s = solve_far_sun();
  const std::vector<FloorPoint> near = floor_points(s.solution, -6.0f, 6.0f, 0.25f);
  ASSERT_GT(near.size(), 1000u);
  FinalGather brute(s.geometry, s.solution, with(s.scene.settings, scene::GatherMethod::brute, scene::Oracle::vertex),
                    scene::silent_progress());
  std::vector<float> reference;
  SampleCounts counts;
  float lit = 0.0f;
  for (const FloorPoint& p : near) {
    reference.push_back(brute.radiance(p.triangle, p.u, p.v, counts).y);
    lit = std::max(lit, reference.back());
  }
  std::size_t shadow = 0;
  for (float r : reference) shadow += r < 0.5f * lit ? 1 : 0;
  ASSERT_GT(shadow, 50u) << "the block casts a shadow in brute";
  for (scene::Oracle oracle : {scene::Oracle::vertex, scene::Oracle::link}) {
    FinalGather thrifty(s.geometry, s.solution, with(s.scene.settings, scene::GatherMethod::thrifty, oracle),
                        scene::silent_progress());
    std::size_t agree = 0, shadow_thrifty = 0;
    for (std::size_t i = 0; i < near.size(); ++i) {
      float r = thrifty.radiance(near[i].triangle, near[i].u, near[i].v, counts).y;
      shadow_thrifty += r < 0.5f * lit ? 1 : 0;
      agree += std::fabs(r - reference[i]) <= 0.02f * lit ? 1 : 0;
    }
    EXPECT_EQ(shadow_thrifty, shadow) << scene::to_string(oracle);
    EXPECT_EQ(agree, near.size()) << scene::to_string(oracle);
  }
}

TEST(FarEmitter, ThriftyTracesTheSunOnlyNearTheShadow) {
  // Over the whole floor, thrifty's shadow rays stay a small share of brute's: V is traced only where a point's own
  // shaft to the sun holds the block.
  Solved s = solve_far_sun();
  const std::vector<FloorPoint> all = floor_points(s.solution, -48.0f, 48.0f, 2.0f);
  FinalGather brute(s.geometry, s.solution, with(s.scene.settings, scene::GatherMethod::brute, scene::Oracle::vertex),
                    scene::silent_progress());
  SampleCounts brute_counts;
  for (const FloorPoint& p : all) brute.radiance(p.triangle, p.u, p.v, brute_counts);
  for (scene::Oracle oracle : {scene::Oracle::vertex, scene::Oracle::link}) {
    FinalGather thrifty(s.geometry, s.solution, with(s.scene.settings, scene::GatherMethod::thrifty, oracle),
                        scene::silent_progress());
    SampleCounts counts;
    for (const FloorPoint& p : all) thrifty.radiance(p.triangle, p.u, p.v, counts);
    EXPECT_LT(counts.visibility, 0.05 * brute_counts.visibility) << scene::to_string(oracle);
  }
}

}  // namespace
}  // namespace thrifty::gather
