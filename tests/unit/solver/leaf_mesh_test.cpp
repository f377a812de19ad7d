// The leaf mesh is conforming: no T-vertices, every inner edge shared by exactly two triangles, same winding.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

#include <glm/geometric.hpp>

#include "test_scenes.h"

namespace thrifty::solver {
namespace {

using namespace testing;

struct Lit {
  InputGeometry geometry;
  Solution solution;
};

// A flat 4 x 4 floor (two triangles, one mesh) under a small, low light: the quadtrees refine unevenly.
Lit lit_floor() {
  scene::Scene s;
  std::uint32_t white = add_material(s, glm::vec3(0.6f));
  std::uint32_t lamp = add_material(s, glm::vec3(0.0f), glm::vec3(10.0f));
  add_quad(add_mesh(s, white), {0, 0, 0}, {4, 0, 0}, {0, 0, 4}, glm::vec3(0, 1, 0));
  add_quad(add_mesh(s, lamp), {0.8f, 0.25f, 0.8f}, {0.3f, 0, 0}, {0, 0, 0.3f}, glm::vec3(0, -1, 0));
  Lit lit{geometry_of(s), {}};
  scene::RadiositySettings settings;
  settings.min_area = 0.001;
  settings.error = 2e-5;
  lit.solution = solve_quietly(lit.geometry, settings);
  return lit;
}

TEST(LeafMesh, FloorMeshIsConformingWithoutTVertices) {
  // Every floor edge is used by two triangles unless it lies on the floor's border, and no vertex sits inside
  // another triangle's edge.
  Lit lit = lit_floor();
  const LeafMesh& m = lit.solution.leaf_mesh;
  ASSERT_EQ(m.indices.size(), 3 * m.triangle_count());
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> edges;
  std::set<std::uint32_t> floor_vertices;
  std::set<int> levels;
  double area = 0;
  for (std::size_t t = 0; t < m.triangle_count(); ++t) {
    const Node& leaf = lit.solution.nodes[m.element[t]];
    if (lit.geometry.triangles[leaf.input_triangle].mesh != 0) continue;
    levels.insert(static_cast<int>(std::lround(std::log2(8.0 / leaf.area) / 2)));
    glm::vec3 p[3];
    for (int k = 0; k < 3; ++k) {
      std::uint32_t a = m.indices[3 * t + k], b = m.indices[3 * t + (k + 1) % 3];
      ++edges[{std::min(a, b), std::max(a, b)}];
      floor_vertices.insert(a);
      p[k] = m.positions[a];
    }
    glm::vec3 n = glm::cross(p[1] - p[0], p[2] - p[0]);
    EXPECT_GT(glm::dot(n, leaf.normal), 0.0f) << "winding of triangle " << t;
    area += 0.5 * glm::length(n);
  }
  EXPECT_NEAR(area, 16.0, 1e-3);
  EXPECT_GE(levels.size(), 3u) << "the test needs leaves of several sizes";
  for (const auto& [e, count] : edges) {
    glm::vec3 a = m.positions[e.first], b = m.positions[e.second];
    bool border = (a.x == 0 && b.x == 0) || (a.x == 4 && b.x == 4) || (a.z == 0 && b.z == 0) || (a.z == 4 && b.z == 4);
    EXPECT_EQ(count, border ? 1 : 2) << "edge " << e.first << "-" << e.second;
    for (std::uint32_t v : floor_vertices) {
      if (v == e.first || v == e.second) continue;
      glm::vec3 d = b - a, q = m.positions[v] - a;
      float t = glm::dot(q, d) / glm::dot(d, d);
      bool inside = t > 1e-4f && t < 1 - 1e-4f && glm::length(q - t * d) < 1e-5f;
      ASSERT_FALSE(inside) << "T-vertex " << v << " on edge " << e.first << "-" << e.second;
    }
  }
}

TEST(LeafMesh, SliverWithCornersOneUlpApartIsNotBalancedWithoutEnd) {
  // A CSG sliver: two corners one float step apart. The quarter points of its short edge round onto the edge's
  // own ends, which must not count as a finer neighbour's vertices, or balancing splits it to the deepest level.
  scene::Scene s;
  std::uint32_t white = add_material(s, glm::vec3(0.6f));
  std::uint32_t lamp = add_material(s, glm::vec3(0.0f), glm::vec3(10.0f));
  scene::Mesh& floor = add_mesh(s, white);
  add_quad(floor, {0, 0, 0}, {4, 0, 0}, {0, 0, 4}, glm::vec3(0, 1, 0));
  const auto base = static_cast<std::uint32_t>(floor.positions.size());
  floor.positions.insert(floor.positions.end(),
                         {glm::vec3(5, 0, 1), glm::vec3(6, 0, 3), glm::vec3(std::nextafter(5.0f, 6.0f), 0, 1)});
  floor.indices.insert(floor.indices.end(), {base, base + 1, base + 2});
  add_quad(add_mesh(s, lamp), {0.8f, 0.25f, 0.8f}, {0.3f, 0, 0}, {0, 0, 0.3f}, glm::vec3(0, -1, 0));
  const InputGeometry geometry = geometry_of(s);
  ASSERT_EQ(geometry.triangles.size(), 5u) << "the sliver must reach the solver";
  scene::RadiositySettings settings;
  settings.min_area = 0.001;
  const Solution solution = solve_quietly(geometry, settings);
  EXPECT_LT(solution.leaf_mesh.triangle_count(), 5000u);
}

TEST(LeafMesh, LeafContainingFindsTheLeafThatHoldsAPoint) {
  // solver::leaf_containing walks the midpoint splits by barycentric coordinates; the leaf it names must hold the
  // point, for points all over every refined input triangle of a lit floor (several levels deep).
  Lit lit = lit_floor();
  const Solution& sol = lit.solution;
  int checked = 0;
  for (std::uint32_t t = 0; t < sol.triangle_root.size(); ++t) {
    const Node& root = sol.nodes[sol.triangle_root[t]];
    if (root.is_leaf()) continue;
    for (int i = 1; i < 16; ++i)
      for (int j = 1; i + j < 16; ++j) {
        const float a = i / 16.0f + 0.01f, b = j / 16.0f + 0.003f;
        const glm::vec3 p = root.corner[0] + a * (root.corner[1] - root.corner[0]) + b * (root.corner[2] - root.corner[0]);
        const NodeId leaf = leaf_containing(sol, sol.triangle_root[t], p);
        const Node& n = sol.nodes[leaf];
        ASSERT_TRUE(n.is_leaf());
        ASSERT_EQ(n.input_triangle, t);
        const glm::vec3 normal = glm::cross(n.corner[1] - n.corner[0], n.corner[2] - n.corner[0]);
        for (int k = 0; k < 3; ++k)
          EXPECT_GE(glm::dot(glm::cross(n.corner[(k + 1) % 3] - n.corner[k], p - n.corner[k]), normal),
                    -1e-4f * glm::dot(normal, normal)) << "point " << i << "," << j << " of triangle " << t;
        ++checked;
      }
  }
  EXPECT_GT(checked, 100);
}

TEST(LeafMesh, VertexRadiosityIsTheAreaWeightedLeafMean) {
  // A vertex's B lies between the smallest and largest B of the leaves around it.
  Lit lit = lit_floor();
  const LeafMesh& m = lit.solution.leaf_mesh;
  std::vector<float> lo(m.positions.size(), 1e30f), hi(m.positions.size(), -1e30f);
  for (std::size_t t = 0; t < m.triangle_count(); ++t)
    for (int k = 0; k < 3; ++k) {
      std::uint32_t v = m.indices[3 * t + k];
      lo[v] = std::min(lo[v], lit.solution.nodes[m.element[t]].B.x);
      hi[v] = std::max(hi[v], lit.solution.nodes[m.element[t]].B.x);
    }
  for (std::size_t v = 0; v < m.positions.size(); ++v) {
    EXPECT_GE(m.vertex_B[v].x, lo[v] * (1 - 1e-5f));
    EXPECT_LE(m.vertex_B[v].x, hi[v] * (1 + 1e-5f));
  }
}

TEST(LeafMesh, CreasesDoNotShareVertices) {
  // The walls of a box meet at creases: no vertex is used by triangles with different normals.
  scene::Scene s;
  std::uint32_t m = add_material(s, glm::vec3(0.5f), glm::vec3(1.0f));
  add_box(add_mesh(s, m), glm::vec3(0), glm::vec3(1), true);
  InputGeometry g = geometry_of(s);
  scene::RadiositySettings settings;
  settings.min_area = 0.02;
  Solution sol = solve_quietly(g, settings);
  std::map<std::uint32_t, glm::vec3> normal_of;
  for (std::size_t t = 0; t < sol.leaf_mesh.triangle_count(); ++t)
    for (int k = 0; k < 3; ++k) {
      std::uint32_t v = sol.leaf_mesh.indices[3 * t + k];
      glm::vec3 n = sol.nodes[sol.leaf_mesh.element[t]].normal;
      auto [it, fresh] = normal_of.emplace(v, n);
      if (!fresh) EXPECT_EQ(it->second, n) << "vertex " << v;
    }
}

}  // namespace
}  // namespace thrifty::solver
