#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include "gather/final_gather/sobol_sequence.h"
#include "gather/path_tracer.h"
#include "gather/render.h"
#include "gather/screen/camera.h"
#include "solver/form_factor.h"
#include "test_scenes.h"

namespace thrifty::gather {
namespace {

using scene::GatherMethod;

RenderOutput render_scene(const scene::Scene& s, const scene::Settings& settings, const solver::InputGeometry& g,
                          scene::Statistics& stats) {
  RenderRequest request{&s, settings, &g, nullptr, false};
  return render(request, stats, scene::silent_progress());
}

// Path-traces `s` at 6 x 6 pixels, 1024 samples, depth 40, and expects every pixel within `relative` of `expected`.
void expect_furnace_radiance(const scene::Scene& s, glm::vec3 expected, float relative, scene::Statistics& stats) {
  scene::Settings settings = test::small_settings(GatherMethod::path, 6, 1024);
  settings.gather.path_depth = 40;
  solver::InputGeometry g = test::geometry_of(s);
  RenderOutput out = render_scene(s, settings, g, stats);
  ASSERT_TRUE(out.error.empty()) << out.error;
  for (const glm::vec3& p : out.image.pixels)
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(p[c], expected[c], relative * expected[c]);
}

TEST(PathTracer, FurnaceBoxGivesLeOverOneMinusRho) {
  // A closed box of reflectance rho whose walls all emit L_e has radiance L_e / (1 - rho) everywhere.
  scene::Scene s;
  glm::vec3 rho(0.5f, 0.3f, 0.4f), Le(1.0f, 2.0f, 0.5f);
  test::add_closed_box(s, test::add_material(s, rho, Le));
  s.camera = test::camera_at({0.1f, -0.2f, 0.05f}, {0.5f, 0.3f, 1.0f}, 100.0);
  scene::Statistics stats;
  expect_furnace_radiance(s, Le / (1.0f - rho), 0.02f, stats);
  EXPECT_EQ(stats.get("path.samples"), 36.0 * 1024.0);
  EXPECT_EQ(stats.get("image.width"), 6.0);
}

// The box [lo, hi] with outward-facing walls, as furniture is modelled.
void add_solid_box(scene::Scene& s, std::uint32_t material, glm::vec3 lo, glm::vec3 hi) {
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side) {
      int u = (axis + 1) % 3, v = (axis + 2) % 3;
      glm::vec3 corner[4];
      float du[4] = {0, 1, 1, 0}, dv[4] = {0, 0, 1, 1};
      for (int k = 0; k < 4; ++k) {
        corner[k][axis] = side ? hi[axis] : lo[axis];
        corner[k][u] = du[k] ? hi[u] : lo[u];
        corner[k][v] = dv[k] ? hi[v] : lo[v];
      }
      glm::vec3 outward(0.0f);
      outward[axis] = side ? 1.0f : -1.0f;
      test::add_quad(s, material, corner[0], corner[1], corner[2], corner[3], outward);
    }
}

TEST(PathTracer, FurnishedFurnaceGivesLeOverOneMinusRho) {
  // Solid boxes inside the furnace (stacked and touching, against a wall and the floor, interpenetrating, 2 mm
  // apart) change nothing: every front face still sees only emitting fronts, L = L_e / (1 - rho) everywhere. A
  // path that slipped through a contact or a crack would end on a back face and darken its pixel.
  scene::Scene s;
  glm::vec3 rho(0.6f), Le(1.0f, 0.5f, 2.0f);
  std::uint32_t m = test::add_material(s, rho, Le);
  test::add_closed_box(s, m);
  add_solid_box(s, m, {-0.6f, -1.0f, -0.2f}, {-0.2f, -0.6f, 0.2f});
  add_solid_box(s, m, {-0.6f, -0.6f, -0.2f}, {-0.2f, -0.2f, 0.2f});
  add_solid_box(s, m, {-0.4f, -0.8f, -0.1f}, {0.0f, -0.4f, 0.3f});
  add_solid_box(s, m, {0.6f, -1.0f, -0.3f}, {1.0f, -0.3f, 0.3f});
  add_solid_box(s, m, {0.1f, -1.0f, 0.4f}, {0.3f, -0.5f, 0.6f});
  add_solid_box(s, m, {0.302f, -1.0f, 0.4f}, {0.5f, -0.6f, 0.6f});
  s.camera = test::camera_at({0.0f, 0.3f, -0.9f}, {0.0f, -0.7f, 0.3f}, 70.0);
  scene::Statistics stats;
  expect_furnace_radiance(s, Le / (1.0f - rho), 0.03f, stats);
}

// An emitting quad at z = 2 facing -z, filling the view of a camera at the origin looking along +z (or at z = 4
// looking back at its rear face).
scene::Scene emitter_scene(bool from_behind) {
  scene::Scene s;
  std::uint32_t m = test::add_material(s, glm::vec3(0.0f), glm::vec3(1.0f, 2.0f, 0.5f));
  test::add_quad(s, m, {-1, -1, 2}, {1, -1, 2}, {1, 1, 2}, {-1, 1, 2}, {0, 0, -1});
  s.camera = from_behind ? test::camera_at({0, 0, 4}, {0, 0, 0}, 30.0) : test::camera_at({0, 0, 0}, {0, 0, 1}, 30.0);
  return s;
}

TEST(PathTracer, EmitterSeenFromTheFrontShowsLe) {
  // A black emitter seen directly has radiance L_e at every pixel, whatever the sample count.
  scene::Scene s = emitter_scene(false);
  solver::InputGeometry g = test::geometry_of(s);
  scene::Statistics stats;
  RenderOutput out = render_scene(s, test::small_settings(GatherMethod::path, 8, 4), g, stats);
  for (const glm::vec3& p : out.image.pixels) {
    EXPECT_NEAR(p.x, 1.0f, 1e-6f);
    EXPECT_NEAR(p.y, 2.0f, 2e-6f);
    EXPECT_NEAR(p.z, 0.5f, 1e-6f);
  }
}

TEST(PathTracer, EmitterSeenFromBehindIsBlack) {
  // Emission is front-only and a single-sided surface seen from behind reflects nothing.
  scene::Scene s = emitter_scene(true);
  solver::InputGeometry g = test::geometry_of(s);
  scene::Statistics stats;
  RenderOutput out = render_scene(s, test::small_settings(GatherMethod::path, 8, 4), g, stats);
  for (const glm::vec3& p : out.image.pixels) EXPECT_EQ(p, glm::vec3(0.0f));
}

// A large diffuse plane y = 0 (front +y, rho 0.6) and a black 2 x 2 emitter at |y| = 1 facing it. `below` puts the
// emitter and the camera on the plane's back side.
scene::Scene plane_scene(bool below, bool double_sided) {
  scene::Scene s;
  float side = below ? -1.0f : 1.0f;
  std::uint32_t plane = test::add_material(s, glm::vec3(0.6f), glm::vec3(0.0f));
  std::uint32_t light = test::add_material(s, glm::vec3(0.0f), glm::vec3(1.0f));
  test::add_quad(s, plane, {-5, 0, -5}, {5, 0, -5}, {5, 0, 5}, {-5, 0, 5}, {0, 1, 0}, double_sided);
  test::add_quad(s, light, {-1, side, -1}, {1, side, -1}, {1, side, 1}, {-1, side, 1}, {0, -side, 0});
  s.camera = test::camera_at({0, 0.5f * side, 0}, {0, 0, 0}, 60.0);
  s.camera->up = {0, 0, 1};
  return s;
}

// rho * L_e * F(p -> emitter) at the plane point seen through each pixel centre.
void expect_plane_matches_form_factor(bool below, bool double_sided) {
  scene::Scene s = plane_scene(below, double_sided);
  solver::InputGeometry g = test::geometry_of(s);
  scene::Settings settings = test::small_settings(GatherMethod::path, 4, 8192);
  settings.gather.path_depth = 4;
  scene::Statistics stats;
  RenderOutput out = render_scene(s, settings, g, stats);
  Camera camera(*s.camera, 4, 4);
  glm::vec3 n(0.0f, below ? -1.0f : 1.0f, 0.0f);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x) {
      Ray ray = camera.ray({x + 0.5f, y + 0.5f});
      glm::vec3 p = ray.origin - ray.origin.y / ray.direction.y * ray.direction;
      float F = 0.0f;
      for (const solver::InputTriangle& t : g.triangles)  // the emitter's two triangles
        if (t.Be.x > 0.0f) F += solver::point_to_triangle_form_factor(p, n, t.p[0], t.p[1], t.p[2]);
      ASSERT_GT(F, 0.3f);
      EXPECT_NEAR(out.image.at(x, y).x, 0.6f * F, 0.03f * 0.6f * F) << x << "," << y;
    }
}

