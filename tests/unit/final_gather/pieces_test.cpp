// The gather's pieces on a tiny hand-built hierarchy: push to leaves, lifting of senders, cluster sampling,
// penumbra width, fractional sample weights, and thread-count independence.
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>
#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include "gather/final_gather/final_gather.h"
#include "gather/final_gather/leaf_links.h"
#include "gather/final_gather/sender_geometry.h"
#include "gather/final_gather/sender_sampler.h"
#include "gather/final_gather/vertex_senders.h"
#include "hand_solution.h"
#include "solver/form_factor.h"

namespace thrifty::gather {
namespace {

using testing::surface;

// Node 0: root cluster over {1, 2}. 1: the receiver (input triangle 0, z = 0, facing up), split into leaves 3-6.
// 2: a cluster over the two light triangles 7, 8 (input 1, 2) at z = 1 facing down, B = 1.
// Links: leaves 4, 5, 6 <- cluster 2; leaf 3 <- 7 and <- 8 (the cluster's children).
struct Tiny {
  solver::Solution sol;
  std::unique_ptr<solver::RayTracer> tracer;
};

Tiny tiny() {
  Tiny t;
  solver::Solution& s = t.sol;
  glm::vec3 a(-1, -1, 0), b(1, -1, 0), c(-1, 1, 0);
  glm::vec3 ab = 0.5f * (a + b), bc = 0.5f * (b + c), ca = 0.5f * (c + a);
  glm::vec3 l0(-0.3f, -0.3f, 1), l1(0.3f, -0.3f, 1), l2(0.3f, 0.3f, 1), l3(-0.3f, 0.3f, 1);
  solver::Node root;
  root.kind = solver::NodeKind::cluster;
  root.first_child = 1, root.child_count = 2, root.member_count = 3;
  s.nodes.push_back(root);
  solver::Node recv = surface(a, b, c, 0, 0);
  recv.first_child = 3, recv.child_count = 4;
  s.nodes.push_back(recv);
  solver::Node light;
  light.kind = solver::NodeKind::cluster;
  light.parent = 0, light.first_child = 7, light.child_count = 2, light.first_member = 1, light.member_count = 2;
  light.area = 0.36f, light.centroid = glm::vec3(0, 0, 1), light.radius = 0.43f;
  light.box_lo = glm::vec3(-0.3f, -0.3f, 1), light.box_hi = glm::vec3(0.3f, 0.3f, 1);
  light.B = light.Be = glm::vec3(1.0f);
  s.nodes.push_back(light);
  s.nodes.push_back(surface(a, ab, ca, 1, 0));
  s.nodes.push_back(surface(ab, b, bc, 1, 0));
  s.nodes.push_back(surface(ca, bc, c, 1, 0));
  s.nodes.push_back(surface(bc, ca, ab, 1, 0));
  for (auto tri : {std::array<glm::vec3, 3>{l0, l2, l1}, std::array<glm::vec3, 3>{l0, l3, l2}}) {
    solver::Node n = surface(tri[0], tri[1], tri[2], 2, static_cast<std::uint32_t>(s.nodes.size() - 6));
    n.B = n.Be = glm::vec3(1.0f);
    n.rho = glm::vec3(0.0f);
    s.nodes.push_back(n);
  }
  s.cluster_members = {0, 1, 2};
  s.triangle_root = {1, 7, 8};
  auto link = [](solver::NodeId r, solver::NodeId snd) {
    solver::Link l;
    l.receiver = r, l.sender = snd, l.V = 1.0f;
    return l;
  };
  s.links = {link(3, 7), link(3, 8), link(4, 2), link(5, 2), link(6, 2)};
  s.link_offsets = {0, 0, 0, 0, 2, 3, 4, 5, 5, 5, 5};
  solver::LeafMesh& m = s.leaf_mesh;
  m.positions = {a, b, c, ab, bc, ca};
  m.indices = {0, 3, 5, 3, 1, 4, 5, 4, 2, 4, 5, 3};
  m.element = {3, 4, 5, 6};
  m.vertex_B.assign(6, glm::vec3(0.1f));
  std::vector<glm::vec3> corners;
  for (std::size_t i = 1; i < s.nodes.size(); ++i)
    if (s.nodes[i].kind == solver::NodeKind::surface && s.nodes[i].is_leaf())
      corners.insert(corners.end(), {s.nodes[i].corner[0], s.nodes[i].corner[1], s.nodes[i].corner[2]});
  t.tracer = std::make_unique<solver::RayTracer>(corners);
  return t;
}

TEST(Pieces, PushRecomputesFormFactorAtTheLeaf) {
  // Leaf 4 inherits cluster 2 with the isotropic F at its own centroid; leaf 3 gets its two triangle links with
  // the analytic F at its centroid.
  Tiny t = tiny();
  auto links4 = push_links_to_leaf(t.sol, 1, false);
  ASSERT_EQ(links4.size(), 1u);
  EXPECT_EQ(links4[0].sender, 2u);
  glm::vec3 x = t.sol.nodes[4].centroid;
  EXPECT_NEAR(links4[0].F, 0.36f * (1 - x.z) / glm::length(glm::vec3(0, 0, 1) - x) /
                               (4 * glm::pi<float>() * glm::dot(glm::vec3(0, 0, 1) - x, glm::vec3(0, 0, 1) - x)),
              1e-6f);
  auto links3 = push_links_to_leaf(t.sol, 0, true);
  ASSERT_EQ(links3.size(), 2u);
  const solver::Node& s7 = t.sol.nodes[7];
  glm::vec3 c = t.sol.nodes[3].centroid;
  EXPECT_NEAR(links3[0].F, solver::point_to_triangle_form_factor(c, {0, 0, 1}, s7.corner[0], s7.corner[1], s7.corner[2]),
              1e-7f);
  EXPECT_GT(links3[0].F_spread, 0.0f);
  EXPECT_EQ(links3[0].V_factor, 0.0f);  // not partial
}

TEST(Pieces, VertexListLiftsSendersToOneLevel) {
  // Vertex ab lies on leaves 3 (<- 7, 8) and 4, 6 (<- cluster 2): its list holds only the cluster, with all of
  // N, since the cluster and its children are the only light; a vertex off leaf 3 (b) sees the cluster alone.
  Tiny t = tiny();
  VertexAdjacency adj = build_vertex_adjacency(t.sol.leaf_mesh);
  LeafLinkTable links = push_links_to_leaves(t.sol, {0, 1, 2, 3}, false);
  EXPECT_EQ(links.of(0).size(), 2u);
  EXPECT_TRUE(links.of(7).empty());
  VertexSenderList ab = collect_vertex_senders(t.sol, adj, links, 3, 100, false);
  ASSERT_EQ(ab.senders.size(), 1u);
  EXPECT_EQ(ab.senders[0].sender, 2u);
  EXPECT_NEAR(ab.senders[0].N, 100.0f, 1e-3f);
  EXPECT_EQ(adj.ring(3).size(), 4u);  // a, b, bc, ca
  VertexSenderList b = collect_vertex_senders(t.sol, adj, links, 1, 100, false);
  ASSERT_EQ(b.senders.size(), 1u);
  EXPECT_NEAR(b.senders[0].N, 100.0f, 1e-3f);
}

TEST(Pieces, ClusterSamplingConvergesToMemberFormFactors) {
  // The power-CDF estimate of a cluster's unoccluded irradiance tends to B times the sum of its members'
  // analytic form factors.
  Tiny t = tiny();
  SenderSampler sampler(t.sol, *t.tracer, 5);
  ReceiverPoint r{glm::vec3(0.4f, -0.2f, 0.0f), glm::vec3(0, 0, 1)};
  float F = 0.0f;
  for (solver::NodeId m : {7u, 8u}) F += triangle_form_factor(t.sol.nodes[m], r.x, r.n);
  SenderRequest q{2, 4096.0f, true, true};
  SenderResult out;
  SamplerScratch scratch;
  SampleCounts counts;
  GatherTimers timers;
  sampler.estimate({&q, 1}, r, {&out, 1}, scratch, counts, timers);
  EXPECT_NEAR(out.Eu.y, F, 0.01f * F);
  EXPECT_TRUE(out.V_valid);
  EXPECT_FLOAT_EQ(out.V, 1.0f);
  EXPECT_EQ(counts.visibility, 4096.0);
}

TEST(Pieces, FractionalLastSampleWeight) {
  // N = 3.25 takes 4 samples weighted 1, 1, 1, 0.25; N = 3 takes 3 of weight 1; the estimate is continuous in N.
  EXPECT_EQ(sample_count(3.25f), 4u);
  EXPECT_FLOAT_EQ(sample_weight(3, 3.25f), 0.25f);
  EXPECT_FLOAT_EQ(sample_weight(2, 3.25f), 1.0f);
  EXPECT_EQ(sample_count(3.0f), 3u);
  EXPECT_FLOAT_EQ(sample_weight(2, 3.0f), 1.0f);
  EXPECT_EQ(sample_count(0.2f), 1u);
}

TEST(Pieces, PenumbraBySimilarTriangles) {
  // Sender of diameter D at height 1 straight above the receiver, blocker at height 0.25: P = D * 0.25 / 0.75.
  solver::Node s = surface({-0.5f, 0, 1}, {0.5f, 0, 1}, {0, 0.1f, 1}, solver::kNoNode, 0);
  float D = sender_diameter(s);
  glm::vec3 centre(s.centroid.x, s.centroid.y, 0.0f);
  float P = penumbra_width(s, centre + glm::vec3(0, 0, 0.25f), centre, glm::vec3(0, 0, 1));
  EXPECT_NEAR(P, D / 3.0f, 1e-5f);
  // A receiver tilted by 60 degrees stretches it by 1 / cos 60.
  glm::vec3 tilted(std::sin(glm::pi<float>() / 3), 0, std::cos(glm::pi<float>() / 3));
  EXPECT_NEAR(penumbra_width(s, centre + glm::vec3(0, 0, 0.25f), centre, tilted), 2.0f * D / 3.0f, 1e-4f);
}

TEST(Pieces, SameImageWhateverTheThreadCount) {
  // The constructor's parallel passes give bit-identical radiance with one thread and with two.
  testing::HandSceneSpec spec;
  spec.lights.push_back({glm::vec3(0.1f, 0.0f, 1.0f), 0.5f, glm::vec3(1.0f)});
  spec.occluder_centre = glm::vec3(0.1f, 0.0f, 0.4f);
  testing::HandScene hs = testing::make_hand_scene(spec);
  scene::Settings settings;
  settings.gather.samples = 64;
  std::vector<glm::vec3> values[2];
  for (int threads : {1, 2}) {
    tbb::task_arena arena(threads);
    arena.execute([&] {
      FinalGather fg(*hs.geometry, hs.solution, settings, scene::silent_progress());
      SampleCounts c;
      for (std::uint32_t t = 0; t < hs.solution.leaf_mesh.triangle_count(); t += 7)
        values[threads - 1].push_back(fg.radiance(t, 0.25f, 0.5f, c));
    });
  }
  EXPECT_EQ(values[0], values[1]);
}

}  // namespace
}  // namespace thrifty::gather

