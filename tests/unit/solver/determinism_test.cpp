// The same scene and seed give bit-identical solutions with one and with two threads.
#include <gtest/gtest.h>

#include <cstring>

#include <tbb/task_arena.h>

#include "test_scenes.h"

namespace thrifty::solver {
namespace {

using namespace testing;

scene::Scene cluttered_room() {
  scene::Scene s;
  std::uint32_t white = add_material(s, glm::vec3(0.6f));
  std::uint32_t red = add_material(s, glm::vec3(0.7f, 0.2f, 0.2f));
  std::uint32_t lamp = add_material(s, glm::vec3(0.0f), glm::vec3(4.0f));
  add_box(add_mesh(s, white), glm::vec3(0), glm::vec3(4, 3, 4), true);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      add_box(add_mesh(s, red), glm::vec3(0.5f + 1.2f * i, 0, 0.5f + 1.2f * j),
              glm::vec3(1.0f + 1.2f * i, 0.4f + 0.2f * j, 1.0f + 1.2f * j), false);
  add_quad(add_mesh(s, lamp), {1.5f, 2.99f, 1.5f}, {1, 0, 0}, {0, 0, 1}, glm::vec3(0, -1, 0));
  return s;
}

Solution solve_with_threads(const InputGeometry& g, int threads) {
  scene::RadiositySettings settings;
  settings.min_area = 0.01;
  settings.shadow_rays = 8;
  tbb::task_arena arena(threads);
  Solution sol;
  arena.execute([&] { sol = solve_quietly(g, settings, nullptr, 42); });
  return sol;
}

TEST(Determinism, OneAndTwoThreadsAgreeBitForBit) {
  // Per-link hashed seeds and fixed summation orders: the thread count changes nothing.
  InputGeometry g = geometry_of(cluttered_room());
  Solution a = solve_with_threads(g, 1), b = solve_with_threads(g, 2);
  ASSERT_EQ(a.nodes.size(), b.nodes.size());
  ASSERT_EQ(a.links.size(), b.links.size());
  EXPECT_GT(a.links.size(), 100u);
  for (std::size_t i = 0; i < a.nodes.size(); ++i) {
    ASSERT_EQ(std::memcmp(&a.nodes[i].B, &b.nodes[i].B, sizeof(glm::vec3)), 0) << "node " << i;
    ASSERT_EQ(a.nodes[i].first_child, b.nodes[i].first_child);
  }
  for (std::size_t i = 0; i < a.links.size(); ++i) {
    ASSERT_EQ(a.links[i].receiver, b.links[i].receiver);
    ASSERT_EQ(a.links[i].sender, b.links[i].sender);
    ASSERT_EQ(std::memcmp(&a.links[i].F, &b.links[i].F, sizeof(float)), 0);
    ASSERT_EQ(std::memcmp(&a.links[i].V, &b.links[i].V, sizeof(float)), 0);
  }
  EXPECT_EQ(a.leaf_mesh.positions, b.leaf_mesh.positions);
}

}  // namespace
}  // namespace thrifty::solver
