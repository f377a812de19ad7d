#include "gather/final_gather/preparation.h"

#include <algorithm>

#include <glm/common.hpp>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include "gather/final_gather/leaf_links.h"
#include "gather/final_gather/oracle.h"
#include "lang/numerics/luminance.h"
#include "lang/scene/statistics.h"

namespace thrifty::gather {
namespace {

constexpr std::size_t kVertexChunk = 8192;  // vertices whose triangles' leaf links are held at once
constexpr float kVertexNudge = 1e-3f;       // fraction of the way from a vertex towards the centre of its fan

struct PassScratch {
  PointScratch point;
  GatherTimers timers;
};

const solver::Node& vertex_material(const solver::Solution& solution, const VertexAdjacency& adjacency,
                                    std::uint32_t v) {
  return solution.nodes[solution.leaf_mesh.element[adjacency.around(v)[0]]];
}

// Runs f(i) for i in [0, n) on the TBB pool; `done(k)` is told of each finished block of k items.
template <class F, class Done>
void for_each_index(std::size_t n, F&& f, Done&& done) {
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 64), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t i = r.begin(); i != r.end(); ++i) f(static_cast<std::uint32_t>(i));
    done(r.size());
  });
}

template <class F>
void for_each_index(std::size_t n, F&& f) {
  for_each_index(n, std::forward<F>(f), [](std::size_t) {});
}

}  // namespace

// The receiving point of a vertex: vertices are shared only inside one plane of one mesh, so any triangle
// around it gives the normal. The point is nudged a little into its fan: at a contact edge (a floor vertex on
// a wall) the wall's form factor jumps from its limit inside (about 1/2) to 0 exactly on the wall's plane.
ReceiverPoint vertex_point(const solver::Solution& solution, const VertexAdjacency& adjacency, std::uint32_t v) {
  const solver::LeafMesh& mesh = solution.leaf_mesh;
  ReceiverPoint r;
  r.x = mesh.positions[v];
  std::span<const std::uint32_t> around = adjacency.around(v);
  if (around.empty()) return r;
  glm::vec3 centre(0.0f);
  for (std::uint32_t t : around)
    for (int k = 0; k < 3; ++k) centre += mesh.positions[mesh.indices[3 * t + k]];
  centre /= static_cast<float>(3 * around.size());
  r.x += kVertexNudge * (centre - r.x);
  const solver::Node& e = solution.nodes[mesh.element[around[0]]];
  r.n = e.normal;
  return r;
}

// Only what the pixels use is prepared: lists at the corners of the seen triangles; the vertex pass and the
// classification where enough samples share a corner to repay it, plus the 1-ring for the vertex oracle (eq. 1, 2
// compare a vertex with its neighbours). A corner without a classification resamples every sender, like brute;
// the blend of paper 2.5 stays continuous across its edges.
VertexRoles assign_roles(const solver::LeafMesh& mesh, const VertexAdjacency& adjacency,
                         std::span<const std::uint32_t> samples, bool thrifty, bool vertex_oracle) {
  const std::size_t nt = mesh.triangle_count(), nv = adjacency.vertex_count();
  const bool all = samples.size() != nt;
  VertexRoles roles;
  roles.prepared.assign(nt, all ? 1 : 0);
  std::vector<float> shared(nv, all ? kMinVertexSamples : 0.0f);
  for (std::size_t t = 0; t < nt && !all; ++t) {
    roles.prepared[t] = samples[t] > 0 ? 1 : 0;
    for (int k = 0; k < 3; ++k) shared[mesh.indices[3 * t + k]] += static_cast<float>(samples[t]) / 3.0f;
  }
  std::vector<std::uint8_t>& needs = roles.needs;
  needs.assign(nv, 0);
  for (std::size_t t = 0; t < nt; ++t) {
    if (!roles.prepared[t]) continue;
    for (int k = 0; k < 3; ++k) {
      std::uint32_t v = mesh.indices[3 * t + k];
      needs[v] |= kList | kCorner;
      if (thrifty && shared[v] >= kMinVertexSamples) needs[v] |= kValues | kClasses;
    }
  }
  if (thrifty && vertex_oracle)
    for (std::uint32_t v = 0; v < nv; ++v)
      if (needs[v] & kClasses)
        for (std::uint32_t u : adjacency.ring(v)) needs[u] |= kList | kValues;
  for (std::uint32_t v = 0; v < nv; ++v) {
    if (needs[v] & kList) roles.listed.push_back(v);
    if (needs[v] & kValues) roles.valued.push_back(v);
    if (thrifty && (needs[v] & kCorner) && !(needs[v] & kClasses)) ++roles.resampled;
  }
  return roles;
}

