// The final gather's preparation steps, each alone on plain data.
#include "gather/final_gather/preparation.h"
#include "gather/final_gather/sender_list_cache.h"

#include <vector>

#include <glm/geometric.hpp>

#include <gtest/gtest.h>

#include "hand_solution.h"

namespace thrifty::gather {
namespace {

// A strip of three triangles over five vertices: (0 1 2), (1 3 2), (3 4 2); vertex 2 is shared by all three.
solver::LeafMesh strip() {
  solver::LeafMesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0.5f, 1, 0}, {2, 0, 0}, {2, 1, 0}};
  m.indices = {0, 1, 2, 1, 3, 2, 3, 4, 2};
  m.element = {0, 0, 0};
  return m;
}

std::vector<std::uint32_t> with(std::uint8_t bit, const VertexRoles& r) {
  std::vector<std::uint32_t> out;
  for (std::uint32_t v = 0; v < r.needs.size(); ++v)
    if (r.needs[v] & bit) out.push_back(v);
  return out;
}

TEST(Preparation, WithoutSampleCountsEveryVertexIsPrepared) {
  // No per-triangle counts: every triangle is seen by many, so every vertex gets a list, the pass and classes.
  const solver::LeafMesh m = strip();
  const VertexAdjacency a = build_vertex_adjacency(m);
  VertexRoles r = assign_roles(m, a, {}, true, true);
  EXPECT_EQ(r.prepared, (std::vector<std::uint8_t>{1, 1, 1}));
  EXPECT_EQ(r.listed.size(), 5u);
  EXPECT_EQ(r.valued.size(), 5u);
  EXPECT_EQ(r.resampled, 0u);
}

TEST(Preparation, FewSamplesLeaveCornersToResampling) {
  // One sample on triangle 0 gives each of its corners 1/3 of a sample: lists, but no vertex pass and no classes
  // (fewer than kMinVertexSamples), so all three are resampled; the unseen triangles' own corners get nothing.
  const solver::LeafMesh m = strip();
  const VertexAdjacency a = build_vertex_adjacency(m);
  const std::vector<std::uint32_t> samples = {1, 0, 0};
  VertexRoles r = assign_roles(m, a, samples, true, true);
  EXPECT_EQ(r.prepared, (std::vector<std::uint8_t>{1, 0, 0}));
  EXPECT_EQ(r.listed, (std::vector<std::uint32_t>{0, 1, 2}));
  EXPECT_TRUE(r.valued.empty());
  EXPECT_EQ(r.resampled, 3u);
  // Brute lists the same corners and never counts them as resampled: it resamples everything anyway.
  VertexRoles b = assign_roles(m, a, samples, false, true);
  EXPECT_EQ(b.listed, r.listed);
  EXPECT_EQ(b.resampled, 0u);
}

TEST(Preparation, TheVertexOracleAlsoPreparesTheRing) {
  // Six samples on triangle 0 give its corners 2 each: classes there; the vertex oracle compares with the 1-ring,
  // so vertices 3 and 4 (neighbours of 2) get a list and the vertex pass but no classes; the link oracle needs
  // no ring.
  const solver::LeafMesh m = strip();
  const VertexAdjacency a = build_vertex_adjacency(m);
  const std::vector<std::uint32_t> samples = {6, 0, 0};
  VertexRoles v = assign_roles(m, a, samples, true, true);
  EXPECT_EQ(with(kClasses, v), (std::vector<std::uint32_t>{0, 1, 2}));
  EXPECT_EQ(v.valued, (std::vector<std::uint32_t>{0, 1, 2, 3, 4}));
  EXPECT_EQ(v.listed, v.valued);
  VertexRoles l = assign_roles(m, a, samples, true, false);
  EXPECT_EQ(l.valued, (std::vector<std::uint32_t>{0, 1, 2}));
}

