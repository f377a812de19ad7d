// The parallel steps of the solver (solver/ordered.h, split_surfaces, the cluster push and push-pull over
// subtrees, the link sort) give bit-identical solutions with 1, 2 and 3 threads, on a scene large enough that
// every one of them splits its work: clusters of more than 256 triangles, passes of more than 8192 links.
#include <gtest/gtest.h>

#include <cstring>
#include <memory>
#include <numeric>

#include <tbb/global_control.h>
#include <tbb/task_arena.h>

#include "solver/hierarchy.h"
#include "solver/ordered.h"
#include "test_scenes.h"

namespace thrifty::solver {
namespace {

using namespace testing;

// A room with a 6 x 6 grid of boxes (446 input triangles) and one ceiling light.
scene::Scene grid_room() {
  scene::Scene s;
  std::uint32_t white = add_material(s, glm::vec3(0.6f));
  std::uint32_t red = add_material(s, glm::vec3(0.7f, 0.2f, 0.2f));
  std::uint32_t lamp = add_material(s, glm::vec3(0.0f), glm::vec3(4.0f));
  add_box(add_mesh(s, white), glm::vec3(0), glm::vec3(6, 3, 6), true);
  scene::Mesh& boxes = add_mesh(s, red);
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      add_box(boxes, glm::vec3(0.4f + 0.8f * i, 0, 0.4f + 0.8f * j),
              glm::vec3(0.8f + 0.8f * i, 0.3f + 0.1f * ((i + j) % 4), 0.8f + 0.8f * j), false);
  add_quad(add_mesh(s, lamp), {2.5f, 2.99f, 2.5f}, {1, 0, 0}, {0, 0, 1}, glm::vec3(0, -1, 0));
  return s;
}

Solution solve_with_threads(const InputGeometry& g, int threads) {
  scene::RadiositySettings settings;
  settings.min_area = 0.05;
  settings.shadow_rays = 4;
  settings.iterations = 2;
  // Above the machine's own core count too: the limit on TBB's workers follows the largest allowed parallelism.
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));
  tbb::task_arena arena(threads);
  Solution sol;
  arena.execute([&] { sol = solve_quietly(g, settings, nullptr, 7); });
  return sol;
}

template <class T>
bool same_bits(const T& a, const T& b) {
  return std::memcmp(&a, &b, sizeof(T)) == 0;
}

void expect_identical(const Solution& a, const Solution& b) {
  ASSERT_EQ(a.nodes.size(), b.nodes.size());
  ASSERT_EQ(a.links.size(), b.links.size());
  for (std::size_t i = 0; i < a.nodes.size(); ++i) {
    ASSERT_TRUE(same_bits(a.nodes[i].B, b.nodes[i].B)) << "node " << i;
    ASSERT_TRUE(same_bits(a.nodes[i].H, b.nodes[i].H)) << "node " << i;
    ASSERT_EQ(a.nodes[i].first_child, b.nodes[i].first_child) << "node " << i;
    ASSERT_TRUE(same_bits(a.nodes[i].corner, b.nodes[i].corner)) << "node " << i;
  }
  for (std::size_t i = 0; i < a.links.size(); ++i) {
    ASSERT_EQ(a.links[i].receiver, b.links[i].receiver) << "link " << i;
    ASSERT_EQ(a.links[i].sender, b.links[i].sender) << "link " << i;
    ASSERT_TRUE(same_bits(a.links[i].F, b.links[i].F)) << "link " << i;
    ASSERT_TRUE(same_bits(a.links[i].V, b.links[i].V)) << "link " << i;
    ASSERT_TRUE(same_bits(a.links[i].blocker, b.links[i].blocker)) << "link " << i;
  }
  EXPECT_EQ(a.link_offsets, b.link_offsets);
  EXPECT_EQ(a.leaf_mesh.positions, b.leaf_mesh.positions);
  EXPECT_EQ(a.leaf_mesh.indices, b.leaf_mesh.indices);
  ASSERT_EQ(a.leaf_mesh.vertex_B.size(), b.leaf_mesh.vertex_B.size());
  EXPECT_EQ(std::memcmp(a.leaf_mesh.vertex_B.data(), b.leaf_mesh.vertex_B.data(),
                        a.leaf_mesh.vertex_B.size() * sizeof(glm::vec3)),
            0);
}

TEST(ParallelDeterminism, OneTwoAndThreeThreadsAgreeBitForBit) {
  InputGeometry g = geometry_of(grid_room());
  ASSERT_GT(g.triangles.size(), 256u);  // the root holds more than 256 triangles: its subtrees run as tasks
  Solution one = solve_with_threads(g, 1);
  EXPECT_GT(one.links.size(), 3 * kOrderedChunk);  // passes span several chunks
  expect_identical(one, solve_with_threads(g, 2));
  expect_identical(one, solve_with_threads(g, 3));
}

