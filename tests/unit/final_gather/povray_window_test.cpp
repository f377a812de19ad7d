// A POV-Ray room whose window is a CSG difference, lit by a sun outside (data/window-room.pov): the floor is lit
// where the sun shines through the hole, with POV-Ray's brightness there, and only by bounced light elsewhere.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "gather/final_gather/final_gather.h"
#include "tests/unit/solved_file.h"

namespace thrifty::gather {
namespace {

// The floor's leaf triangle under (x, z) and the barycentrics of the point in it (the floor is y = 0.1, up).
bool locate(const solver::Solution& sol, float x, float z, std::uint32_t& triangle, float& u, float& v) {
  const solver::LeafMesh& m = sol.leaf_mesh;
  for (std::uint32_t t = 0; t < m.triangle_count(); ++t) {
    const solver::Node& e = sol.nodes[m.element[t]];
    if (e.normal.y < 0.99f || std::fabs(e.centroid.y - 0.1f) > 1e-4f) continue;
    const glm::vec3 a = m.positions[m.indices[3 * t]], b = m.positions[m.indices[3 * t + 1]],
                    c = m.positions[m.indices[3 * t + 2]];
    const float det = (b.x - a.x) * (c.z - a.z) - (c.x - a.x) * (b.z - a.z);
    u = ((x - a.x) * (c.z - a.z) - (c.x - a.x) * (z - a.z)) / det;
    v = ((b.x - a.x) * (z - a.z) - (x - a.x) * (b.z - a.z)) / det;
    if (u >= 0.0f && v >= 0.0f && u + v <= 1.0f) {
      triangle = t;
      return true;
    }
  }
  return false;
}

void expect_sun_through_the_hole_only(const char* path) {
  thrifty::test::SolvedFile s = thrifty::test::solve_file(path, 1);
  // The sun is 45 degrees up along +x: through the window (y 1 to 2 in the wall at x = 2.9 to 3) it lights the
  // floor for x in about [1.1, 2], |z| < 0.5. POV-Ray shows rho * C * cos(45 deg) = 0.56 * 0.707 there.
  for (scene::GatherMethod method : {scene::GatherMethod::brute, scene::GatherMethod::thrifty}) {
    scene::Settings settings = s.scene.settings;
    settings.gather.method = method;
    FinalGather gather(s.geometry, s.solution, settings, scene::silent_progress());
    SampleCounts counts;
    const auto radiance = [&](float x, float z) {
      std::uint32_t t = 0;
      float u = 0, v = 0;
      EXPECT_TRUE(locate(s.solution, x, z, t, u, v)) << x << ", " << z;
      return gather.radiance(t, u, v, counts).y;
    };
    const float lit = radiance(1.55f, 0.0f);
    EXPECT_GT(lit, 0.3f);
    EXPECT_LT(lit, 0.6f);
    for (const auto& [x, z] : std::vector<std::pair<float, float>>{{1.55f, 1.5f}, {1.55f, -2.0f}, {-1.5f, 0.0f},
                                                                    {0.5f, 0.0f}, {2.6f, 0.0f}})
      EXPECT_LT(radiance(x, z), lit / 5.0f) << x << ", " << z << " " << scene::to_string(method);
  }
}

TEST(PovWindow, SunlightReachesTheFloorThroughTheHoleOnly) {
  expect_sun_through_the_hole_only("tests/unit/final_gather/data/window-room.pov");
}

TEST(PovWindow, ACoarseFloorWhoseCornersAreAllInShadowStillShowsTheSunPatch) {
  // The floor may not be split (min_area): thrifty dropped the sun at every corner as invisible, though the
  // triangles' shafts to it are occupied, and showed no patch at all (0.00004 where brute shows 0.39).
  expect_sun_through_the_hole_only("tests/unit/final_gather/data/window-room-coarse.pov");
}

}  // namespace
}  // namespace thrifty::gather