TEST(Preparation, FlatteningCopiesEveryListInOrderAndFreesIt) {
  // Two vertices' lists become one CSR array; the interpolated sum holds Eu V of the pairs with no class bit.
  std::vector<VertexSenderList> lists(3);
  lists[0].senders = {{4, 1.0f, glm::vec3(1.0f), 0.5f, 0}, {7, 2.0f, glm::vec3(2.0f), 1.0f, kSampleV}};
  lists[2].senders = {{5, 3.0f, glm::vec3(4.0f), 0.25f, 0}};
  VertexData data;
  EXPECT_EQ(flatten_lists(lists, true, data), 3u);
  EXPECT_EQ(data.offsets, (std::vector<std::uint32_t>{0, 2, 2, 3}));
  ASSERT_EQ(data.at(0).size(), 2u);
  EXPECT_EQ(data.at(0)[1].sender, 7u);
  EXPECT_EQ(data.at(2)[0].sender, 5u);
  EXPECT_EQ(data.interpolated[0], glm::vec3(0.5f));
  EXPECT_EQ(data.interpolated[2], glm::vec3(1.0f));
  for (const VertexSenderList& l : lists) EXPECT_TRUE(l.senders.empty());
}

TEST(Preparation, SampleNumbersOfAVertexSumToN) {
  // Paper 2.4: each patch shares N among its senders by their unoccluded irradiance, and a vertex averages its
  // patches, so the sample numbers of every listed floor vertex sum to N (every patch sees the light).
  testing::HandSceneSpec spec;
  spec.lights.push_back({glm::vec3(0.1f, 0.0f, 1.0f), 0.5f, glm::vec3(1.0f)});
  spec.occluder_centre = glm::vec3(0.1f, 0.0f, 0.4f);
  const testing::HandScene hs = testing::make_hand_scene(spec);
  const VertexAdjacency a = build_vertex_adjacency(hs.solution.leaf_mesh);
  const VertexRoles r = assign_roles(hs.solution.leaf_mesh, a, {}, true, true);
  const SenderLists l = collect_sender_lists(hs.solution, a, r.listed, 64, false, scene::silent_progress());
  ASSERT_GT(l.leaf_links, 0u);
  for (std::uint32_t v : r.listed) {
    double sum = 0.0;
    for (const VertexSender& s : l.lists[v].senders) sum += s.N;
    EXPECT_NEAR(sum, 64.0, 1e-3) << "vertex " << v;
  }
}

TEST(Preparation, TheVertexPassTracesRaysAndMeasuresVisibilityInTheUnitInterval) {
  // The vertex pass sets Eu and V of every pair from its own shadow rays: V in [0, 1], some rays traced, and a
  // vertex under the occluder sees less of the light than one far from it.
  testing::HandSceneSpec spec;
  spec.lights.push_back({glm::vec3(0.1f, 0.0f, 1.0f), 0.5f, glm::vec3(1.0f)});
  spec.occluder_centre = glm::vec3(0.1f, 0.0f, 0.4f);
  const testing::HandScene hs = testing::make_hand_scene(spec);
  const solver::LeafMesh& mesh = hs.solution.leaf_mesh;
  const VertexAdjacency a = build_vertex_adjacency(mesh);
  const VertexRoles r = assign_roles(mesh, a, {}, true, true);
  SenderLists l = collect_sender_lists(hs.solution, a, r.listed, 64, false, scene::silent_progress());
  const SenderSampler sampler(hs.solution, hs.geometry->tracer, 1);
  const VertexPassCosts c = vertex_irradiance(hs.solution, a, sampler, r.valued, l.lists, scene::silent_progress());
  EXPECT_GT(c.shadow_rays, 0.0);
  auto visible = [&](std::uint32_t v) {
    double eu = 0.0, seen = 0.0;
    for (const VertexSender& s : l.lists[v].senders) {
      EXPECT_GE(s.V, 0.0f);
      EXPECT_LE(s.V, 1.0f);
      eu += s.Eu.y, seen += s.Eu.y * s.V;
    }
    return eu > 0.0 ? seen / eu : 0.0;
  };
  auto nearest = [&](glm::vec3 p) {
    std::uint32_t best = 0;
    for (std::uint32_t v = 1; v < mesh.positions.size(); ++v)
      if (glm::length(mesh.positions[v] - p) < glm::length(mesh.positions[best] - p)) best = v;
    return best;
  };
  EXPECT_LT(visible(nearest({0.1f, 0.0f, 0.0f})), visible(nearest({-0.9f, -0.9f, 0.0f})));
}

