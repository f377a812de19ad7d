#pragma once
/// Fixed samples on a sender and the estimators of its unoccluded irradiance and visibility at a point
/// (paper 2.4, 2.5; docs/gather.md G3, G6, G7). Sample k of sender s is always at the same spot, so a
/// real-valued count N_x can vary continuously: n = ceil(N_x) samples, the last weighted N_x - (n - 1).
/// Built once (cluster power CDFs); then const and thread-safe, with per-call scratch supplied by the caller.
#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "gather/final_gather/costs.h"
#include "gather/final_gather/sobol_sequence.h"
#include "lang/numerics/hash.h"
#include "solver/ray_tracer.h"
#include "solver/solution.h"

namespace thrifty::gather {

/// What to estimate for one sender at a point.
struct SenderRequest {
  solver::NodeId sender = solver::kNoNode;
  float N = 1.0f;        ///< real-valued sample count, >= 1
  bool want_F = false;   ///< estimate the unoccluded irradiance (F^S)
  bool want_V = false;   ///< estimate the visibility (V^S) with shadow rays
};

/// The estimates for one sender.
struct SenderResult {
  glm::vec3 Eu{0.0f};    ///< unoccluded irradiance B_s F^S (W/m^2 RGB), if asked for
  float V = 0.0f;        ///< form-factor-weighted visible fraction, if asked for and V_valid
  bool V_valid = false;  ///< false if no sample had any weight (then the caller interpolates V)
  float view = 0.0f;     ///< with the solution's closure and Eu asked for: the share of the point's view the sender
                         ///< fills, unoccluded (its F; docs/gather.md, "The closure at a point")
  float seen = 1.0f;     ///< the seen-part factor c that Eu carries, if V was traced as well (docs/gather.md, "The
                         ///< part of a sender a point sees"); 1 otherwise
};

/// Reusable buffers of one thread.
struct SamplerScratch {
  std::vector<solver::Segment> segments;
  std::vector<float> weights;
  std::vector<std::uint8_t> blocked;
  std::vector<std::uint32_t> first;
  std::vector<glm::vec3> points;         ///< sample points kept from the F estimate for the shadow rays
  std::vector<float> seen_Y;             ///< per shadow ray: seen_ratio() of its point
  std::vector<float> point_weights;      ///<   and their visibility weights
  std::vector<float> point_seen;         ///<   and their seen_ratio()
  std::vector<std::uint32_t> kept;       ///< request i's kept points are [kept[i], kept[i + 1])
};

class SenderSampler {
 public:
  /// Builds the power CDFs (A_i Y(B_i)) of every cluster over its member triangles. `seed` fixes all sequences.
  SenderSampler(const solver::Solution& solution, const solver::RayTracer& tracer, std::uint64_t seed);

  /// Unoccluded irradiance from the solution's geometry only: B_s times the analytic form factor for a
  /// triangle sender, the isotropic formula for a cluster, or the sum over its opened parts where it opens at
  /// r (opened_irradiance; docs/solver.md S1, S4).
  glm::vec3 analytic_irradiance(solver::NodeId s, const ReceiverPoint& r) const;

  /// True if the unoccluded irradiance of `s` at `r` is computed, not sampled: a triangle, or a cluster opened at
  /// r (cluster_opens_at: near r or across its horizon, where power samples of G / pdf vary too much).
  bool analytic(solver::NodeId s, const ReceiverPoint& r) const;

  /// Unoccluded irradiance estimate at `r` with N samples: analytic_irradiance where analytic(), else the same
  /// power-sampled estimate as estimate() for a cluster (no rays). Deterministic.
  glm::vec3 unoccluded_estimate(solver::NodeId s, const ReceiverPoint& r, float N) const;

  /// Estimates every request at `r`: F^S analytic where analytic() (counted as N form-factor samples,
  /// docs/gather.md G6), else sampled through the power CDF of the cluster; V^S as the ratio sum w G Vis / sum w G over
  /// one batch of shadow rays. `out` has the size of `requests`. Deterministic.
  void estimate(std::span<const SenderRequest> requests, const ReceiverPoint& r, std::span<SenderResult> out,
                SamplerScratch& scratch, SampleCounts& counts, GatherTimers& timers) const;

 private:
  struct Sample {
    glm::vec3 y;
    glm::vec3 contribution;  ///< B(y) G(x, y) / pdf(y) (W/m^2 RGB per unit weight)
    float view;              ///< G(x, y) / pdf(y): the same for the share of view (closure)
    float weight;            ///< its luminance share, the weight of the visibility ratio
    solver::NodeId priced = solver::kNoNode;  ///< the surface node whose B priced it (for seen_ratio)
  };
  Sample sample(solver::NodeId s, const ScrambledSobol& sequence, std::uint32_t k, const ReceiverPoint& r) const;
  float seen_ratio(solver::NodeId surface, glm::vec3 y) const;
  ScrambledSobol sequence_of(solver::NodeId s) const { return ScrambledSobol(numerics::hash_combine(seed_, s)); }
  void add_shadow_rays(const SenderRequest& q, const ReceiverPoint& r, SamplerScratch& scratch) const;
  void add_shadow_ray(glm::vec3 y, float weight, float seen_Y, const ReceiverPoint& r,
                      SamplerScratch& scratch) const;
  glm::vec3 sampled_irradiance(const SenderRequest& q, const ReceiverPoint& r, SamplerScratch& scratch,
                               float* view = nullptr) const;

  const solver::Solution& solution_;
  const solver::RayTracer& tracer_;
  std::uint64_t seed_;
  bool viewing_;                          ///< the solution has a closure: results carry their view
  std::vector<float> member_cdf_;         ///< per cluster, the inclusive power prefix over its members
  std::vector<std::size_t> cdf_offset_;   ///< per node: where its cluster's prefix starts in member_cdf_
};

/// Weight of sample k (0-based) of n = ceil(N) samples: 1, except N - (n - 1) for the last (paper 2.5).
float sample_weight(std::uint32_t k, float N);

/// ceil(N) for N >= 1; at least 1.
std::uint32_t sample_count(float N);

}  // namespace thrifty::gather