// Paper 2.2, 2.4: links pushed to the leaves (F recomputed, visibility reused), then the sender lists and sample
// numbers per vertex. Chunks of vertices bound the memory of the pushed links; a triangle on a chunk border is
// pushed once per chunk it touches. A list depends on its vertex alone (the push is per triangle), so the lists a
// cache holds are copied and only the others pushed; which chunk a vertex falls in changes nothing. The link
// oracle's bounds and the shaft flags are read only at vertices with the vertex pass (the drop of invisible senders
// and the classification), so only the triangles around those get them (`full`).
SenderLists collect_sender_lists(const solver::Solution& solution, const VertexAdjacency& adjacency,
                                 std::span<const std::uint32_t> all_listed, int N, bool with_variation,
                                 scene::Progress& progress, bool with_shafts, SenderListCache* cache,
                                 std::span<const std::uint8_t> full) {
  SenderLists out;
  out.lists.resize(adjacency.vertex_count());
  const bool any_extras = with_variation || with_shafts;
  // Whether v's list needs its extras; a list made without extras is the same as one with them where none are
  // asked for at all.
  auto extras_at = [&](std::uint32_t v) { return !any_extras || full.empty() || full[v] != 0; };
  std::vector<std::uint32_t> missing;
  std::span<const std::uint32_t> listed = all_listed;
  if (cache) {
    cache->use_for(solution, adjacency.vertex_count(), N, with_variation, with_shafts);
    for (std::uint32_t v : all_listed)
      if (!cache->find(v, extras_at(v))) missing.push_back(v);
    for_each_index(all_listed.size(), [&](std::uint32_t i) {
      const std::uint32_t v = all_listed[i];
      if (const VertexSenderList* kept = cache->find(v, extras_at(v))) out.lists[v] = *kept;
    });
    out.reused = all_listed.size() - missing.size();
    listed = missing;
  }
  const std::size_t na = listed.size();
  for (std::size_t begin = 0; begin < na && !progress.cancelled(); begin += kVertexChunk) {
    const std::size_t end = std::min(na, begin + kVertexChunk);
    scene::Stopwatch push_clock;
    std::vector<std::uint32_t> triangles;
    for (std::size_t i = begin; i < end; ++i) {
      std::span<const std::uint32_t> around = adjacency.around(listed[i]);
      triangles.insert(triangles.end(), around.begin(), around.end());
    }
    std::sort(triangles.begin(), triangles.end());
    triangles.erase(std::unique(triangles.begin(), triangles.end()), triangles.end());
    // A triangle gets the extras if a vertex of this chunk that needs them lies around it.
    std::vector<std::uint8_t> extras;
    if (any_extras && !full.empty()) {
      extras.assign(triangles.size(), 0);
      for (std::size_t i = begin; i < end; ++i) {
        if (!extras_at(listed[i])) continue;
        for (std::uint32_t t : adjacency.around(listed[i]))
          extras[static_cast<std::size_t>(std::lower_bound(triangles.begin(), triangles.end(), t) - triangles.begin())] = 1;
      }
    }
    LeafLinkTable table = push_links_to_leaves(solution, std::move(triangles), with_variation, with_shafts, extras);
    out.leaf_links += table.link_count();
    out.push_seconds += push_clock.seconds();
    for_each_index(end - begin, [&](std::uint32_t i) {
      std::uint32_t v = listed[begin + i];
      out.lists[v] = collect_vertex_senders(solution, adjacency, table, v, N, with_variation, extras_at(v));
    });
    if (cache) {
      std::vector<std::uint8_t> kept_extras(end - begin);
      for (std::size_t i = begin; i < end; ++i) kept_extras[i - begin] = extras_at(listed[i]) ? 1 : 0;
      cache->keep_all(listed.subspan(begin, end - begin), out.lists, kept_extras);
    }
  }
  return out;
}