TEST(Preparation, TheColourTestResamplesMoreAtALowerThreshold) {
  // Classification alone on the lists of the occluded scene: at JND 0 every pair that varies is resampled, a huge
  // JND resamples nothing.
  testing::HandSceneSpec spec;
  spec.lights.push_back({glm::vec3(0.1f, 0.0f, 1.0f), 0.5f, glm::vec3(1.0f)});
  spec.occluder_centre = glm::vec3(0.1f, 0.0f, 0.4f);
  const testing::HandScene hs = testing::make_hand_scene(spec);
  const VertexAdjacency a = build_vertex_adjacency(hs.solution.leaf_mesh);
  const VertexRoles r = assign_roles(hs.solution.leaf_mesh, a, {}, true, true);
  const SenderSampler sampler(hs.solution, hs.geometry->tracer, 1);
  auto shares = [&](float jnd) {
    SenderLists l = collect_sender_lists(hs.solution, a, r.listed, 64, false, scene::silent_progress());
    vertex_irradiance(hs.solution, a, sampler, r.valued, l.lists, scene::silent_progress());
    const ClassifyParameters vertex_oracle{false, 1.0f / 3.14159265f /* exposure 1 / pi */, jnd};
    return classify_vertices(hs.solution, a, sampler, r.needs, l.lists, vertex_oracle);
  };
  const ClassShares strict = shares(0.0f), loose = shares(1e6f);
  EXPECT_GT(strict.fraction_vis, 0.0);
  EXPECT_LE(strict.fraction_vis, 1.0);
  EXPECT_EQ(loose.fraction_vis, 0.0);
  EXPECT_EQ(loose.fraction_ff, 0.0);
  EXPECT_GE(strict.pairs_ff, loose.pairs_ff);
}


TEST(Preparation, TheCacheKeepsTheSameListsWhetherKeptOneByOneOrAllAtOnce) {
  // SenderListCache::keep_all decides in order, as keep one call after the other, then copies in parallel: a list
  // kept without its extras is replaced by one with them, never the other way, and a vertex asked twice keeps the
  // first list of the highest level.
  testing::HandSceneSpec spec;
  spec.lights.push_back({glm::vec3(0.1f, 0.0f, 1.0f), 0.5f, glm::vec3(1.0f)});
  const testing::HandScene hs = testing::make_hand_scene(spec);
  const std::size_t nv = hs.solution.leaf_mesh.positions.size();
  std::vector<VertexSenderList> lists(nv);
  for (std::size_t v = 0; v < nv; ++v)
    for (std::size_t k = 0; k <= v % 4; ++k)
      lists[v].senders.push_back({static_cast<solver::NodeId>(v + k), float(k + 1), glm::vec3(float(v)), 0.5f, 0});
  std::vector<std::uint32_t> order;
  std::vector<std::uint8_t> extras;
  for (std::uint32_t v = 0; v < nv; ++v) order.push_back(v), extras.push_back(v % 3 == 0 ? 0 : 1);
  for (std::uint32_t v = 0; v < nv; v += 2) order.push_back(v), extras.push_back(1);
  SenderListCache one, all;
  one.use_for(hs.solution, nv, 64, false, true);
  all.use_for(hs.solution, nv, 64, false, true);
  for (std::size_t i = 0; i < order.size(); ++i) {
    VertexSenderList l = lists[order[i]];
    if (i >= nv) l.senders.back().N += 10.0f;  // the second list asked for a vertex differs from its first
    one.keep(order[i], l, extras[i] != 0);
  }
  std::vector<VertexSenderList> second = lists;
  for (std::size_t v = 0; v < nv; v += 2) second[v].senders.back().N += 10.0f;
  all.keep_all(std::span<const std::uint32_t>(order).first(nv), lists, std::span<const std::uint8_t>(extras).first(nv));
  all.keep_all(std::span<const std::uint32_t>(order).subspan(nv), second, std::span<const std::uint8_t>(extras).subspan(nv));
  EXPECT_EQ(all.vertices_kept(), one.vertices_kept());
  EXPECT_EQ(all.senders_kept(), one.senders_kept());
  int replaced = 0;
  for (std::uint32_t v = 0; v < nv; ++v)
    for (bool with : {false, true}) {
      const VertexSenderList *a = one.find(v, with), *b = all.find(v, with);
      ASSERT_EQ(a == nullptr, b == nullptr) << v;
      if (!a) continue;
      ASSERT_EQ(a->senders.size(), b->senders.size()) << v;
      for (std::size_t k = 0; k < a->senders.size(); ++k) EXPECT_EQ(a->senders[k].N, b->senders[k].N) << v;
      replaced += with && a->senders.back().N > 5.0f ? 1 : 0;
    }
  EXPECT_GT(replaced, 0);
}

}  // namespace
}  // namespace thrifty::gather
