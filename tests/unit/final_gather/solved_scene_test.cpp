// The final gather on real HR solutions from solver::solve.
#include <cmath>
#include <map>
#include <utility>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "gather/final_gather/final_gather.h"
#include "gather/final_gather/leaf_links.h"
#include "gather/final_gather/preparation.h"
#include "gather/final_gather/sender_list_cache.h"
#include "lang/scene/scene.h"
#include "solver/input_geometry.h"
#include "solver/solution.h"

namespace thrifty::gather {
namespace {

void add_quad(scene::Mesh& m, glm::vec3 o, glm::vec3 u, glm::vec3 v, glm::vec3 front) {
  if (glm::dot(glm::cross(u, v), front) < 0.0f) std::swap(u, v);
  auto base = static_cast<std::uint32_t>(m.positions.size());
  m.positions.insert(m.positions.end(), {o, o + u, o + u + v, o + v});
  m.indices.insert(m.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
}

scene::Mesh& add_mesh(scene::Scene& s, glm::vec3 diffuse, glm::vec3 emission) {
  s.materials.push_back({"", diffuse, emission, {}});
  s.meshes.emplace_back();
  s.meshes.back().material = static_cast<std::uint32_t>(s.materials.size() - 1);
  return s.meshes.back();
}

// A grey floor [-1, 1]^2 (z = 0), a square light of edge 0.6 at z = 1 facing down, and a grey square occluder
// of edge 0.3 at z = 0.4 facing up.
scene::Scene shadow_scene() {
  scene::Scene s;
  add_quad(add_mesh(s, glm::vec3(0.6f), glm::vec3(0)), {-1, -1, 0}, {2, 0, 0}, {0, 2, 0}, {0, 0, 1});
  add_quad(add_mesh(s, glm::vec3(0.0f), glm::vec3(2.0f)), {-0.3f, -0.3f, 1}, {0.6f, 0, 0}, {0, 0.6f, 0}, {0, 0, -1});
  add_quad(add_mesh(s, glm::vec3(0.5f), glm::vec3(0)), {-0.15f, -0.15f, 0.4f}, {0.3f, 0, 0}, {0, 0.3f, 0}, {0, 0, 1});
  return s;
}

struct Solved {
  solver::InputGeometry geometry;
  solver::Solution solution;
};

Solved solve_scene(const scene::Scene& s) {
  scene::Diagnostics d;
  solver::InputGeometry g = solver::build_input_geometry(s, d);
  scene::RadiositySettings rs;
  rs.error = 1e-3;
  rs.min_area = 2e-3;
  rs.shadow_rays = 16;
  scene::Statistics stats;
  solver::Solution sol = solver::solve(g, rs, 1, stats, scene::silent_progress());
  return {std::move(g), std::move(sol)};
}

scene::Settings gather_settings(scene::GatherMethod m, scene::Oracle o, double jnd) {
  scene::Settings s;
  s.gather.method = m;
  s.gather.oracle = o;
  s.gather.jnd = jnd;
  s.gather.samples = 64;
  return s;
}

// Mean relative difference of the floor's radiance (leaf-mesh triangles facing up at z = 0), at centroids.
double floor_difference(const solver::Solution& sol, const FinalGather& a, const FinalGather& b, double& rays_a,
                        double& rays_b) {
  double diff = 0, sum = 0, n = 0;
  SampleCounts ca, cb;
  for (std::uint32_t t = 0; t < sol.leaf_mesh.triangle_count(); t += 3) {
    const solver::Node& e = sol.nodes[sol.leaf_mesh.element[t]];
    if (e.normal.z < 0.9f || std::fabs(e.centroid.z) > 1e-4f) continue;
    glm::vec3 La = a.radiance(t, 1.0f / 3, 1.0f / 3, ca);
    glm::vec3 Lb = b.radiance(t, 1.0f / 3, 1.0f / 3, cb);
    diff += std::fabs(La.y - Lb.y), sum += Lb.y, n += 1;
  }
  rays_a = ca.visibility / n, rays_b = cb.visibility / n;
  return diff / sum;
}

TEST(SolvedScene, ThriftyMatchesBruteWithFewerRays) {
  // On a solved shadow scene both oracles stay within 3% of brute on the floor while tracing far fewer rays.
  Solved s = solve_scene(shadow_scene());
  ASSERT_GT(s.solution.leaf_mesh.triangle_count(), 0u);
  FinalGather brute(s.geometry, s.solution, gather_settings(scene::GatherMethod::brute, scene::Oracle::vertex, 1),
                    scene::silent_progress());
  for (auto oracle : {scene::Oracle::vertex, scene::Oracle::link}) {
    FinalGather thrifty(s.geometry, s.solution, gather_settings(scene::GatherMethod::thrifty, oracle, 1),
                        scene::silent_progress());
    double rays_t, rays_b;
    double d = floor_difference(s.solution, thrifty, brute, rays_t, rays_b);
    EXPECT_LT(d, 0.03) << scene::to_string(oracle);
    EXPECT_LT(rays_t, 0.5 * rays_b) << scene::to_string(oracle);
    EXPECT_GT(thrifty.preparation().fraction_vis_sampled, 0.0);
    scene::Statistics st;
    add_to_statistics(thrifty.preparation(), st);
    EXPECT_TRUE(st.has("time.gather.push") && st.has("time.gather.vertex") && st.has("time.gather.classify"));
  }
}

// Barycentrics (u, v) of the point at fraction f along the edge from corner i to corner j of a triangle.
std::pair<float, float> edge_point(int i, int j, float f) {
  float l[3] = {0, 0, 0};
  l[i] = 1 - f, l[j] = f;
  return {l[1], l[2]};
}

TEST(SolvedScene, ContinuousAcrossSharedEdgesOfTheLeafMesh) {
  // Every shared edge of the solver's conforming leaf mesh (sampled) gives the same radiance from both sides.
  Solved s = solve_scene(shadow_scene());
  FinalGather fg(s.geometry, s.solution, gather_settings(scene::GatherMethod::thrifty, scene::Oracle::vertex, 1),
                 scene::silent_progress());
  const auto& idx = s.solution.leaf_mesh.indices;
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::pair<std::uint32_t, int>> first;
  int checked = 0;
  for (std::uint32_t t = 0; t < s.solution.leaf_mesh.triangle_count() && checked < 200; ++t)
    for (int e = 0; e < 3; ++e) {
      std::uint32_t a = idx[3 * t + e], b = idx[3 * t + (e + 1) % 3];
      auto it = first.find({b, a});  // the neighbour runs the edge the other way
      if (it == first.end()) {
        first[{a, b}] = {t, e};
        continue;
      }
      auto [t2, e2] = it->second;
      auto [u1, v1] = edge_point(e, (e + 1) % 3, 0.3f);
      auto [u2, v2] = edge_point(e2, (e2 + 1) % 3, 0.7f);
      SampleCounts c;
      glm::vec3 L1 = fg.radiance(t, u1, v1, c), L2 = fg.radiance(t2, u2, v2, c);
      EXPECT_NEAR(L1.y, L2.y, 1e-4f * std::max(1e-2f, L1.y)) << t << " " << t2;
      ++checked;
    }
  EXPECT_GT(checked, 50);
}

// The shadow scene with four thin strips 3 cm above the floor: shadows narrower than the floor's triangles.
scene::Scene strips_scene() {
  scene::Scene sc = shadow_scene();
  for (int k = 0; k < 4; ++k)
    add_quad(add_mesh(sc, glm::vec3(0.5f), glm::vec3(0)), {-0.8f + 0.4f * k, -0.6f, 0.03f}, {0.02f, 0, 0},
             {0, 1.2f, 0}, {0, 0, 1});
  return sc;
}

TEST(SolvedScene, ShaftsTestedByGroupsGiveEachTrianglesOwnAnswer) {
  // push_links_to_leaves tests the shafts of the triangles under one grandparent, then under one parent, together
  // first (leaf_links.cpp, group_shaft_occupied): every link must get the answer the triangle's own test gives.
  // Thin strips just above the floor cast shadows narrower than its triangles, so both answers occur.
  Solved s = solve_scene(strips_scene());
  const solver::Solution& sol = s.solution;
  std::vector<std::uint32_t> all(sol.leaf_mesh.triangle_count());
  for (std::uint32_t t = 0; t < all.size(); ++t) all[t] = t;
  const LeafLinkTable table = push_links_to_leaves(sol, all, false, true);
  const ShaftIndex index = make_shaft_index(sol);
  int occupied = 0, free = 0, siblings = 0, point_occupied = 0, point_free = 0;
  for (std::uint32_t t : all) {
    const std::vector<LeafLink> own = push_links_to_leaf(sol, t, false, true);
    const std::span<const LeafLink> got = table.of(t);
    ASSERT_EQ(got.size(), own.size()) << t;
    // The point shader's test walks the index's compact copies of the clusters (ShaftIndex::nodes): the same
    // answer as the walk over the solution's nodes, at the centroid and at a corner.
    const LeafReceiver r = leaf_receiver(sol, t);
    for (const LeafLink& l : own)
      for (const glm::vec3& x : {r.centroid, 0.9f * r.corner[0] + 0.1f * r.centroid}) {
        const bool plain = point_shaft_occupied(sol, l.sender, x, r.normal);
        EXPECT_EQ(point_shaft_occupied(sol, l.sender, x, r.normal, nullptr, &index), plain) << t << " " << l.sender;
        (plain ? point_occupied : point_free) += 1;
      }
    for (std::size_t i = 0; i < own.size(); ++i) {
      EXPECT_EQ(got[i].sender, own[i].sender) << t;
      EXPECT_EQ(got[i].F, own[i].F) << t;
      EXPECT_EQ(got[i].shaft, own[i].shaft) << "triangle " << t << " sender " << own[i].sender;
      (own[i].shaft ? occupied : free) += 1;
    }
    const solver::NodeId p = sol.nodes[sol.leaf_mesh.element[t]].parent;
    siblings += p != solver::kNoNode && sol.nodes[p].kind == solver::NodeKind::surface ? 1 : 0;
  }
  EXPECT_GT(occupied, 20);
  EXPECT_GT(free, 20);
  EXPECT_GT(siblings, 20);
  EXPECT_GT(point_occupied, 20);
  EXPECT_GT(point_free, 20);
}


TEST(SolvedScene, ListsWithoutTheVertexPassSkipBoundsAndShaftsAndTheOthersStayTheSame) {
  // collect_sender_lists' `full`: only the vertices with the vertex pass read the link oracle's bounds and the
  // shaft flags, so the others get lists without them, and their triangles skip the shaft tests unless a full
  // vertex lies around them. A full vertex's list must be the one made with every vertex full, bit for bit; a
  // vertex that is not full keeps its senders and sample numbers but has no variations and no shaft flags.
  Solved s = solve_scene(strips_scene());
  const solver::Solution& sol = s.solution;
  const VertexAdjacency adjacency = build_vertex_adjacency(sol.leaf_mesh);
  std::vector<std::uint32_t> listed(adjacency.vertex_count());
  for (std::uint32_t v = 0; v < listed.size(); ++v) listed[v] = v;
  std::vector<std::uint8_t> full(listed.size(), 0);
  for (std::uint32_t v = 0; v < full.size(); v += 3) full[v] = 1;
  const SenderLists every = collect_sender_lists(sol, adjacency, listed, 64, true, scene::silent_progress(), true);
  const SenderLists some =
      collect_sender_lists(sol, adjacency, listed, 64, true, scene::silent_progress(), true, nullptr, full);
  int shafts_left_out = 0, spreads_left_out = 0, full_shafts = 0;
  for (std::uint32_t v : listed) {
    const VertexSenderList &a = every.lists[v], &b = some.lists[v];
    ASSERT_EQ(a.senders.size(), b.senders.size()) << v;
    ASSERT_EQ(b.variation.size(), b.senders.size()) << v;
    for (std::size_t i = 0; i < a.senders.size(); ++i) {
      EXPECT_EQ(a.senders[i].sender, b.senders[i].sender) << v;
      EXPECT_EQ(a.senders[i].N, b.senders[i].N) << v;
      EXPECT_EQ(a.senders[i].Eu, b.senders[i].Eu) << v;
      EXPECT_EQ(a.senders[i].V, b.senders[i].V) << v;
      EXPECT_EQ(a.invisible[i], b.invisible[i]) << v;
      if (full[v]) {
        EXPECT_EQ(a.senders[i].shaft, b.senders[i].shaft) << v;
        EXPECT_EQ(a.variation[i].dF, b.variation[i].dF) << v;
        EXPECT_EQ(a.variation[i].dV, b.variation[i].dV) << v;
        EXPECT_EQ(a.variation[i].dV_shaft, b.variation[i].dV_shaft) << v;
        full_shafts += a.senders[i].shaft;
      } else {
        EXPECT_EQ(b.senders[i].shaft, 0) << v;
        EXPECT_EQ(b.variation[i].dF, glm::vec3(0.0f)) << v;
        EXPECT_EQ(b.variation[i].dV, glm::vec3(0.0f)) << v;
        EXPECT_EQ(b.variation[i].dV_shaft, glm::vec3(0.0f)) << v;
        shafts_left_out += a.senders[i].shaft;
        spreads_left_out += a.variation[i].dF != glm::vec3(0.0f) ? 1 : 0;
      }
    }
  }
  EXPECT_GT(full_shafts, 5);
  EXPECT_GT(shafts_left_out, 5);
  EXPECT_GT(spreads_left_out, 5);
  // Fewer triangles are tested, never more links pushed.
  EXPECT_EQ(some.leaf_links, every.leaf_links);

  // The cache tells the two kinds apart: a list kept without its extras serves only a vertex that needs none, and
  // a list with them replaces it.
  SenderListCache cache;
  const SenderLists first =
      collect_sender_lists(sol, adjacency, listed, 64, true, scene::silent_progress(), true, &cache, full);
  EXPECT_EQ(first.reused, 0u);
  const SenderLists second = collect_sender_lists(sol, adjacency, listed, 64, true, scene::silent_progress(), true,
                                                  &cache, std::vector<std::uint8_t>(listed.size(), 1));
  std::size_t full_count = 0;
  for (std::uint8_t f : full) full_count += f;
  EXPECT_EQ(second.reused, full_count);
  for (std::uint32_t v : listed) {
    ASSERT_EQ(second.lists[v].senders.size(), every.lists[v].senders.size()) << v;
    for (std::size_t i = 0; i < every.lists[v].senders.size(); ++i) {
      EXPECT_EQ(second.lists[v].senders[i].shaft, every.lists[v].senders[i].shaft) << v;
      EXPECT_EQ(second.lists[v].variation[i].dF, every.lists[v].variation[i].dF) << v;
    }
  }
  const SenderLists third = collect_sender_lists(sol, adjacency, listed, 64, true, scene::silent_progress(), true,
                                                 &cache, std::vector<std::uint8_t>(listed.size(), 1));
  EXPECT_EQ(third.reused, listed.size());
}

}  // namespace
}  // namespace thrifty::gather
