#include "gather/final_gather/final_gather.h"

#include <chrono>
#include <stdexcept>

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>
#include <tbb/enumerable_thread_specific.h>

#include "gather/final_gather/leaf_links.h"
#include "gather/final_gather/point_shader.h"
#include "gather/final_gather/preparation.h"
#include "gather/final_gather/preparation_split.h"
#include "gather/final_gather/sender_sampler.h"
#include "gather/final_gather/vertex_senders.h"

namespace thrifty::gather {
namespace {

struct ThreadState {
  PointScratch point;
  GatherTimers timers;
  double rest = 0.0;
};

}  // namespace

struct FinalGather::Impl {
  const solver::InputGeometry& geometry;
  const solver::Solution& solution;
  scene::Settings settings;
  bool brute;
  VertexAdjacency adjacency;
  SenderSampler sampler;
  VertexData data;
  ShaftIndex shaft_index;  // the point shader's shaft tests (thrifty only)
  PointShader shader;
  VertexRoles roles;
  PreparationFigures figures;
  mutable tbb::enumerable_thread_specific<ThreadState> threads;

  Impl(const solver::InputGeometry& g, const solver::Solution& s, const scene::Settings& st)
      : geometry(g), solution(s), settings(st), brute(st.gather.method == scene::GatherMethod::brute),
        adjacency(build_vertex_adjacency(s.leaf_mesh)), sampler(s, g.tracer, st.seed),
        shaft_index(brute ? ShaftIndex{} : make_shaft_index(s)), shader(s.leaf_mesh, data, sampler, brute, &s, &shaft_index) {}

  void assign_roles_and_count(std::span<const std::uint32_t> samples);
  void prepare(std::span<const std::uint32_t> samples, scene::Progress& progress, SenderListCache* cache);
  void prepare_shared(std::span<const std::uint32_t> samples, scene::Progress& progress, SenderListCache* cache,
                      PreparationExchange& exchange);

