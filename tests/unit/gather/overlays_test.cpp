#include <cstdlib>

#include <gtest/gtest.h>

#include "gather/render.h"
#include "gather/screen/camera.h"
#include "gather/screen/leaf_mesh_view.h"
#include "gather/screen/overlays.h"
#include "test_scenes.h"

namespace thrifty::gather {
namespace {

// Appends the square [-h, h]^2 at depth z facing -z, split along its main (or anti) diagonal, with B = 1.
void add_square(solver::Solution& s, float h, float z, bool anti_diagonal) {
  solver::LeafMesh& mesh = s.leaf_mesh;
  auto base = static_cast<std::uint32_t>(mesh.positions.size());
  for (glm::vec3 p : {glm::vec3(-h, -h, z), glm::vec3(-h, h, z), glm::vec3(h, h, z), glm::vec3(h, -h, z)}) {
    mesh.positions.push_back(p);
    mesh.vertex_B.push_back(glm::vec3(1.0f));
  }
  std::uint32_t order[2][6] = {{0, 1, 2, 0, 2, 3}, {1, 2, 3, 1, 3, 0}};
  for (std::uint32_t k : order[anti_diagonal]) mesh.indices.push_back(base + k);
  for (int t = 0; t < 2; ++t) {
    s.nodes.push_back(solver::Node{});
    mesh.element.push_back(static_cast<solver::NodeId>(s.nodes.size() - 1));
  }
}

constexpr int kSize = 32;

Image wireframe(const solver::Solution& solution) {
  LeafMeshView view(solution);
  Camera camera(test::camera_at({0, 0, 0}, {0, 0, 1}, 40.0), kSize, kSize);
  Image base(kSize, kSize, glm::vec3(0.3f));
  return draw_leaf_mesh(base, view, camera, leaf_depth_buffer(view, camera, kSize, kSize));
}

bool drawn(const Image& image, int x, int y) { return image.at(x, y) != glm::vec3(0.3f); }

TEST(Overlays, VisibleDiagonalIsDrawnHiddenEdgesAreNot) {
  // The front square's diagonal shows as a line in every column; the edges of a square behind it stay hidden.
  solver::Solution solution;
  add_square(solution, 1.0f, 2.0f, false);  // fills the view; its diagonal runs bottom-left to top-right
  add_square(solution, 1.0f, 4.0f, true);   // behind it; its left edge would project to column ~5
  Image image = wireframe(solution);
  for (int x = 0; x < kSize; ++x) {
    bool on_line = false;
    for (int y = 0; y < kSize; ++y) on_line |= drawn(image, x, y) && std::abs(x + y - (kSize - 1)) <= 1;
    EXPECT_TRUE(on_line) << "column " << x;
  }
  for (int y = 10; y <= 20; ++y) EXPECT_FALSE(drawn(image, 5, y)) << "row " << y;
}

TEST(Overlays, UnhiddenEdgesAreDrawn) {
  // Alone, the far square's left edge is drawn at column ~5.
  solver::Solution solution;
  add_square(solution, 1.0f, 4.0f, true);
  Image image = wireframe(solution);
  for (int y = 12; y <= 19; ++y) EXPECT_TRUE(drawn(image, 4, y) || drawn(image, 5, y)) << "row " << y;
}

TEST(Overlays, SampleCountsAreShareOfN) {
  // The count image holds visibility (red) and form-factor (green) samples per shading point over N.
  std::vector<SampleCounts> counts = {{400.0, 100.0}, {0.0, 800.0}};
  Image image = sample_count_image(counts, 2, 1, 2, 100);
  EXPECT_FLOAT_EQ(image.at(0, 0).x, 2.0f);
  EXPECT_FLOAT_EQ(image.at(0, 0).y, 0.5f);
  EXPECT_FLOAT_EQ(image.at(1, 0).y, 4.0f);
}

TEST(Overlays, RenderAddsTheMeshImageWhenAsked) {
  // want_mesh gives a wireframe image of the render's size beside the radiosity image.
  scene::Scene s;
  s.camera = test::camera_at({0, 0, 0}, {0, 0, 1}, 40.0);
  solver::InputGeometry g = test::geometry_of(s);
  solver::Solution solution;
  add_square(solution, 1.0f, 2.0f, false);
  scene::Statistics stats;
  RenderRequest request{&s, test::small_settings(scene::GatherMethod::radiosity, 16), &g, &solution, true};
  RenderOutput out = render(request, stats, scene::silent_progress());
  ASSERT_TRUE(out.mesh.has_value());
  EXPECT_EQ(out.mesh->width, 16);
  EXPECT_NE(out.mesh->at(0, 15), out.image.at(0, 15));  // on the diagonal
  EXPECT_EQ(out.mesh->at(0, 0), out.image.at(0, 0));    // off it
}

}  // namespace
}  // namespace thrifty::gather
