#include "gather/final_gather/final_gather.h"

#include <algorithm>
#include <chrono>

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include "gather/final_gather/leaf_links.h"
#include "gather/final_gather/oracle.h"
#include "gather/final_gather/point_shader.h"
#include "gather/final_gather/sender_sampler.h"
#include "gather/final_gather/vertex_senders.h"

namespace thrifty::gather {
namespace {

constexpr std::size_t kVertexChunk = 8192;  // vertices whose triangles' leaf links are held at once

// What a vertex needs (bits), by how the pixels use it: a sender list (every corner of a seen triangle), the vertex
// pass (a corner that many samples share, and the 1-ring the vertex oracle compares it with), a classification.
enum VertexNeeds : std::uint8_t { kList = 1, kValues = 2, kClasses = 4, kCorner = 8 };

// A corner earns the vertex pass (about N + |S| shadow rays, one brute point's worth) only if at least this many
// pixel samples share it (a sample on a triangle counts 1/3 for each corner); below, its senders are all resampled.
constexpr float kMinVertexSamples = 2.0f;

struct ThreadState {
  PointScratch point;
  GatherTimers timers;
  double rest = 0.0;
};

constexpr float kVertexNudge = 1e-3f;  // fraction of the way from a vertex towards the centre of its fan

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
  r.two_sided = e.double_sided;
  return r;
}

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

struct FinalGather::Impl {
  const solver::InputGeometry& geometry;
  const solver::Solution& solution;
  scene::Settings settings;
  bool brute;
  VertexAdjacency adjacency;
  SenderSampler sampler;
  VertexData data;
  PointShader shader;
  std::vector<std::uint8_t> needs;       // VertexNeeds bits per leaf-mesh vertex
  std::vector<std::uint32_t> listed;     // the vertices that need a list, ascending
  std::vector<std::uint32_t> valued;     // the vertices that get the vertex pass, ascending
  std::vector<std::uint8_t> prepared;    // per leaf-mesh triangle: its corners have lists
  mutable tbb::enumerable_thread_specific<ThreadState> threads;

  Impl(const solver::InputGeometry& g, const solver::Solution& s, const scene::Settings& st)
      : geometry(g), solution(s), settings(st), brute(st.gather.method == scene::GatherMethod::brute),
        adjacency(build_vertex_adjacency(s.leaf_mesh)), sampler(s, g.tracer, st.seed),
        shader(s.leaf_mesh, data, sampler, brute) {}

  void assign_needs(std::span<const std::uint32_t> samples, scene::Statistics& stats);
  void prepare(scene::Statistics& stats, scene::Progress& progress);
  std::vector<VertexSenderList> collect_lists(scene::Statistics& stats, scene::Progress& progress);
  void flatten(std::vector<VertexSenderList>& lists, scene::Statistics& stats);
  void vertex_irradiance(std::vector<VertexSenderList>& lists, scene::Statistics& stats, scene::Progress& progress);
  void classify(std::vector<VertexSenderList>& lists, scene::Statistics& stats);
};

// Only what the pixels use is prepared: lists at the corners of the seen triangles; the vertex pass and the
// classification where enough samples share a corner to repay it, plus the 1-ring for the vertex oracle (eq. 1, 2
// compare a vertex with its neighbours). A corner without a classification resamples every sender, like brute;
// the blend of paper 2.5 stays continuous across its edges.
void FinalGather::Impl::assign_needs(std::span<const std::uint32_t> samples, scene::Statistics& stats) {
  const solver::LeafMesh& mesh = solution.leaf_mesh;
  const std::size_t nt = mesh.triangle_count(), nv = adjacency.vertex_count();
  const bool all = samples.size() != nt;
  prepared.assign(nt, all ? 1 : 0);
  std::vector<float> shared(nv, all ? kMinVertexSamples : 0.0f);
  for (std::size_t t = 0; t < nt && !all; ++t) {
    prepared[t] = samples[t] > 0 ? 1 : 0;
    for (int k = 0; k < 3; ++k) shared[mesh.indices[3 * t + k]] += static_cast<float>(samples[t]) / 3.0f;
  }
  needs.assign(nv, 0);
  for (std::size_t t = 0; t < nt; ++t) {
    if (!prepared[t]) continue;
    for (int k = 0; k < 3; ++k) {
      std::uint32_t v = mesh.indices[3 * t + k];
      needs[v] |= kList | kCorner;
      if (!brute && shared[v] >= kMinVertexSamples) needs[v] |= kValues | kClasses;
    }
  }
  if (!brute && settings.gather.oracle == scene::Oracle::vertex)
    for (std::uint32_t v = 0; v < nv; ++v)
      if (needs[v] & kClasses)
        for (std::uint32_t u : adjacency.ring(v)) needs[u] |= kList | kValues;
  listed.clear();
  valued.clear();
  std::size_t resampled = 0;
  for (std::uint32_t v = 0; v < nv; ++v) {
    if (needs[v] & kList) listed.push_back(v);
    if (needs[v] & kValues) valued.push_back(v);
    if (!brute && (needs[v] & kCorner) && !(needs[v] & kClasses)) ++resampled;
  }
  stats.set("gather.vertices", static_cast<double>(nv));
  stats.set("gather.vertices_listed", static_cast<double>(listed.size()));
  stats.set("gather.vertices_prepared", static_cast<double>(valued.size()));
  stats.set("gather.vertices_resampled", static_cast<double>(resampled));
}

// Paper 2.2, 2.4: links pushed to the leaves (F recomputed, visibility reused), then the sender lists and sample
// numbers per vertex. Chunks of vertices bound the memory of the pushed links; a triangle on a chunk border is
// pushed once per chunk it touches.
std::vector<VertexSenderList> FinalGather::Impl::collect_lists(scene::Statistics& stats, scene::Progress& progress) {
  const std::size_t na = listed.size();
  const bool link_oracle = !brute && settings.gather.oracle == scene::Oracle::link;
  double push_seconds = 0.0;
  std::size_t leaf_links = 0;
  std::vector<VertexSenderList> lists(adjacency.vertex_count());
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
    LeafLinkTable table = push_links_to_leaves(solution, std::move(triangles), link_oracle);
    leaf_links += table.link_count();
    push_seconds += push_clock.seconds();
    for_each_index(end - begin, [&](std::uint32_t i) {
      std::uint32_t v = listed[begin + i];
      lists[v] = collect_vertex_senders(solution, adjacency, table, v, settings.gather.samples, link_oracle);
    });
  }
  stats.set("time.gather.push", push_seconds);
  stats.set("gather.leaf_links", static_cast<double>(leaf_links));
  return lists;
}

