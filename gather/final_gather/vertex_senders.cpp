#include "gather/final_gather/vertex_senders.h"

#include <algorithm>

#include <glm/common.hpp>
#include <tbb/parallel_for.h>

#include "gather/final_gather/sender_geometry.h"
#include "lang/numerics/luminance.h"

namespace thrifty::gather {
namespace {

// Per (triangle, sender) sums of the pieces of one lifted sender.
struct PatchSums {
  glm::vec3 Eu{0.0f}, dF{0.0f}, dV{0.0f};
  double share = 0.0, weight = 0.0, seen = 0.0;
  float view = 0.0f;  // the links' unoccluded share of view, their F (closure; lights counted)
  bool touched = false, shaft = false;
};

// Per-thread buffers of collect_vertex_senders: a vertex's list is built from a few hundred senders, and the sums
// per sender were a dozen small allocations per vertex.
struct ListScratch {
  std::vector<std::uint32_t> slot;  // per node id: its index in `ids`, or kNoSlot (reset after each vertex)
  std::vector<solver::NodeId> ids;
  std::vector<std::uint32_t> top;
  std::vector<double> N_sum, V_weight, V_seen;
  std::vector<glm::vec3> Eu_sum, Eu_max;
  std::vector<float> view_sum;
  std::vector<LinkVariation> var;
  std::vector<PatchSums> patch;
  std::vector<std::uint8_t> shaft;
  std::vector<std::uint32_t> touched;
};

constexpr std::uint32_t kNoSlot = ~0u;

// The topmost ancestor-or-self of each id that is itself in the sorted list `ids` (paper 2.2: senders arrive at
// different levels on neighbouring patches; a region must be counted once per vertex). `slot` maps a node id to
// its index in `ids`.
void lift_to_topmost(const solver::Solution& solution, const std::vector<solver::NodeId>& ids,
                     const std::vector<std::uint32_t>& slot, std::vector<std::uint32_t>& top) {
  top.resize(ids.size());
  for (std::size_t i = 0; i < ids.size(); ++i) {
    top[i] = static_cast<std::uint32_t>(i);
    for (solver::NodeId a = solution.nodes[ids[i]].parent; a != solver::kNoNode; a = solution.nodes[a].parent)
      if (slot[a] != kNoSlot) top[i] = slot[a];
  }
}

}  // namespace

VertexAdjacency build_vertex_adjacency(const solver::LeafMesh& mesh) {
  VertexAdjacency a;
  std::size_t nv = mesh.positions.size(), nt = mesh.triangle_count();
  a.triangle_offsets.assign(nv + 1, 0);
  for (std::uint32_t i : mesh.indices) ++a.triangle_offsets[i + 1];
  for (std::size_t v = 0; v < nv; ++v) a.triangle_offsets[v + 1] += a.triangle_offsets[v];
  a.triangles.resize(a.triangle_offsets[nv]);
  std::vector<std::uint32_t> fill(a.triangle_offsets.begin(), a.triangle_offsets.end() - 1);
  for (std::uint32_t t = 0; t < nt; ++t)
    for (int k = 0; k < 3; ++k) a.triangles[fill[mesh.indices[3 * t + k]]++] = t;
  a.neighbour_offsets.assign(nv + 1, 0);
  std::vector<std::uint32_t> ring;
  for (std::uint32_t v = 0; v < nv; ++v) {
    ring.clear();
    for (std::uint32_t t : a.around(v))
      for (int k = 0; k < 3; ++k)
        if (mesh.indices[3 * t + k] != v) ring.push_back(mesh.indices[3 * t + k]);
    std::sort(ring.begin(), ring.end());
    ring.erase(std::unique(ring.begin(), ring.end()), ring.end());
    a.neighbours.insert(a.neighbours.end(), ring.begin(), ring.end());
    a.neighbour_offsets[v + 1] = static_cast<std::uint32_t>(a.neighbours.size());
  }
  return a;
}

VertexSenderList collect_vertex_senders(const solver::Solution& solution, const VertexAdjacency& adjacency,
                                        const LeafLinkTable& links, std::uint32_t v, int N,
                                        bool with_variation, bool extras) {
  thread_local ListScratch scratch;
  ListScratch& w = scratch;
  if (w.slot.size() != solution.nodes.size()) w.slot.assign(solution.nodes.size(), kNoSlot);
  std::span<const std::uint32_t> around = adjacency.around(v);
  // Paper 2.2: the union of the senders of the patches around v.
  std::vector<solver::NodeId>& ids = w.ids;
  ids.clear();
  for (std::uint32_t t : around)
    for (const LeafLink& l : links.of(t)) ids.push_back(l.sender);
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  for (std::size_t i = 0; i < ids.size(); ++i) w.slot[ids[i]] = static_cast<std::uint32_t>(i);
  std::vector<std::uint32_t>& top = w.top;
  lift_to_topmost(solution, ids, w.slot, top);

  const std::size_t n = ids.size();
  w.N_sum.assign(n, 0.0);
  w.V_weight.assign(n, 0.0);
  w.V_seen.assign(n, 0.0);
  w.Eu_sum.assign(n, glm::vec3(0.0f));
  w.view_sum.assign(n, 0.0f);
  w.var.assign(n, LinkVariation{});
  w.patch.assign(n, PatchSums{});
  w.shaft.assign(n, 0);
  w.Eu_max.assign(n, glm::vec3(0.0f));
  std::vector<double>&N_sum = w.N_sum, &V_weight = w.V_weight, &V_seen = w.V_seen;
  std::vector<glm::vec3>&Eu_sum = w.Eu_sum, &Eu_max = w.Eu_max;
  std::vector<float>& view_sum = w.view_sum;
  std::vector<LinkVariation>& var = w.var;
  std::vector<PatchSums>& patch = w.patch;
  std::vector<std::uint8_t>& shaft = w.shaft;
  std::vector<std::uint32_t>& touched = w.touched;
  const std::vector<float>& reflecting = solution.closure.reflecting;
  for (std::uint32_t t : around) {
    const std::span<const LeafLink> of_t = links.of(t);
    // Paper 2.4 [R-h]: N_ts = N Eu_ts / sum_s' Eu_ts', with the unoccluded irradiance.
    double total = 0.0;
    for (const LeafLink& l : of_t)
      total += numerics::luminance(solution.nodes[l.sender].B) * l.F;
    if (!(total > 0.0)) continue;
    touched.clear();
    for (const LeafLink& l : of_t) {
      std::uint32_t i = top[w.slot[l.sender]];
      glm::vec3 B = solution.nodes[l.sender].B;
      PatchSums& p = patch[i];
      if (!p.touched) {
        p = PatchSums{};
        p.touched = true;
        touched.push_back(i);
      }
      double e = numerics::luminance(B) * l.F;
      p.Eu += B * l.F;
      if (!reflecting.empty()) p.view += l.F;  // the closure's view counts the lights too
      p.share += e / total;
      p.weight += e;
      p.seen += e * l.V;
      if (extras) {
        p.dF += B * (l.F_spread * l.V);
        p.dV += B * (l.F * l.V_factor);
        p.shaft = p.shaft || l.shaft;
      }
    }
    std::sort(touched.begin(), touched.end());
    // Averages over P(v) for irradiance-type values, maxima for variations (paper 2.2).
    for (std::uint32_t i : touched) {
      PatchSums& p = patch[i];
      N_sum[i] += N * p.share;
      Eu_sum[i] += p.Eu;
      view_sum[i] += p.view;
      V_weight[i] += p.weight;
      V_seen[i] += p.seen;
      var[i].dF = glm::max(var[i].dF, p.dF);
      var[i].dV = glm::max(var[i].dV, p.dV);
      if (p.shaft) shaft[i] = 1;
      Eu_max[i] = glm::max(Eu_max[i], p.Eu);
      p.touched = false;
    }
  }
  for (solver::NodeId id : ids) w.slot[id] = kNoSlot;
  VertexSenderList out;
  std::size_t kept = 0;
  for (std::size_t i = 0; i < n; ++i) kept += top[i] == i && V_weight[i] > 0.0 ? 1 : 0;
  out.senders.reserve(kept);
  out.invisible.reserve(kept);
  if (with_variation) out.variation.reserve(kept);
  const float count = static_cast<float>(std::max<std::size_t>(1, around.size()));
  for (std::size_t i = 0; i < n; ++i) {
    if (top[i] != i || !(V_weight[i] > 0.0)) continue;
    VertexSender s;
    s.sender = ids[i];
    s.N = static_cast<float>(N_sum[i] / count);
    s.Eu = Eu_sum[i] / count;
    s.view = view_sum[i] / count;
    s.V = static_cast<float>(V_seen[i] / V_weight[i]);
    s.shaft = shaft[i];
    out.senders.push_back(s);
    out.invisible.push_back(V_seen[i] > 0.0 ? 0 : 1);
    // docs/gather.md, "Shadows between the vertices": the full swing of a sender with an occupied shaft.
    if (s.shaft) var[i].dV_shaft = Eu_max[i];
    if (with_variation) out.variation.push_back(var[i]);
  }
  return out;
}

std::size_t drop_invisible_senders(const VertexAdjacency& adjacency, std::vector<VertexSenderList>& lists,
                                   std::span<const std::uint8_t> known) {
  auto visible_at = [&](std::uint32_t u, solver::NodeId s) {
    if (!known.empty() && !known[u]) return true;
    const VertexSenderList& l = lists[u];
    auto it = std::lower_bound(l.senders.begin(), l.senders.end(), s,
                               [](const VertexSender& e, solver::NodeId id) { return e.sender < id; });
    return it != l.senders.end() && it->sender == s && !l.invisible[it - l.senders.begin()];
  };
  std::vector<std::vector<std::uint8_t>> keep(lists.size());
  tbb::parallel_for(std::size_t(0), lists.size(), [&](std::size_t v) {
    const VertexSenderList& l = lists[v];
    keep[v].assign(l.senders.size(), 1);
    if (!known.empty() && !known[v]) return;
    for (std::size_t i = 0; i < l.senders.size(); ++i) {
      // docs/gather.md, "Shadows between the vertices": a sender whose shaft is occupied may be seen between the
      // vertices though none of them sees it (sun through a window onto a floor triangle whose corners all lie in
      // the wall's shadow): it stays, for the oracle to swing and the shader to trace where the point's shaft is.
      if (!l.invisible[i] || l.senders[i].shaft) continue;
      bool seen = false;
      for (std::uint32_t u : adjacency.ring(static_cast<std::uint32_t>(v))) seen = seen || visible_at(u, l.senders[i].sender);
      keep[v][i] = seen ? 1 : 0;
    }
  });
  std::vector<std::size_t> dropped(lists.size(), 0);
  tbb::parallel_for(std::size_t(0), lists.size(), [&](std::size_t v) {
    VertexSenderList& l = lists[v];
    std::size_t out = 0;
    for (std::size_t i = 0; i < l.senders.size(); ++i) {
      if (!keep[v][i]) continue;
      l.senders[out] = l.senders[i];
      if (!l.variation.empty()) {
        l.variation[out] = l.variation[i];
        if (l.invisible[i]) l.variation[out].dV = glm::max(l.variation[out].dV, l.senders[i].Eu);
      }
      l.invisible[out++] = l.invisible[i];
    }
    dropped[v] = l.senders.size() - out;
    l.senders.resize(out);
    l.invisible.resize(out);
    if (!l.variation.empty()) l.variation.resize(out);
  });
  std::size_t total = 0;
  for (std::size_t d : dropped) total += d;
  return total;
}

}  // namespace thrifty::gather