// Paper 2.4: the irradiance at each vertex from ceil(N_vs) fixed samples per sender.
VertexPassCosts vertex_irradiance(const solver::Solution& solution, const VertexAdjacency& adjacency,
                                  const SenderSampler& sampler, std::span<const std::uint32_t> valued,
                                  std::vector<VertexSenderList>& lists, scene::Progress& progress) {
  const std::size_t na = valued.size();
  std::vector<SampleCounts> counts(na);
  tbb::enumerable_thread_specific<PassScratch> local;
  progress.begin("gather vertices", na);
  for_each_index(na, [&](std::uint32_t slot) {
    if (progress.cancelled()) return;
    const std::uint32_t v = valued[slot];
    VertexSenderList& list = lists[v];
    PassScratch& ts = local.local();
    ts.point.requests.clear();
    for (const VertexSender& s : list.senders) ts.point.requests.push_back({s.sender, std::max(1.0f, s.N), true, true});
    ts.point.results.resize(list.senders.size());
    sampler.estimate(ts.point.requests, vertex_point(solution, adjacency, v), ts.point.results, ts.point.sampler,
                     counts[slot], ts.timers);
    for (std::size_t i = 0; i < list.senders.size(); ++i) {
      list.senders[i].Eu = ts.point.results[i].Eu;
      list.senders[i].view = ts.point.results[i].view;
      list.senders[i].seen = ts.point.results[i].seen;
      if (ts.point.results[i].V_valid) {
        list.senders[i].V = ts.point.results[i].V;
        list.invisible[i] = list.senders[i].V > 0.0f ? 0 : 1;
      }  // else keep the links' V and flag
    }
  }, [&](std::size_t k) { progress.advance(k); });
  progress.end();
  VertexPassCosts costs;
  for (const SampleCounts& c : counts) costs.shadow_rays += c.visibility;
  for (const PassScratch& ts : local)
    costs.threads.visibility += ts.timers.visibility, costs.threads.form_factor += ts.timers.form_factor;
  return costs;
}

// Paper 2.3: both oracles, then the colour test per vertex.
ClassShares classify_vertices(const solver::Solution& solution, const VertexAdjacency& adjacency,
                              const SenderSampler& sampler, std::span<const std::uint8_t> needs,
                              std::vector<VertexSenderList>& lists, const ClassifyParameters& parameters) {
  std::vector<std::uint32_t> every(lists.size());
  for (std::size_t v = 0; v < every.size(); ++v) every[v] = static_cast<std::uint32_t>(v);
  return apply_classes(needs, vertex_classes(solution, adjacency, sampler, needs, lists, parameters, every), lists);
}

std::vector<std::vector<std::uint8_t>> vertex_classes(const solver::Solution& solution,
                                                      const VertexAdjacency& adjacency, const SenderSampler& sampler,
                                                      std::span<const std::uint8_t> needs,
                                                      const std::vector<VertexSenderList>& lists,
                                                      const ClassifyParameters& parameters,
                                                      std::span<const std::uint32_t> vertices) {
  const std::size_t nv = lists.size();
  std::vector<std::vector<std::uint8_t>> classes(nv);
  for_each_index(vertices.size(), [&](std::uint32_t i) {
    const std::uint32_t v = vertices[i];
    const VertexSenderList& list = lists[v];
    if (!(needs[v] & kClasses) || list.senders.empty()) return;
    const solver::Node& m = vertex_material(solution, adjacency, v);
    std::vector<VariationEntry> entries;
    std::vector<glm::vec3> shaft_dV(list.senders.size(), glm::vec3(0.0f));
    glm::vec3 Bref;
    if (parameters.link_oracle) {
      link_oracle_entries(list.variation, m.rho, entries);
      // docs/gather.md, "Shadows between the vertices": the full swing of an occupied shaft where no link around v
      // is partial (a partial link's eq. 4 swing already stands).
      for (std::size_t i = 0; i < list.senders.size(); ++i) {
        const glm::vec3 dV = list.variation[i].dV;
        if (!(dV.x > 0.0f || dV.y > 0.0f || dV.z > 0.0f)) shaft_dV[i] = m.rho * list.variation[i].dV_shaft;
      }
      bool have = solution.leaf_mesh.vertex_B.size() == nv;
      Bref = have ? solution.leaf_mesh.vertex_B[v] : m.B;
    } else {
      std::span<const std::uint32_t> ring = adjacency.ring(v);
      std::vector<std::span<const VertexSender>> ring_lists;
      std::vector<ReceiverPoint> ring_points;
      for (std::uint32_t u : ring) {
        ring_lists.emplace_back(lists[u].senders);
        ring_points.push_back(vertex_point(solution, adjacency, u));
      }
      vertex_oracle_entries(solution, list.senders, m.rho, ring_lists, ring_points, sampler, entries, &shaft_dV);
      // docs/gather.md G5: the vertex radiosity is the reference in vertex mode.
      Bref = m.Be;
      for (const VertexSender& s : list.senders) Bref += m.rho * s.Eu * s.V;
    }
    // docs/gather.md, "Shadows between the vertices": the colour test with the measured variations, then with
    // the full swing of every occupied shaft. A V resampled only in the second is marked kShaftOnly: the point
    // shader then traces it only where the point's own shaft is occupied.
    std::vector<VertexSender> measured = list.senders;
    bool any_shaft = false;
    for (const glm::vec3& d : shaft_dV) any_shaft = any_shaft || d.x > 0.0f || d.y > 0.0f || d.z > 0.0f;
    std::vector<VariationEntry> swung = entries;
    classify_senders(measured, entries, Bref, parameters.display_scale, parameters.jnd);
    std::vector<VertexSender> copy = list.senders;
    if (any_shaft) {
      for (VariationEntry& e : swung)
        if (e.term == 1) e.dB = glm::max(e.dB, shaft_dV[e.sender]);
      classify_senders(copy, swung, Bref, parameters.display_scale, parameters.jnd);
    } else {
      copy = measured;
    }
    classes[v].resize(copy.size());
    for (std::size_t i = 0; i < copy.size(); ++i) {
      const bool only = (copy[i].classes & kSampleV) && !(measured[i].classes & kSampleV);
      classes[v][i] = copy[i].classes | (only ? kShaftOnly : 0);
    }
  });
  return classes;
}