// The lists as one CSR array, each freed once copied so the two never coexist whole.
void FinalGather::Impl::flatten(std::vector<VertexSenderList>& lists, scene::Statistics& stats) {
  const std::size_t nv = lists.size();
  std::size_t total = 0;
  for (const VertexSenderList& l : lists) total += l.senders.size();
  data.offsets.assign(nv + 1, 0);
  data.senders.reserve(total);
  data.interpolated.assign(nv, glm::vec3(0.0f));
  for (std::size_t v = 0; v < nv; ++v) {
    if (!brute)
      for (const VertexSender& s : lists[v].senders)
        if (s.classes == 0) data.interpolated[v] += s.Eu * s.V;
    data.senders.insert(data.senders.end(), lists[v].senders.begin(), lists[v].senders.end());
    data.offsets[v + 1] = static_cast<std::uint32_t>(data.senders.size());
    lists[v] = VertexSenderList{};
  }
  const std::size_t na = listed.size();
  stats.set("gather.senders_per_vertex", na ? static_cast<double>(total) / na : 0.0);
}

void FinalGather::Impl::prepare(scene::Statistics& stats, scene::Progress& progress) {
  scene::Stopwatch vertex_clock;
  std::vector<VertexSenderList> lists = collect_lists(stats, progress);
  stats.set("time.gather.lists", vertex_clock.seconds() - stats.get("time.gather.push"));
  if (!brute) {
    scene::Stopwatch pass_clock;
    vertex_irradiance(lists, stats, progress);
    stats.set("time.gather.vertex_pass", pass_clock.seconds());
    // Paper 2.2 drops senders of zero visibility; here on the vertex pass's rays, not the links' (docs/gather.md).
    std::vector<std::uint8_t> measured(needs.size());
    for (std::size_t v = 0; v < needs.size(); ++v) measured[v] = (needs[v] & kValues) ? 1 : 0;
    std::size_t dropped = drop_invisible_senders(adjacency, lists, measured);
    stats.set("gather.dropped_invisible_senders", static_cast<double>(dropped));
  }
  stats.set("time.gather.vertex", vertex_clock.seconds() - stats.get("time.gather.push"));
  scene::Stopwatch classify_clock;
  if (!brute) classify(lists, stats);
  stats.set("time.gather.classify", classify_clock.seconds());
  flatten(lists, stats);
}

// Paper 2.4: the irradiance at each vertex from ceil(N_vs) fixed samples per sender.
void FinalGather::Impl::vertex_irradiance(std::vector<VertexSenderList>& lists, scene::Statistics& stats,
                                          scene::Progress& progress) {
  const std::size_t na = valued.size();
  std::vector<SampleCounts> counts(na);
  tbb::enumerable_thread_specific<ThreadState> local;
  progress.begin("gather vertices", na);
  for_each_index(na, [&](std::uint32_t slot) {
    if (progress.cancelled()) return;
    const std::uint32_t v = valued[slot];
    VertexSenderList& list = lists[v];
    ThreadState& ts = local.local();
    ts.point.requests.clear();
    for (const VertexSender& s : list.senders) ts.point.requests.push_back({s.sender, std::max(1.0f, s.N), true, true});
    ts.point.results.resize(list.senders.size());
    sampler.estimate(ts.point.requests, vertex_point(solution, adjacency, v), ts.point.results, ts.point.sampler,
                     counts[slot], ts.timers);
    for (std::size_t i = 0; i < list.senders.size(); ++i) {
      list.senders[i].Eu = ts.point.results[i].Eu;
      if (ts.point.results[i].V_valid) {
        list.senders[i].V = ts.point.results[i].V;
        list.invisible[i] = list.senders[i].V > 0.0f ? 0 : 1;
      }  // else keep the links' V and flag
    }
  }, [&](std::size_t k) { progress.advance(k); });
  progress.end();
  double rays = 0.0;
  for (const SampleCounts& c : counts) rays += c.visibility;
  stats.set("gather.vertex_shadow_rays", rays);
  GatherTimers spent;
  for (const ThreadState& ts : local) spent.visibility += ts.timers.visibility, spent.form_factor += ts.timers.form_factor;
  stats.set("time.gather.vertex_vis", spent.visibility);
  stats.set("time.gather.vertex_ff", spent.form_factor);
}