TEST(ParallelDeterminism, OrderedStepsMatchTheirSerialLoops) {
  const std::size_t n = 5 * kOrderedChunk + 17;
  std::vector<int> values(n);
  std::iota(values.begin(), values.end(), 0);
  auto keep = [&](std::size_t i) { return (i * 2654435761u) % 7 < 3; };
  std::vector<int> serial_kept;
  std::vector<std::size_t> serial_offsets(1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    if (keep(i)) serial_kept.push_back(values[i]);
    serial_offsets.push_back(serial_offsets.back() + i % 5);
  }
  for (int threads : {1, 2, 3}) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));
    tbb::task_arena arena(threads);
    arena.execute([&] {
      EXPECT_EQ(ordered_compact(values, keep), serial_kept);
      EXPECT_EQ(ordered_offsets(n, [](std::size_t i) -> std::size_t { return i % 5; }), serial_offsets);
      std::vector<std::vector<int>> parts = {{1, 2}, {}, {3}, std::vector<int>(kOrderedChunk + 1, 4)};
      std::vector<int> joined = ordered_concat(parts);
      EXPECT_EQ(joined.size(), kOrderedChunk + 4);
      EXPECT_EQ(joined[2], 3);
      EXPECT_EQ(joined.back(), 4);
    });
  }
}

TEST(ParallelDeterminism, SplitSurfacesNumbersChildrenAsTheSerialLoop) {
  // Repeated and cluster targets among surface ones: only the first request of a surface leaf splits it.
  InputGeometry g = geometry_of(grid_room());
  scene::RadiositySettings settings;
  Solution serial_sol, parallel_sol;
  SolverState serial{g, settings, 1, serial_sol, {}, {}, 0.0, {}};
  SolverState parallel{g, settings, 1, parallel_sol, {}, {}, 0.0, {}};
  build_hierarchy(serial);
  build_hierarchy(parallel);
  std::vector<NodeId> targets;
  for (std::size_t k = 0; k < 3 * kOrderedChunk; ++k)
    targets.push_back(static_cast<NodeId>((k * 7919u) % serial_sol.nodes.size()));
  targets.push_back(kNoNode);
  for (NodeId t : targets) split_surface(serial, t);
  tbb::task_arena arena(2);
  arena.execute([&] { split_surfaces(parallel, targets); });
  ASSERT_EQ(serial_sol.nodes.size(), parallel_sol.nodes.size());
  for (std::size_t i = 0; i < serial_sol.nodes.size(); ++i) {
    ASSERT_EQ(serial_sol.nodes[i].first_child, parallel_sol.nodes[i].first_child) << "node " << i;
    ASSERT_EQ(serial_sol.nodes[i].parent, parallel_sol.nodes[i].parent) << "node " << i;
    ASSERT_TRUE(same_bits(serial_sol.nodes[i].corner, parallel_sol.nodes[i].corner)) << "node " << i;
    ASSERT_EQ(serial.extra[i].level, parallel.extra[i].level) << "node " << i;
  }
}

TEST(ParallelDeterminism, HierarchyOfManyTrianglesIsTheSameOnEveryThreadCount) {
  // 12,000 triangles: the cluster tree's large ranges sort and build as parallel tasks.
  scene::Scene s;
  std::uint32_t grey = add_material(s, glm::vec3(0.5f)), lamp = add_material(s, glm::vec3(0.0f), glm::vec3(2.0f));
  scene::Mesh& m = add_mesh(s, grey);
  for (int i = 0; i < 60; ++i)
    for (int j = 0; j < 50; ++j)
      add_box(m, glm::vec3(0.3f * i, 0.05f * ((i * 7 + j) % 5), 0.3f * j),
              glm::vec3(0.3f * i + 0.2f, 0.3f, 0.3f * j + 0.2f), false);
  add_quad(add_mesh(s, lamp), {5, 4, 5}, {1, 0, 0}, {0, 0, 1}, glm::vec3(0, -1, 0));
  InputGeometry g = geometry_of(s);
  ASSERT_GT(g.triangles.size(), 4 * 4096u);
  scene::RadiositySettings settings;
  auto build = [&](int threads) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));
    tbb::task_arena arena(threads);
    auto sol = std::make_unique<Solution>();
    auto state = std::make_unique<SolverState>(SolverState{g, settings, 1, *sol, {}, {}, 0.0, {}});
    arena.execute([&] { build_hierarchy(*state); });
    return std::make_pair(std::move(sol), std::move(state));
  };
  auto [one, one_state] = build(1);
  for (int threads : {2, 3}) {
    auto [other, other_state] = build(threads);
    EXPECT_EQ(one->cluster_members, other->cluster_members);
    EXPECT_EQ(one->triangle_root, other->triangle_root);
    ASSERT_EQ(one->nodes.size(), other->nodes.size());
    for (std::size_t i = 0; i < one->nodes.size(); ++i) {
      ASSERT_EQ(one->nodes[i].first_child, other->nodes[i].first_child) << "node " << i;
      ASSERT_EQ(one->nodes[i].parent, other->nodes[i].parent) << "node " << i;
      ASSERT_TRUE(same_bits(one->nodes[i].centroid, other->nodes[i].centroid)) << "node " << i;
      ASSERT_TRUE(same_bits(one_state->extra[i].cone_axis, other_state->extra[i].cone_axis)) << "node " << i;
    }
    EXPECT_EQ(one_state->member_cdf, other_state->member_cdf);
  }
  // Every node but the root has a parent that names it among its children.
  for (NodeId i = 1; i < one->nodes.size(); ++i) {
    const Node& p = one->nodes[one->nodes[i].parent];
    EXPECT_TRUE(i >= p.first_child && i < p.first_child + p.child_count) << "node " << i;
  }
}

}  // namespace
}  // namespace thrifty::solver
