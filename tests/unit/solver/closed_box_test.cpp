// A closed box of uniform reflectance and emission: the exact answer B = pi L_e / (1 - rho) everywhere.
#include <gtest/gtest.h>

#include <cmath>

#include "test_scenes.h"

namespace thrifty::solver {
namespace {

using namespace testing;

scene::Scene closed_box(float rho, float Le, bool double_sided = false) {
  scene::Scene s;
  std::uint32_t m = add_material(s, glm::vec3(rho), glm::vec3(Le));
  add_box(add_mesh(s, m, double_sided), glm::vec3(0), glm::vec3(1), true);
  return s;
}

TEST(ClosedBox, EveryLeafHasTheFurnaceRadiosity) {
  // Uniform emission and reflectance in a closed box: every leaf's B is pi L_e / (1 - rho), within 1%.
  InputGeometry g = geometry_of(closed_box(0.5f, 1.0f));
  scene::RadiositySettings settings;
  settings.min_area = 0.016;
  settings.error = 1e-5;
  Solution sol = solve_quietly(g, settings);
  const double expected = M_PI * 1.0 / (1.0 - 0.5);
  int leaves = 0;
  for (const Node& n : sol.nodes) {
    if (n.kind != NodeKind::surface || !n.is_leaf()) continue;
    ++leaves;
    for (int c = 0; c < 3; ++c) ASSERT_NEAR(n.B[c], expected, 0.01 * expected);
  }
  EXPECT_GT(leaves, 12);
}

TEST(ClosedBox, HoldsForBrightAndScaledBoxes) {
  // The criterion is scale-invariant: a box ten times larger with rho = 0.8 still gives pi L_e / (1 - rho).
  scene::Scene s;
  std::uint32_t m = add_material(s, glm::vec3(0.8f), glm::vec3(2.0f));
  add_box(add_mesh(s, m), glm::vec3(-5), glm::vec3(5), true);
  InputGeometry g = geometry_of(s);
  scene::RadiositySettings settings;
  settings.min_area = 1.6;
  settings.error = 1e-5;
  Solution sol = solve_quietly(g, settings);
  const double expected = M_PI * 2.0 / (1.0 - 0.8);
  for (const Node& n : sol.nodes) {
    if (n.kind == NodeKind::surface && n.is_leaf()) ASSERT_NEAR(n.B.y, expected, 0.01 * expected);
  }
}

TEST(ClosedBox, ClusteringOffLinksAllPairsAndAgrees) {
  // Without clustering every facing pair of the 12 triangles starts linked (10 per triangle: not its coplanar
  // partner, not itself), and the furnace answer is unchanged.
  InputGeometry g = geometry_of(closed_box(0.5f, 1.0f));
  scene::RadiositySettings settings;
  settings.min_area = 0.016;
  settings.error = 1e-5;
  settings.clustering = false;
  settings.iterations = 1;
  scene::Statistics stats;
  Solution sol = solve_quietly(g, settings, &stats);
  EXPECT_EQ(stats.get("hr.warning.unclustered_pairs"), 132.0);
  const double expected = M_PI / (1.0 - 0.5);
  for (const Node& n : sol.nodes) {
    if (n.kind == NodeKind::surface && n.is_leaf()) ASSERT_NEAR(n.B.x, expected, 0.01 * expected);
    if (n.kind == NodeKind::cluster) EXPECT_EQ(sol.links_into(static_cast<NodeId>(&n - sol.nodes.data())).size(), 0u);
  }
}

TEST(ClosedBox, LinksAreSortedByReceiverWithOffsets) {
  // The published links are grouped by receiver and link_offsets has one entry per node plus one.
  InputGeometry g = geometry_of(closed_box(0.5f, 1.0f));
  scene::RadiositySettings settings;
  settings.min_area = 0.01;
  Solution sol = solve_quietly(g, settings);
  ASSERT_EQ(sol.link_offsets.size(), sol.nodes.size() + 1);
  EXPECT_EQ(sol.link_offsets.back(), sol.links.size());
  for (NodeId r = 0; r < sol.nodes.size(); ++r)
    for (const Link& l : sol.links_into(r)) EXPECT_EQ(l.receiver, r);
  EXPECT_EQ(sol.triangle_root.size(), 12u);
  EXPECT_EQ(sol.nodes[sol.root].kind, NodeKind::cluster);
}

}  // namespace
}  // namespace thrifty::solver