// Paper 2.3: both oracles, then the colour test per vertex.
void FinalGather::Impl::classify(std::vector<VertexSenderList>& lists, scene::Statistics& stats) {
  const std::size_t nv = lists.size();
  const bool link_oracle = settings.gather.oracle == scene::Oracle::link;
  const float k = static_cast<float>(settings.image.exposure / glm::pi<double>());
  const float jnd = static_cast<float>(settings.gather.jnd);
  std::vector<std::vector<std::uint8_t>> classes(nv);
  for_each_index(nv, [&](std::uint32_t v) {
    const VertexSenderList& list = lists[v];
    if (!(needs[v] & kClasses) || list.senders.empty()) return;
    const solver::Node& m = vertex_material(solution, adjacency, v);
    std::vector<VariationEntry> entries;
    glm::vec3 Bref;
    if (link_oracle) {
      link_oracle_entries(list.variation, m.rho, entries);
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
      vertex_oracle_entries(solution, list.senders, m.rho, ring_lists, ring_points, sampler, entries);
      // Algorithm.md 6.11: the vertex radiosity is the reference in vertex mode.
      Bref = m.Be;
      for (const VertexSender& s : list.senders) Bref += m.rho * s.Eu * s.V;
    }
    std::vector<VertexSender> copy = list.senders;
    classify_senders(copy, entries, Bref, k, jnd);
    classes[v].resize(copy.size());
    for (std::size_t i = 0; i < copy.size(); ++i) classes[v][i] = copy[i].classes;
  });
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
  stats.set("gather.fraction_vis_sampled", n_all > 0 ? n_V / n_all : 0.0);
  stats.set("gather.fraction_ff_sampled", n_all > 0 ? n_F / n_all : 0.0);
  stats.set("gather.pairs_vis_sampled", pairs > 0 ? pairs_V / pairs : 0.0);
  stats.set("gather.pairs_ff_sampled", pairs > 0 ? pairs_F / pairs : 0.0);
}

FinalGather::FinalGather(const solver::InputGeometry& geometry, const solver::Solution& solution,
                         const scene::Settings& settings, scene::Statistics& stats, scene::Progress& progress,
                         std::span<const std::uint32_t> samples)
    : impl_(std::make_unique<Impl>(geometry, solution, settings)) {
  impl_->assign_needs(samples, stats);
  impl_->prepare(stats, progress);
}

FinalGather::~FinalGather() = default;

glm::vec3 FinalGather::radiance(std::uint32_t triangle, float u, float v, glm::vec3 eye, SampleCounts& counts) const {
  auto t0 = std::chrono::steady_clock::now();
  const solver::Solution& s = impl_->solution;
  ThreadState& ts = impl_->threads.local();
  const glm::vec3 l(1.0f - u - v, u, v);
  const solver::LeafMesh& mesh = s.leaf_mesh;
  const solver::Node& e = s.nodes[mesh.element[triangle]];
  if (!impl_->prepared[triangle]) return e.B / glm::pi<float>();
  ReceiverPoint r;
  for (int i = 0; i < 3; ++i) r.x += l[i] * mesh.positions[mesh.indices[3 * triangle + i]];
  r.n = e.normal;
  r.two_sided = e.double_sided;
  const double before = ts.timers.visibility + ts.timers.form_factor;
  glm::vec3 E = impl_->shader.irradiance(triangle, l, r, counts, ts.timers, ts.point);
  // Emission is front-only; a double-sided surface seen from its back shows only what it reflects.
  glm::vec3 Be = e.double_sided && glm::dot(e.normal, eye - r.x) < 0.0f ? glm::vec3(0.0f) : e.Be;
  glm::vec3 B = Be + e.rho * E;
  double spent = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ts.rest += spent - (ts.timers.visibility + ts.timers.form_factor - before);
  return B / glm::pi<float>();
}

void FinalGather::report(scene::Statistics& stats) const {
  double vis = 0.0, ff = 0.0, rest = 0.0;
  for (const ThreadState& ts : impl_->threads) vis += ts.timers.visibility, ff += ts.timers.form_factor, rest += ts.rest;
  stats.set("time.gather.vis", vis);
  stats.set("time.gather.ff", ff);
  stats.set("time.gather.rest", rest);
}

}  // namespace thrifty::gather
