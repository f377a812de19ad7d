// The final gather's preparation steps, each alone on plain data.
#include "gather/final_gather/preparation.h"

#include <vector>

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace thrifty::gather