ClassShares apply_classes(std::span<const std::uint8_t> needs, const std::vector<std::vector<std::uint8_t>>& classes,
                          std::vector<VertexSenderList>& lists) {
  const std::size_t nv = lists.size();
  double n_all = 0, n_F = 0, n_V = 0, pairs = 0, pairs_F = 0, pairs_V = 0;
  // The shader reads corners only; a corner without a classification resamples every sender.
  for (std::size_t v = 0; v < nv; ++v)
    for (std::size_t i = 0; (needs[v] & kCorner) && i < lists[v].senders.size(); ++i) {
      VertexSender& s = lists[v].senders[i];
      s.classes = (needs[v] & kClasses) ? classes[v][i] : kSampleF | kSampleV;
      n_all += s.N, pairs += 1;
      if (s.classes & kSampleF) n_F += s.N, pairs_F += 1;
      if (s.classes & kSampleV) n_V += s.N, pairs_V += 1;
    }
  ClassShares shares;
  shares.fraction_vis = n_all > 0 ? n_V / n_all : 0.0;
  shares.fraction_ff = n_all > 0 ? n_F / n_all : 0.0;
  shares.pairs_vis = pairs > 0 ? pairs_V / pairs : 0.0;
  shares.pairs_ff = pairs > 0 ? pairs_F / pairs : 0.0;
  return shares;
}

std::size_t flatten_lists(std::vector<VertexSenderList>& lists, bool thrifty, VertexData& data,
                          std::span<const float> reflecting) {
  const std::size_t nv = lists.size();
  std::size_t total = 0;
  for (const VertexSenderList& l : lists) total += l.senders.size();
  data.offsets.assign(nv + 1, 0);
  data.senders.reserve(total);
  data.interpolated.assign(nv, glm::vec3(0.0f));
  data.interpolated_share.assign(nv, 0.0f);
  data.interpolated_reflected.assign(nv, 0.0f);
  for (std::size_t v = 0; v < nv; ++v) {
    if (thrifty)
      for (const VertexSender& s : lists[v].senders) {
        if (s.classes != 0) continue;
        data.interpolated[v] += s.Eu * s.V;
        data.interpolated_share[v] += s.view * s.V;
        if (!reflecting.empty())
          data.interpolated_reflected[v] += numerics::luminance(s.Eu * s.V) * reflecting[s.sender];
      }
    data.senders.insert(data.senders.end(), lists[v].senders.begin(), lists[v].senders.end());
    data.offsets[v + 1] = static_cast<std::uint32_t>(data.senders.size());
    lists[v] = VertexSenderList{};
  }
  return total;
}

}  // namespace thrifty::gather