TEST(PathTracer, PlaneUnderEmitterMatchesAnalyticIrradiance) {
  // Radiance of a diffuse plane lit by an area light equals rho / pi * irradiance = rho * L_e * F.
  expect_plane_matches_form_factor(false, false);
}

TEST(PathTracer, DoubleSidedPlaneReflectsOnItsBack) {
  // A double-sided surface lit and seen from its back side reflects like its front.
  expect_plane_matches_form_factor(true, true);
}

TEST(PathTracer, SingleSidedPlaneIsBlackFromBehind) {
  // A single-sided surface lit and seen from behind reflects nothing.
  scene::Scene s = plane_scene(true, false);
  solver::InputGeometry g = test::geometry_of(s);
  scene::Statistics stats;
  RenderOutput out = render_scene(s, test::small_settings(GatherMethod::path, 8, 16), g, stats);
  for (const glm::vec3& p : out.image.pixels) EXPECT_EQ(p, glm::vec3(0.0f));
}

TEST(PathTracer, StratifiedFirstVertexLowersTheError) {
  // Sobol' numbers at the first vertex give a smaller direct-light error than independent ones, same sample count.
  scene::Scene s = plane_scene(false, false);
  solver::InputGeometry g = test::geometry_of(s);
  PathTracer tracer(g, 1);
  Camera camera(*s.camera, 4, 4);
  double error[2] = {0.0, 0.0};
  for (int pixel = 0; pixel < 16; ++pixel) {
    Ray ray = camera.ray({pixel % 4 + 0.5f, pixel / 4 + 0.5f});
    glm::vec3 p = ray.origin - ray.origin.y / ray.direction.y * ray.direction;
    float F = 0.0f;
    for (int t = 2; t < 4; ++t)
      F += solver::point_to_triangle_form_factor(p, {0, 1, 0}, g.triangles[t].p[0], g.triangles[t].p[1],
                                                 g.triangles[t].p[2]);
    for (int stratified = 0; stratified < 2; ++stratified) {
      double sum = 0.0;
      for (std::uint32_t k = 0; k < 256; ++k) {
        SampleRng rng(1, static_cast<std::uint64_t>(pixel), k);
        FirstVertexSample first{scrambled_sobol_2d(k, 10 + pixel), scrambled_sobol_2d(k, 90 + pixel)};
        sum += tracer.radiance(ray, rng, stratified ? &first : nullptr).x;
      }
      double e = sum / 256.0 - 0.6 * F;
      error[stratified] += e * e;
    }
  }
  EXPECT_LT(error[1], 0.25 * error[0]);
}

TEST(PathTracer, SameImageWithOneAndTwoThreads) {
  // Each pixel depends only on its index and the seed: 1 and 2 threads give bit-identical images.
  scene::Scene s = plane_scene(false, false);
  solver::InputGeometry g = test::geometry_of(s);
  scene::Settings settings = test::small_settings(GatherMethod::path, 20, 8);
  settings.gather.antialias = 2;
  RenderOutput one, two;
  scene::Statistics stats;
  tbb::task_arena(1).execute([&] { one = render_scene(s, settings, g, stats); });
  tbb::task_arena(2).execute([&] { two = render_scene(s, settings, g, stats); });
  EXPECT_TRUE(test::bit_identical(one.image, two.image));
  settings.seed = 2;
  RenderOutput other = render_scene(s, settings, g, stats);
  EXPECT_FALSE(test::bit_identical(one.image, other.image));
}

}  // namespace
}  // namespace thrifty::gather
