// Textures in the gathers (docs/rendering.md, "Textures"): the solution reflects the mean, thrifty, brute and path
// reflect rho(x). In a closed box whose walls all emit L_e and reflect rho on average, the mean-rho solution has
// the same irradiance E = pi L_e / (1 - rho) everywhere, so a gathered point shows exactly
// L_e + rho(x) L_e / (1 - rho): each checker cell its own reflectance.
#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <cmath>
#include <optional>

#include "gather/render.h"
#include "gather/screen/camera.h"
#include "solver/solution.h"
#include "test_scenes.h"

namespace thrifty::gather {
namespace {

constexpr float kRhoA = 0.3f, kRhoB = 0.7f, kMean = 0.5f, kLe = 1.0f;

struct TexturedFurnace {
  scene::Scene scene;
  solver::InputGeometry geometry;
  solver::Solution solution;
};

// The box [-1, 1]^3, every wall checkered in cells of 0.5 (diffuse 1: the reflectances are the colours).
TexturedFurnace make_textured_furnace() {
  scene::Scene s;
  test::add_closed_box(s, test::add_material(s, glm::vec3(kMean), glm::vec3(kLe)));
  scene::Texture checker;
  checker.pattern = scene::Pattern::checker;
  checker.colours = {glm::vec3(kRhoA), glm::vec3(kRhoB)};
  checker.diffuse = 1.0f;
  checker.pattern_from_world = glm::mat4(2.0f);  // cells of 0.5
  checker.pattern_from_world[3][3] = 1.0f;
  s.textures.push_back(checker);
  for (scene::Mesh& m : s.meshes) m.texture = 0;
  s.camera = test::camera_at({0.2f, 0.1f, -0.3f}, {-0.4f, -0.5f, 1.0f}, 100.0);
  solver::InputGeometry g = test::geometry_of(s);
  solver::Solution solution = test::solve_fine(g);
  return TexturedFurnace{std::move(s), std::move(g), std::move(solution)};
}

const TexturedFurnace& furnace() {
  static const TexturedFurnace f = make_textured_furnace();
  return f;
}

// Where the pixel centre's ray meets the box from inside, and whether the point is clear of cell boundaries.
std::optional<glm::vec3> clear_hit(const Camera& camera, int x, int y) {
  const Ray ray = camera.ray({x + 0.5f, y + 0.5f});
  float t = 1e30f;
  for (int a = 0; a < 3; ++a)
    if (ray.direction[a] != 0.0f) t = std::min(t, ((ray.direction[a] > 0 ? 1.0f : -1.0f) - ray.origin[a]) / ray.direction[a]);
  const glm::vec3 p = ray.origin + t * ray.direction;
  for (int a = 0; a < 3; ++a) {
    const float cell = p[a] * 2.0f;
    if (std::abs(p[a]) < 0.999f && std::abs(cell - std::round(cell)) < 0.06f) return std::nullopt;
  }
  return p;
}

RenderOutput render_furnace(scene::GatherMethod method, int threads = 0, int path_samples = 16) {
  const TexturedFurnace& f = furnace();
  RenderRequest request{&f.scene, test::small_settings(method, 24, path_samples), &f.geometry, &f.solution};
  scene::Statistics stats;
  RenderOutput out;
  if (threads > 0)
    tbb::task_arena(threads).execute([&] { out = render(request, stats, scene::silent_progress()); });
  else
    out = render(request, stats, scene::silent_progress());
  EXPECT_TRUE(out.error.empty()) << out.error;
  return out;
}

void expect_cells(scene::GatherMethod method) {
  RenderOutput out = render_furnace(method);
  const TexturedFurnace& f = furnace();
  const Camera camera(*f.scene.camera, out.image.width, out.image.height);
  int seen[2] = {0, 0};
  for (int y = 0; y < out.image.height; ++y)
    for (int x = 0; x < out.image.width; ++x) {
      std::optional<glm::vec3> p = clear_hit(camera, x, y);
      if (!p) continue;
      const float rho = scene::texture_reflectance(f.scene.textures[0], *p).x;
      const float expected = kLe + rho * kLe / (1.0f - kMean);  // 1.6 or 2.4
      ++seen[rho > kMean];
      for (int c = 0; c < 3; ++c) ASSERT_NEAR(out.image.at(x, y)[c], expected, 0.02f * expected) << x << ", " << y;
    }
  EXPECT_GT(seen[0], 20);
  EXPECT_GT(seen[1], 20);
}

TEST(TextureRender, BruteShowsEachCellsReflectance) { expect_cells(scene::GatherMethod::brute); }

TEST(TextureRender, ThriftyShowsEachCellsReflectance) { expect_cells(scene::GatherMethod::thrifty); }

TEST(TextureRender, RadiosityKeepsTheMean) {
  RenderOutput out = render_furnace(scene::GatherMethod::radiosity);
  const float expected = kLe / (1.0f - kMean);
  for (const glm::vec3& p : out.image.pixels) ASSERT_NEAR(p.x, expected, 0.01f * expected);
}

TEST(TextureRender, SameImageWithOneAndTwoThreads) {
  for (scene::GatherMethod method : {scene::GatherMethod::thrifty, scene::GatherMethod::path}) {
    RenderOutput one = render_furnace(method, 1), two = render_furnace(method, 2);
    EXPECT_TRUE(test::bit_identical(one.image, two.image));
  }
}

// The path tracer reflects rho(x) too: its mean pixel agrees with brute's within a few per cent (the solution's
// mean-colour bleeding is the approximation), and its cells differ as brute's do.
TEST(TextureRender, PathAgreesWithBrute) {
  RenderOutput brute = render_furnace(scene::GatherMethod::brute);
  RenderOutput path = render_furnace(scene::GatherMethod::path, 0, 256);
  const TexturedFurnace& f = furnace();
  const Camera camera(*f.scene.camera, brute.image.width, brute.image.height);
  double sum_brute = 0, sum_path = 0, dark = 0, light = 0;
  int n_dark = 0, n_light = 0;
  for (int y = 0; y < brute.image.height; ++y)
    for (int x = 0; x < brute.image.width; ++x) {
      sum_brute += brute.image.at(x, y).x;
      sum_path += path.image.at(x, y).x;
      std::optional<glm::vec3> p = clear_hit(camera, x, y);
      if (!p) continue;
      const bool is_light = scene::texture_reflectance(f.scene.textures[0], *p).x > kMean;
      (is_light ? light : dark) += path.image.at(x, y).x;
      ++(is_light ? n_light : n_dark);
    }
  EXPECT_NEAR(sum_path / sum_brute, 1.0, 0.03);
  ASSERT_GT(n_dark, 0);
  ASSERT_GT(n_light, 0);
  EXPECT_NEAR(dark / n_dark, kLe + kRhoA * kLe / (1.0f - kMean), 0.05);
  EXPECT_NEAR(light / n_light, kLe + kRhoB * kLe / (1.0f - kMean), 0.05);
}

// An image_map in the gathers: the furnace with its walls showing a 2 x 2 image of reflectances 0.3 and 0.7
// (mean 0.5), planar, one image per 0.5 x 0.5 square of x and y; brute and thrifty show each texel's reflectance.
TEST(TextureRender, ImageMapShowsEachTexel) {
  TexturedFurnace f = make_textured_furnace();
  auto image = std::make_shared<scene::TextureImage>();
  image->width = image->height = 2;
  image->texels = {glm::vec3(kRhoA), glm::vec3(kRhoB), glm::vec3(kRhoB), glm::vec3(kRhoA)};
  image->mean = glm::vec3(kMean);
  scene::Texture& t = f.scene.textures[0];
  t.pattern = scene::Pattern::image;
  t.image = image;
  t.pattern_from_world = glm::mat4(2.0f);  // texels of 0.25 in x and y
  t.pattern_from_world[3][3] = 1.0f;
  for (scene::GatherMethod method : {scene::GatherMethod::brute, scene::GatherMethod::thrifty}) {
    RenderRequest request{&f.scene, test::small_settings(method, 24, 16), &f.geometry, &f.solution};
    scene::Statistics stats;
    RenderOutput out = render(request, stats, scene::silent_progress());
    ASSERT_TRUE(out.error.empty()) << out.error;
    const Camera camera(*f.scene.camera, out.image.width, out.image.height);
    int seen[2] = {0, 0};
    for (int y = 0; y < out.image.height; ++y)
      for (int x = 0; x < out.image.width; ++x) {
        std::optional<glm::vec3> p = clear_hit(camera, x, y);  // clear of the 0.5 grid, hence of texel edges in z
        if (!p) continue;
        // Texel edges in x and y at multiples of 0.25: skip the points near them too.
        bool near_edge = false;
        for (int a = 0; a < 2; ++a) {
          const float cell = (*p)[a] * 4.0f;
          near_edge = near_edge || std::abs(cell - std::round(cell)) < 0.12f;
        }
        if (near_edge) continue;
        const float rho = scene::texture_reflectance(t, *p).x;
        EXPECT_TRUE(std::abs(rho - kRhoA) < 1e-4f || std::abs(rho - kRhoB) < 1e-4f) << rho;
        const float expected = kLe + rho * kLe / (1.0f - kMean);
        ++seen[rho > kMean];
        for (int c = 0; c < 3; ++c) ASSERT_NEAR(out.image.at(x, y)[c], expected, 0.02f * expected) << x << ", " << y;
      }
    EXPECT_GT(seen[0], 10);
    EXPECT_GT(seen[1], 10);
  }
}

}  // namespace
}  // namespace thrifty::gather