namespace thrifty::gather {
namespace {

TEST(Pieces, InvisibleSenderKeptOnlyNextToAVertexThatSeesIt) {
  // One triangle (0, 1, 2): sender 5 is invisible at vertex 0 but visible at 1, so 0 keeps it (with the full
  // swing as link variation); sender 7 is invisible at 2 and seen by no neighbour, so 2 drops it.
  solver::LeafMesh mesh;
  mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  mesh.indices = {0, 1, 2};
  mesh.element = {0};
  VertexAdjacency adj = build_vertex_adjacency(mesh);
  std::vector<VertexSenderList> lists(3);
  auto add = [&](std::uint32_t v, solver::NodeId s, bool invisible) {
    VertexSender e;
    e.sender = s;
    e.Eu = glm::vec3(0.5f);
    lists[v].senders.push_back(e);
    lists[v].invisible.push_back(invisible ? 1 : 0);
    lists[v].variation.push_back({});
  };
  add(0, 5, true);
  add(1, 5, false);
  add(2, 5, false);
  add(2, 7, true);
  EXPECT_EQ(drop_invisible_senders(adj, lists), 1u);
  ASSERT_EQ(lists[0].senders.size(), 1u);
  EXPECT_EQ(lists[0].variation[0].dV, glm::vec3(0.5f));
  ASSERT_EQ(lists[2].senders.size(), 1u);
  EXPECT_EQ(lists[2].senders[0].sender, 5u);
}

}  // namespace
}  // namespace thrifty::gather