  const SurfaceTextures* textures = nullptr;
};

// The vertices' roles from the pixel samples' counts of the whole image, and their figures.
void FinalGather::Impl::assign_roles_and_count(std::span<const std::uint32_t> samples) {
  const bool thrifty = !brute;
  const bool vertex_oracle = settings.gather.oracle == scene::Oracle::vertex;
  roles = assign_roles(solution.leaf_mesh, adjacency, samples, thrifty, vertex_oracle);
  figures.thrifty = thrifty;
  figures.vertices = static_cast<double>(adjacency.vertex_count());
  figures.vertices_listed = static_cast<double>(roles.listed.size());
  figures.vertices_prepared = static_cast<double>(roles.valued.size());
  figures.vertices_resampled = static_cast<double>(roles.resampled);
}

// The preparation's steps (preparation.h) in order: roles, lists (with the push), the vertex pass and the drop of
// invisible senders, the classification, the flat array. The figures are kept for the caller.
void FinalGather::Impl::prepare(std::span<const std::uint32_t> samples, scene::Progress& progress,
                                SenderListCache* cache) {
  assign_roles_and_count(samples);
  const bool thrifty = !brute;
  const bool vertex_oracle = settings.gather.oracle == scene::Oracle::vertex;

  // The vertices with the vertex pass: only their lists need the bounds and shaft flags.
  std::vector<std::uint8_t> measured(roles.needs.size());
  for (std::size_t v = 0; v < roles.needs.size(); ++v) measured[v] = (roles.needs[v] & kValues) ? 1 : 0;
  scene::Stopwatch vertex_clock;
  SenderLists listing = collect_sender_lists(solution, adjacency, roles.listed, settings.gather.samples,
                                             thrifty && !vertex_oracle, progress, thrifty, cache, measured);
  std::vector<VertexSenderList>& lists = listing.lists;
  figures.push_seconds = listing.push_seconds;
  figures.leaf_links = static_cast<double>(listing.leaf_links);
  figures.vertices_reused = static_cast<double>(listing.reused);
  figures.lists_seconds = vertex_clock.seconds() - figures.push_seconds;
  if (thrifty) {
    scene::Stopwatch pass_clock;
    VertexPassCosts pass = vertex_irradiance(solution, adjacency, sampler, roles.valued, lists, progress);
    figures.vertex_pass_seconds = pass_clock.seconds();
    figures.vertex_shadow_rays = pass.shadow_rays;
    figures.vertex_pass_threads = pass.threads;
    // Paper 2.2 drops senders of zero visibility; here on the vertex pass's rays, not the links' (docs/gather.md).
    figures.dropped_invisible_senders = static_cast<double>(drop_invisible_senders(adjacency, lists, measured));
  }
  figures.vertex_seconds = vertex_clock.seconds() - figures.push_seconds;

  scene::Stopwatch classify_clock;
  if (thrifty) {
    ClassifyParameters parameters{!vertex_oracle,
                                  static_cast<float>(settings.image.exposure / glm::pi<double>()),
                                  static_cast<float>(settings.gather.jnd)};
    ClassShares shares = classify_vertices(solution, adjacency, sampler, roles.needs, lists, parameters);
    figures.fraction_vis_sampled = shares.fraction_vis;
    figures.fraction_ff_sampled = shares.fraction_ff;
    figures.pairs_vis_sampled = shares.pairs_vis;
    figures.pairs_ff_sampled = shares.pairs_ff;
  }
  figures.classify_seconds = classify_clock.seconds();

  const std::size_t total = flatten_lists(lists, thrifty, data, solution.closure.reflecting);
  figures.senders_per_vertex = roles.listed.empty() ? 0.0 : static_cast<double>(total) / roles.listed.size();
}

// The same steps shared among the parts of `exchange` (preparation_split.h): this part's lists and vertex pass,
// the lists' exchange, the drop over every list, this part's classes, the classes' exchange, then the shares and
// the flat array over every vertex, as prepare() makes them.
void FinalGather::Impl::prepare_shared(std::span<const std::uint32_t> samples, scene::Progress& progress,
                                       SenderListCache* cache, PreparationExchange& exchange) {
  assign_roles_and_count(samples);
  const bool thrifty = !brute;
  const bool vertex_oracle = settings.gather.oracle == scene::Oracle::vertex;

  const int parts = exchange.parts(), me = exchange.part();
  const VertexSplit split = split_vertices(solution, adjacency, roles, settings.gather.samples, parts);
  std::vector<std::uint32_t> classified;
  if (thrifty)
    for (std::uint32_t v : roles.listed)
      if (roles.needs[v] & kClasses) classified.push_back(v);
  auto share = [&](std::span<const std::uint32_t> ids, int part) { return split.share(ids, part); };
  const std::vector<std::uint32_t> my_listed = share(roles.listed, me), my_classified = share(classified, me);
  const std::vector<std::uint32_t> my_valued = thrifty ? share(roles.valued, me) : std::vector<std::uint32_t>{};
  PartFigures mine;
  mine.vertices_listed = static_cast<double>(my_listed.size());
  mine.vertices_prepared = static_cast<double>(my_valued.size());
  mine.vertices_classified = static_cast<double>(my_classified.size());

  std::vector<std::uint8_t> measured(roles.needs.size());
  for (std::size_t v = 0; v < roles.needs.size(); ++v) measured[v] = (roles.needs[v] & kValues) ? 1 : 0;
  scene::Stopwatch share_clock, vertex_clock;
  SenderLists listing = collect_sender_lists(solution, adjacency, my_listed, settings.gather.samples,
                                             thrifty && !vertex_oracle, progress, thrifty, cache, measured);
  std::vector<VertexSenderList>& lists = listing.lists;
  figures.push_seconds = listing.push_seconds;
  figures.lists_seconds = vertex_clock.seconds() - figures.push_seconds;
  mine.leaf_links = static_cast<double>(listing.leaf_links);
  mine.vertices_reused = static_cast<double>(listing.reused);
  if (thrifty) {
    scene::Stopwatch pass_clock;
    VertexPassCosts pass = vertex_irradiance(solution, adjacency, sampler, my_valued, lists, progress);
    figures.vertex_pass_seconds = pass_clock.seconds();
    figures.vertex_pass_threads = pass.threads;
    mine.vertex_shadow_rays = pass.shadow_rays;
  }
  mine.seconds = share_clock.seconds();

  // Every part's lists, after their vertex pass; the variations stay with the part that classifies the vertex.
  scene::Stopwatch exchange_clock;
  std::vector<std::vector<std::uint8_t>> received = exchange.all_gather(encode_lists(me, my_listed, lists));
  mine.exchange_seconds = exchange_clock.seconds();
  if (received.size() != static_cast<std::size_t>(parts))
    throw std::runtime_error("the preparation's exchange returned another number of parts");
  std::vector<double> bytes(static_cast<std::size_t>(parts), 0.0);
  for (int p = 0; p < parts; ++p) {
    bytes[static_cast<std::size_t>(p)] = static_cast<double>(received[static_cast<std::size_t>(p)].size());
    if (p != me) decode_lists(received[static_cast<std::size_t>(p)], p, share(roles.listed, p), lists);
    received[static_cast<std::size_t>(p)] = {};
  }
  if (thrifty) {
    figures.dropped_invisible_senders = static_cast<double>(drop_invisible_senders(adjacency, lists, measured));
  }
  figures.vertex_seconds = vertex_clock.seconds() - figures.push_seconds - mine.exchange_seconds;

  scene::Stopwatch classify_clock;
  std::vector<std::vector<std::uint8_t>> classes(lists.size());
  ClassifyParameters parameters{!vertex_oracle, static_cast<float>(settings.image.exposure / glm::pi<double>()),
                                static_cast<float>(settings.gather.jnd)};
  if (thrifty) classes = vertex_classes(solution, adjacency, sampler, roles.needs, lists, parameters, my_classified);
  figures.classify_seconds = classify_clock.seconds();
  mine.seconds += figures.classify_seconds;

  exchange_clock = scene::Stopwatch();
  received = exchange.all_gather(encode_classes(me, my_classified, classes, mine));
  figures.exchange_seconds = mine.exchange_seconds + exchange_clock.seconds();
  if (received.size() != static_cast<std::size_t>(parts))
    throw std::runtime_error("the preparation's exchange returned another number of parts");
  figures.parts.assign(static_cast<std::size_t>(parts), PartFigures{});
  for (int p = 0; p < parts; ++p) {
    const std::vector<std::uint8_t>& b = received[static_cast<std::size_t>(p)];
    PartFigures& f = figures.parts[static_cast<std::size_t>(p)];
    f = p == me ? mine : decode_classes(b, p, share(classified, p), lists, classes);
    f.exchange_bytes = bytes[static_cast<std::size_t>(p)] + static_cast<double>(b.size());
    figures.exchange_bytes += f.exchange_bytes;
    // Counts summed in part order: the job's, as one process counts them (but the leaf links, which count a
    // triangle on a border between two parts' blocks once per part, as a border between chunks of the push).
    figures.leaf_links += f.leaf_links;
    figures.vertices_reused += f.vertices_reused;
    figures.vertex_shadow_rays += f.vertex_shadow_rays;
  }
  received = {};
  if (thrifty) {
    ClassShares shares = apply_classes(roles.needs, classes, lists);
    figures.fraction_vis_sampled = shares.fraction_vis;
    figures.fraction_ff_sampled = shares.fraction_ff;
    figures.pairs_vis_sampled = shares.pairs_vis;
    figures.pairs_ff_sampled = shares.pairs_ff;
  }
  classes = {};
  const std::size_t total = flatten_lists(lists, thrifty, data, solution.closure.reflecting);
  figures.senders_per_vertex = roles.listed.empty() ? 0.0 : static_cast<double>(total) / roles.listed.size();
}

FinalGather::FinalGather(const solver::InputGeometry& geometry, const solver::Solution& solution,
                         const scene::Settings& settings, scene::Progress& progress,
                         std::span<const std::uint32_t> samples, SenderListCache* lists,
                         const SurfaceTextures* textures, PreparationExchange* exchange)
    : impl_(std::make_unique<Impl>(geometry, solution, settings)) {
  impl_->textures = textures;
  if (exchange && exchange->parts() > 1)
    impl_->prepare_shared(samples, progress, lists, *exchange);
  else
    impl_->prepare(samples, progress, lists);
}

FinalGather::~FinalGather() = default;

glm::vec3 FinalGather::radiance(std::uint32_t triangle, float u, float v, SampleCounts& counts) const {
  auto t0 = std::chrono::steady_clock::now();
  const solver::Solution& s = impl_->solution;
  ThreadState& ts = impl_->threads.local();
  const glm::vec3 l(1.0f - u - v, u, v);
  const solver::LeafMesh& mesh = s.leaf_mesh;
  const solver::Node& e = s.nodes[mesh.element[triangle]];
  if (!impl_->roles.prepared[triangle]) return e.B / glm::pi<float>();
  ReceiverPoint r;
  for (int i = 0; i < 3; ++i) r.x += l[i] * mesh.positions[mesh.indices[3 * triangle + i]];
  r.n = e.normal;
  const double before = ts.timers.visibility + ts.timers.form_factor;
  glm::vec3 E = impl_->shader.irradiance(triangle, l, r, counts, ts.timers, ts.point);
  // The texture's reflectance at the point where there is one (the solution reflected its mean).
  const glm::vec3 rho = impl_->textures ? impl_->textures->rho(e.input_triangle, r.x, e.rho) : e.rho;
  const glm::vec3 Be = impl_->textures ? impl_->textures->Be(e.input_triangle, r.x, e.Be) : e.Be;
  glm::vec3 B = Be + rho * E;
  double spent = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ts.rest += spent - (ts.timers.visibility + ts.timers.form_factor - before);
  return B / glm::pi<float>();
}

const PreparationFigures& FinalGather::preparation() const { return impl_->figures; }

PointTimes FinalGather::point_times() const {
  PointTimes t;
  for (const ThreadState& ts : impl_->threads)
    t.visibility += ts.timers.visibility, t.form_factor += ts.timers.form_factor, t.rest += ts.rest;
  return t;
}

void add_to_statistics(const PreparationFigures& f, scene::Statistics& stats) {
  stats.set("gather.vertices", f.vertices);
  stats.set("gather.vertices_listed", f.vertices_listed);
  stats.set("gather.vertices_prepared", f.vertices_prepared);
  stats.set("gather.vertices_resampled", f.vertices_resampled);
  stats.set("gather.vertices_reused", f.vertices_reused);
  stats.set("time.gather.push", f.push_seconds);
  stats.set("gather.leaf_links", f.leaf_links);
  stats.set("time.gather.lists", f.lists_seconds);
  if (f.thrifty) {
    stats.set("gather.vertex_shadow_rays", f.vertex_shadow_rays);
    stats.set("time.gather.vertex_vis", f.vertex_pass_threads.visibility);
    stats.set("time.gather.vertex_ff", f.vertex_pass_threads.form_factor);
    stats.set("time.gather.vertex_pass", f.vertex_pass_seconds);
    stats.set("gather.dropped_invisible_senders", f.dropped_invisible_senders);
  }
  stats.set("time.gather.vertex", f.vertex_seconds);
  if (f.thrifty) {
    stats.set("gather.fraction_vis_sampled", f.fraction_vis_sampled);
    stats.set("gather.fraction_ff_sampled", f.fraction_ff_sampled);
    stats.set("gather.pairs_vis_sampled", f.pairs_vis_sampled);
    stats.set("gather.pairs_ff_sampled", f.pairs_ff_sampled);
  }
  stats.set("time.gather.classify", f.classify_seconds);
  stats.set("gather.senders_per_vertex", f.senders_per_vertex);
}

void add_to_statistics(const PointTimes& t, scene::Statistics& stats) {
  stats.set("time.gather.vis", t.visibility);
  stats.set("time.gather.ff", t.form_factor);
  stats.set("time.gather.rest", t.rest);
}

}  // namespace thrifty::gather
