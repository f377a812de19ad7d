#include "gather/final_gather/sender_sampler.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>

#include "gather/final_gather/sender_geometry.h"
#include "gather/final_gather/sobol_sequence.h"
#include "lang/numerics/luminance.h"
#include "lang/numerics/square_maps.h"
#include "solver/form_factor.h"

namespace thrifty::gather {
namespace {

constexpr float kShadowLength = 1.0f - 1e-4f;  // docs/gather.md G7: t_max = (1 - 1e-4) |y - x|

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

float sample_weight(std::uint32_t k, float N) {
  std::uint32_t n = sample_count(N);
  return k + 1 < n ? 1.0f : N - static_cast<float>(n - 1);
}

std::uint32_t sample_count(float N) { return std::max<std::uint32_t>(1, static_cast<std::uint32_t>(std::ceil(N))); }

SenderSampler::SenderSampler(const solver::Solution& solution, const solver::RayTracer& tracer, std::uint64_t seed)
    : solution_(solution), tracer_(tracer), seed_(seed), viewing_(!solution.closure.empty()),
      cdf_offset_(solution.nodes.size(), 0) {
  // docs/gather.md G7: a fixed power CDF per cluster, pdf = A_i Y(B_i) / sum_j A_j Y(B_j) over its members. Nested
  // clusters share ranges of cluster_members, so each keeps its own prefix (one shared array let every sub-cluster
  // overwrite its parents' entries, and a cluster's samples could all land on black members).
  std::size_t total = 0;
  for (std::size_t id = 0; id < solution.nodes.size(); ++id) {
    cdf_offset_[id] = total;
    if (solution.nodes[id].kind == solver::NodeKind::cluster) total += solution.nodes[id].member_count;
  }
  member_cdf_.assign(total, 0.0f);
  for (std::size_t id = 0; id < solution.nodes.size(); ++id) {
    const solver::Node& c = solution.nodes[id];
    if (c.kind != solver::NodeKind::cluster) continue;
    double sum = 0.0;
    for (std::uint32_t i = 0; i < c.member_count; ++i) {
      const solver::Node& m = solution.nodes[solution.triangle_root[solution.cluster_members[c.first_member + i]]];
      sum += static_cast<double>(m.area) * std::max(0.0f, numerics::luminance(m.B));
      member_cdf_[cdf_offset_[id] + i] = static_cast<float>(sum);
    }
  }
}

glm::vec3 SenderSampler::analytic_irradiance(solver::NodeId s, const ReceiverPoint& r) const {
  const solver::Node& node = solution_.nodes[s];
  if (node.kind == solver::NodeKind::cluster && cluster_opens_at(node, r.x, r.n))
    return opened_irradiance(solution_, s, r.x, r.n);
  return node.B * sender_form_factor(solution_, s, r.x, r.n);
}

bool SenderSampler::analytic(solver::NodeId s, const ReceiverPoint& r) const {
  const solver::Node& node = solution_.nodes[s];
  return node.kind == solver::NodeKind::surface || cluster_opens_at(node, r.x, r.n);
}

glm::vec3 SenderSampler::unoccluded_estimate(solver::NodeId s, const ReceiverPoint& r, float N) const {
  if (analytic(s, r)) return analytic_irradiance(s, r);
  SamplerScratch unused;  // no shadow rays asked for: nothing is kept
  return sampled_irradiance({s, N, true, false}, r, unused);
}

// docs/gather.md, "The part of a sender a point sees": Y(B) of the leaf under y over Y(B) of the surface node the
// sample was priced with (a surface sender, or a cluster's member triangle): the leaf may be brighter or darker
// than that mean, and the open samples say which parts this point sees.
float SenderSampler::seen_ratio(solver::NodeId surface, glm::vec3 y) const {
  if (surface == solver::kNoNode) return 1.0f;  // a sample that landed nowhere (a cluster of black members)
  const solver::Node& node = solution_.nodes[surface];
  const float Y = numerics::luminance(node.B);
  if (node.is_leaf() || !(Y > 0.0f)) return 1.0f;
  return numerics::luminance(solution_.nodes[solver::leaf_containing(solution_, surface, y)].B) / Y;
}

SenderSampler::Sample SenderSampler::sample(solver::NodeId s, const ScrambledSobol& sequence, std::uint32_t k,
                                            const ReceiverPoint& r) const {
  const solver::Node& node = solution_.nodes[s];
  glm::vec2 u = sequence.point(k);
  Sample out{};
  if (node.kind == solver::NodeKind::surface) {
    out.y = numerics::point_on_triangle(u, node.corner[0], node.corner[1], node.corner[2]);
    float G = solver::point_to_point_kernel(r.x, r.n, out.y, node.normal);
    out.contribution = node.B * (G * node.area);
    out.view = viewing_ ? G * node.area : 0.0f;
    out.weight = G;
    out.priced = s;
    return out;
  }
  // docs/gather.md G7: the first coordinate picks a member by power, its remainder places the point.
  std::span<const float> cdf(member_cdf_.data() + cdf_offset_[s], node.member_count);
  if (node.member_count == 0 || !(cdf.back() > 0.0f)) return out;
  std::uint32_t i = select_from_cdf(cdf, u.x);
  const solver::Node& m = solution_.nodes[solution_.triangle_root[solution_.cluster_members[node.first_member + i]]];
  float lo = i == 0 ? 0.0f : cdf[i - 1];
  float pdf = (cdf[i] - lo) / cdf.back() / m.area;
  out.y = numerics::point_on_triangle(u, m.corner[0], m.corner[1], m.corner[2]);
  float G = solver::point_to_point_kernel(r.x, r.n, out.y, m.normal);
  out.contribution = pdf > 0.0f ? m.B * (G / pdf) : glm::vec3(0.0f);
  out.weight = numerics::luminance(out.contribution);
  out.priced = solution_.triangle_root[solution_.cluster_members[node.first_member + i]];
  out.view = viewing_ && pdf > 0.0f ? G / pdf : 0.0f;
  return out;
}

void SenderSampler::add_shadow_ray(glm::vec3 y, float weight, float seen_Y, const ReceiverPoint& r,
                                   SamplerScratch& scratch) const {
  glm::vec3 from = r.x + tracer_.epsilon_at(r.x) * r.n;
  scratch.segments.push_back({from, from + kShadowLength * (y - from)});
  scratch.weights.push_back(weight);
  scratch.seen_Y.push_back(seen_Y);
}

void SenderSampler::add_shadow_rays(const SenderRequest& q, const ReceiverPoint& r, SamplerScratch& scratch) const {
  const ScrambledSobol sequence = sequence_of(q.sender);
  for (std::uint32_t k = 0, n = sample_count(q.N); k < n; ++k) {
    Sample smp = sample(q.sender, sequence, k, r);
    add_shadow_ray(smp.y, sample_weight(k, q.N) * smp.weight, seen_ratio(smp.priced, smp.y), r, scratch);
  }
}

// The power-sampled unoccluded irradiance of a cluster; with want_V the points are kept for the shadow rays, so a
// request that resamples both terms draws its samples once.
glm::vec3 SenderSampler::sampled_irradiance(const SenderRequest& q, const ReceiverPoint& r, SamplerScratch& scratch,
                                            float* view) const {
  glm::vec3 sum(0.0f);
  float view_sum = 0.0f;
  const ScrambledSobol sequence = sequence_of(q.sender);
  for (std::uint32_t k = 0, n = sample_count(q.N); k < n; ++k) {
    Sample smp = sample(q.sender, sequence, k, r);
    float w = sample_weight(k, q.N);
    sum += w * smp.contribution;
    view_sum += w * smp.view;
    if (q.want_V) {  // kept for the shadow rays; only they need the seen ratio
      scratch.points.push_back(smp.y);
      scratch.point_weights.push_back(w * smp.weight);
      scratch.point_seen.push_back(seen_ratio(smp.priced, smp.y));
    }
  }
  if (view) *view = view_sum / q.N;
  return sum / q.N;
}

void SenderSampler::estimate(std::span<const SenderRequest> requests, const ReceiverPoint& r,
                             std::span<SenderResult> out, SamplerScratch& scratch, SampleCounts& counts,
                             GatherTimers& timers) const {
  // Paper 2.4: the form-factor term, analytic for triangles, sampled for clusters.
  auto t0 = std::chrono::steady_clock::now();
  scratch.points.clear();
  scratch.point_weights.clear();
  scratch.point_seen.clear();
  scratch.kept.assign(requests.size() + 1, 0);
  for (std::size_t i = 0; i < requests.size(); ++i) {
    const SenderRequest& q = requests[i];
    out[i] = SenderResult{};
    scratch.kept[i] = static_cast<std::uint32_t>(scratch.points.size());
    if (!q.want_F) continue;
    if (analytic(q.sender, r)) {
      const solver::Node& s = solution_.nodes[q.sender];
      if (s.kind == solver::NodeKind::surface) {  // one form factor for both terms
        const float F = triangle_form_factor(s, r.x, r.n);
        out[i].Eu = s.B * F;
        if (viewing_) out[i].view = F;
      } else {
        out[i].Eu = opened_irradiance(solution_, q.sender, r.x, r.n);
        if (viewing_) out[i].view = opened_view(solution_, q.sender, r.x, r.n);
      }
      counts.form_factor += q.N;
      continue;
    }
    out[i].Eu = sampled_irradiance(q, r, scratch, &out[i].view);
    counts.form_factor += sample_count(q.N);
  }
  scratch.kept[requests.size()] = static_cast<std::uint32_t>(scratch.points.size());
  timers.form_factor += seconds_since(t0);
  // Paper 2.5: one batch of shadow rays for every sender whose visibility is resampled.
  t0 = std::chrono::steady_clock::now();
  scratch.segments.clear();
  scratch.weights.clear();
  scratch.seen_Y.clear();
  scratch.first.assign(requests.size() + 1, 0);
  for (std::size_t i = 0; i < requests.size(); ++i) {
    scratch.first[i] = static_cast<std::uint32_t>(scratch.segments.size());
    if (!requests[i].want_V) continue;
    if (scratch.kept[i] == scratch.kept[i + 1]) {
      add_shadow_rays(requests[i], r, scratch);
      continue;
    }
    for (std::uint32_t k = scratch.kept[i]; k < scratch.kept[i + 1]; ++k)
      add_shadow_ray(scratch.points[k], scratch.point_weights[k], scratch.point_seen[k], r, scratch);
  }
  scratch.first[requests.size()] = static_cast<std::uint32_t>(scratch.segments.size());
  scratch.blocked.assign(scratch.segments.size(), 0);
  if (!scratch.segments.empty()) tracer_.occluded(scratch.segments, scratch.blocked);
  counts.visibility += static_cast<double>(scratch.segments.size());
  for (std::size_t i = 0; i < requests.size(); ++i) {
    double all = 0.0, seen = 0.0, seen_Y = 0.0;
    for (std::uint32_t k = scratch.first[i]; k < scratch.first[i + 1]; ++k) {
      all += scratch.weights[k];
      if (!scratch.blocked[k]) seen += scratch.weights[k], seen_Y += scratch.weights[k] * scratch.seen_Y[k];
    }
    out[i].V_valid = all > 0.0;
    out[i].V = out[i].V_valid ? static_cast<float>(seen / all) : 0.0f;
    // docs/gather.md, "The part of a sender a point sees": the unoccluded term, priced with the means of the
    // sender (or of a cluster's members), scaled by the brightness of the leaves its open samples reach over them.
    if (requests[i].want_F && seen > 0.0) {
      out[i].seen = static_cast<float>(seen_Y / seen);
      out[i].Eu *= out[i].seen;
    }
  }
  timers.visibility += seconds_since(t0);
}

}  // namespace thrifty::gather
