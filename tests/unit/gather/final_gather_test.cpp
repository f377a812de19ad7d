#include "gather/final_gather.h"

#include <cmath>

#include <glm/geometric.hpp>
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

glm::vec3 eye() { return {0.0f, 0.0f, 3.0f}; }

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
  scene::Statistics stats;
  FinalGather fg(*hs.geometry, hs.solution, gather_settings(scene::GatherMethod::brute, 1.0), stats,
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
    glm::vec3 L = fg.radiance(t, 0.3f, 0.2f, eye(), c);
    EXPECT_NEAR(L.y, 0.5f * F, 1e-4f * std::max(1.0f, F)) << t;
    EXPECT_GT(c.visibility, 0.0);
  }
}

}  // namespace
}  // namespace thrifty::gather
