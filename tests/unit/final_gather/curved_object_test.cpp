// The final gather on a curved object: a sphere under a square light and nothing else, against the analytic
// direct light.
#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>
#include <gtest/gtest.h>

#include "gather/final_gather/final_gather.h"
#include "gather/final_gather/sender_geometry.h"
#include "gather/final_gather/sender_sampler.h"
#include "lang/scene/scene.h"
#include "lang/shapes.h"
#include "solver/form_factor.h"
#include "solver/input_geometry.h"
#include "solver/solution.h"

namespace thrifty::gather {
namespace {

constexpr float kLe = 5.0f;
const glm::vec3 kRho(0.7f, 0.3f, 0.2f);

// The README's minimal scene with a black room: a sphere of radius 0.5 at (0, 0.5, 0), a 1 m square light at
// y = 2.49 facing down, inside a double-sided box [-2, 2] x [0, 2.5] x [-2, 2] that reflects nothing (so the
// sphere gets the light only), yet lets the hierarchy cluster the light with the walls.
scene::Scene sphere_under_light() {
  scene::Scene s;
  s.materials.push_back({"", kRho, glm::vec3(0.0f), {}});
  s.materials.push_back({"", glm::vec3(0.5f), glm::vec3(kLe), {}});
  s.materials.push_back({"", glm::vec3(0.0f), glm::vec3(0.0f), {}});
  lang::TriangleSet room = lang::make_box({-2.0f, 0.0f, -2.0f}, {2.0f, 2.5f, 2.0f}).triangles;
  s.meshes.emplace_back();
  s.meshes.back().positions = room.positions;
  s.meshes.back().indices = room.indices;
  s.meshes.back().material = 2;
  s.meshes.back().double_sided = true;
  lang::TriangleSet ball = lang::make_sphere({0.0f, 0.5f, 0.0f}, 0.5f, 3).triangles;
  s.meshes.emplace_back();
  s.meshes.back().positions = ball.positions;
  s.meshes.back().indices = ball.indices;
  s.meshes.back().material = 0;
  s.meshes.emplace_back();
  s.meshes.back().positions = {{-0.5f, 2.49f, -0.5f}, {0.5f, 2.49f, -0.5f}, {0.5f, 2.49f, 0.5f}, {-0.5f, 2.49f, 0.5f}};
  s.meshes.back().indices = {0, 1, 2, 0, 2, 3};  // faces down
  s.meshes.back().material = 1;
  return s;
}

// Radiance rho Le F of the light alone at x (the sphere never shadows its own lit side).
glm::vec3 direct_radiance(const solver::InputGeometry& g, glm::vec3 x, glm::vec3 n) {
  float F = 0.0f;
  for (const solver::InputTriangle& t : g.triangles)
    if (t.Be.y > 0.0f) F += solver::point_to_triangle_form_factor(x, n, t.p[0], t.p[1], t.p[2]);
  return kRho * (kLe * F);
}

// Counts the sphere's leaf-mesh triangles whose radiance at the centroid is off the analytic value by more than
// 3% (plus 1% of the brightest); reports the first few.
int off_analytic(const solver::InputGeometry& g, const solver::Solution& sol, scene::GatherMethod method) {
  scene::Settings settings;
  settings.gather.method = method;
  settings.gather.samples = 64;
  FinalGather gather(g, sol, settings, scene::silent_progress());
  const solver::LeafMesh& mesh = sol.leaf_mesh;
  float brightest = 0.0f;
  for (std::uint32_t t = 0; t < mesh.triangle_count(); ++t) {
    const solver::Node& e = sol.nodes[mesh.element[t]];
    if (e.rho.x > 0.5f) brightest = std::max(brightest, direct_radiance(g, e.centroid, e.normal).x);
  }
  EXPECT_GT(brightest, 0.3f);
  int bad = 0, sphere = 0;
  SampleCounts counts;
  for (std::uint32_t t = 0; t < mesh.triangle_count(); ++t) {
    const solver::Node& e = sol.nodes[mesh.element[t]];
    if (!(e.rho.x > 0.5f)) continue;  // the sphere only
    ++sphere;
    glm::vec3 x(0.0f);
    for (int k = 0; k < 3; ++k) x += mesh.positions[mesh.indices[3 * t + k]] / 3.0f;
    glm::vec3 want = direct_radiance(g, x, e.normal);
    glm::vec3 got = gather.radiance(t, 1.0f / 3, 1.0f / 3, counts);
    for (int c = 0; c < 3; ++c) {
      if (std::fabs(got[c] - want[c]) <= 0.03f * want[c] + 0.01f * brightest * kRho[c] / kRho.x) continue;
      if (++bad <= 5)
        ADD_FAILURE() << "triangle " << t << " at (" << x.x << ", " << x.y << ", " << x.z << ") normal y "
                      << e.normal.y << " channel " << c << ": " << got[c] << ", analytic " << want[c];
    }
  }
  EXPECT_GE(sphere, 1280);
  return bad;
}

struct Solved {
  solver::InputGeometry geometry;
  solver::Solution solution;
};

Solved solve_default() {
  scene::Diagnostics d;
  solver::InputGeometry g = solver::build_input_geometry(sphere_under_light(), d);
  scene::Statistics stats;
  solver::Solution sol = solver::solve(g, scene::RadiositySettings{}, 1, stats, scene::silent_progress());
  return {std::move(g), std::move(sol)};
}

TEST(CurvedObject, BruteMatchesTheAnalyticDirectLightOnASphere) {
  // Every point of the sphere within 3% of rho Le F, its flanks included: a cluster sender holding the light and
  // walls, its isotropic form factor taken from a centroid behind the point, had dropped the light (black patches).
  Solved s = solve_default();
  EXPECT_EQ(off_analytic(s.geometry, s.solution, scene::GatherMethod::brute), 0);
}

TEST(CurvedObject, ThriftyMatchesTheAnalyticDirectLightOnASphere) {
  // The same for the thrifty gather (vertex oracle, JND 1).
  Solved s = solve_default();
  EXPECT_EQ(off_analytic(s.geometry, s.solution, scene::GatherMethod::thrifty), 0);
}

TEST(CurvedObject, ThriftyDoesNotTrustTheLinksZeroVisibility) {
  // A link whose HR shadow rays were all blocked says V = 0 even where the receiver sees part of the sender (a
  // cluster behind a table edge). Here every link is told V = 0: the gather must still find the light with its
  // own rays and match the analytic direct light, not drop every sender (which left the whole sphere black).
  Solved s = solve_default();
  for (solver::Link& l : s.solution.links) l.V = 0.0f, l.partial = false;
  EXPECT_EQ(off_analytic(s.geometry, s.solution, scene::GatherMethod::thrifty), 0);
}

TEST(CurvedObject, EveryNestedClusterSamplesItsOwnMembers) {
  // Clusters share ranges of members with their parents: each one's power-sampled irradiance at a point tends to
  // the sum of its own members' B F (within 10% and 2e-3 with 1024 samples). A shared CDF had sub-clusters
  // overwrite their parents' entries, and some clusters gave 0 at every point.
  Solved s = solve_default();
  SenderSampler sampler(s.solution, s.geometry.tracer, 3);
  const ReceiverPoint r{glm::vec3(0.3f, 0.8f, -0.35f), glm::normalize(glm::vec3(0.6f, 0.6f, -0.6f))};
  int clusters = 0;
  for (solver::NodeId id = 0; id < s.solution.nodes.size(); ++id) {
    const solver::Node& c = s.solution.nodes[id];
    if (c.kind != solver::NodeKind::cluster || c.member_count < 2) continue;
    float want = 0.0f;
    for (std::uint32_t k = 0; k < c.member_count; ++k) {
      const solver::Node& m = s.solution.nodes[s.solution.triangle_root[s.solution.cluster_members[c.first_member + k]]];
      want += m.B.y * triangle_form_factor(m, r.x, r.n);
    }
    float got = sampler.unoccluded_estimate(id, r, 1024.0f).y;
    EXPECT_NEAR(got, want, 0.1f * want + 2e-3f) << "cluster " << id << " of " << c.member_count << " members";
    ++clusters;
  }
  EXPECT_GT(clusters, 100);
}

}  // namespace
}  // namespace thrifty::gather
