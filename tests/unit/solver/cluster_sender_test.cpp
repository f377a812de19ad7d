// A cluster as a sender shows the projected area of the members that face the receiver (docs/solver.md S6,
// "Clusters as senders"): for a box along the axes, exactly the faces it turns towards the receiver.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>

#include "solver/hierarchy.h"
#include "test_scenes.h"

namespace thrifty::solver {
namespace {

using namespace testing;

// What the faces of box [lo, hi] show towards unit direction d: each face's area times max(0, n . d).
float box_shows(glm::vec3 lo, glm::vec3 hi, glm::vec3 d) {
  const glm::vec3 size = hi - lo;
  const float area[3] = {size.y * size.z, size.x * size.z, size.x * size.y};
  float shown = 0.0f;
  for (int axis = 0; axis < 3; ++axis) shown += area[axis] * std::fabs(d[axis]);  // one of the two faces faces d
  return shown;
}

TEST(ClusterSender, AFlatBoxShowsTheFacesItTurnsTowardsTheReceiver) {
  // The lit room's lamp: 0.6 x 0.02 x 1.2. From below it shows its bottom, 0.72 m^2; the isotropic A / 4 that a
  // cluster used to show is 0.378, so a room below it got half the lamp's light from its cluster links.
  const glm::vec3 lo(-0.3f, 2.6f, 0.5f), hi(0.3f, 2.62f, 1.7f);
  scene::Scene s;
  add_box(add_mesh(s, add_material(s, glm::vec3(0.5f), glm::vec3(1.0f))), lo, hi, false);
  InputGeometry g = geometry_of(s);
  scene::RadiositySettings settings;
  Solution sol;
  SolverState state{g, settings, 1, sol, {}, {}, 0.0, {}};
  build_hierarchy(state);
  ASSERT_EQ(sol.nodes[sol.root].kind, NodeKind::cluster);
  ASSERT_EQ(sol.nodes[sol.root].member_count, 12u);
  const float total = sol.nodes[sol.root].area;
  EXPECT_NEAR(0.25f * total, 0.378f, 1e-3f);
  for (glm::vec3 d : {glm::vec3(0, -1, 0), glm::vec3(1, 0, 0), glm::vec3(0, 0, -1), glm::vec3(0.3f, -0.8f, 0.5f),
                      glm::vec3(-0.6f, 0.2f, 0.7f)}) {
    d = glm::normalize(d);
    EXPECT_NEAR(facing_area(state.facing[sol.root], d), box_shows(lo, hi, d), 1e-4f)
        << "towards " << d.x << " " << d.y << " " << d.z;
  }
}

}  // namespace
}  // namespace thrifty::solver
