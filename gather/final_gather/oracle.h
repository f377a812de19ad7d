#pragma once
/// The two oracles of the classification (paper 2.3; docs/gather.md G4), each giving per (vertex, sender) the
/// variation in exitance due to the form factor and to visibility, the other term held constant; then the colour
/// test decides which pairs are resampled. Pure functions over the vertex lists; thread-safe.
#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "gather/final_gather/sender_sampler.h"
#include "gather/final_gather/sender_variations.h"
#include "gather/final_gather/vertex_senders.h"

namespace thrifty::gather {

/// Paper eq. (1), (2): dV_vs = rho Eu_vs max_u |V_vs - V_us|, dF_vs = rho V_vs max_u |Eu_vs - Eu_us| (RGB, per
/// channel), over the 1-ring with their lists `ring_lists` and points `ring_points`. Senders are matched across
/// hierarchy levels: if u holds an ancestor a of s, V_us = V_ua; if it holds descendants, V_us is their visible
/// share of s's unoccluded irradiance; otherwise V_us = 0 (dropped as invisible there). Eu_us of a sender not held
/// as such by u is estimated at u without rays (analytic, or sampled for a cluster with v's N_vs). Appends one F
/// and one V entry per sender. `shaft_dV`, if given, gets per sender the V variation of a full swing,
/// rho Eu_vs, where `shaft` is set and v and its ring agree on V exactly, else 0 (docs/gather.md, "Shadows between
/// the vertices").
void vertex_oracle_entries(const solver::Solution& solution, std::span<const VertexSender> own, glm::vec3 rho,
                           std::span<const std::span<const VertexSender>> ring_lists,
                           std::span<const ReceiverPoint> ring_points, const SenderSampler& sampler,
                           std::vector<VariationEntry>& entries, std::vector<glm::vec3>* shaft_dV = nullptr);

/// Paper eq. (3), (4): dF = rho max_t B_s V_ts (Fmax - Fmin), dV = rho max_t B_s F_ts min(1, h_t / P_ts) for
/// partial links (the penumbra P of eq. 5 was applied when the links were pushed). Appends F and V entries.
void link_oracle_entries(std::span<const LinkVariation> variation, glm::vec3 rho,
                         std::vector<VariationEntry>& entries);

/// Paper 2.3 colour test: runs the sorted worst-case subtraction on `entries` against `Bref` and sets the class
/// bits of `senders` (entry.sender indexes it). `display_scale` is exposure / pi.
void classify_senders(std::span<VertexSender> senders, std::span<VariationEntry> entries, glm::vec3 Bref,
                      float display_scale, float jnd);

}  // namespace thrifty::gather
