#include "gather/oracle.h"

#include <algorithm>
#include <cmath>

#include <glm/common.hpp>

namespace thrifty::gather {
namespace {

void append_pair(std::vector<VariationEntry>& entries, std::uint32_t i, glm::vec3 dF, glm::vec3 dV) {
  entries.push_back({dF, i, 0, false});
  entries.push_back({dV, i, 1, false});
}

}  // namespace

void vertex_oracle_entries(std::span<const VertexSender> own, glm::vec3 rho,
                           std::span<const std::span<const VertexSender>> ring_lists,
                           std::span<const ReceiverPoint> ring_points, const SenderSampler& sampler,
                           std::vector<VariationEntry>& entries) {
  std::vector<float> max_dV(own.size(), 0.0f);
  std::vector<glm::vec3> max_dEu(own.size(), glm::vec3(0.0f));
  for (std::size_t u = 0; u < ring_lists.size(); ++u) {
    std::span<const VertexSender> other = ring_lists[u];
    std::size_t j = 0;
    // Both lists are sorted by sender: one merge matches senders across the neighbours (paper 2.3).
    for (std::size_t i = 0; i < own.size(); ++i) {
      while (j < other.size() && other[j].sender < own[i].sender) ++j;
      glm::vec3 Eu_u;
      float V_u;
      if (j < other.size() && other[j].sender == own[i].sender) {
        Eu_u = other[j].Eu;
        V_u = other[j].V;
      } else {
        Eu_u = sampler.analytic_irradiance(own[i].sender, ring_points[u]);
        V_u = 0.0f;
      }
      max_dV[i] = std::max(max_dV[i], std::fabs(own[i].V - V_u));
      max_dEu[i] = glm::max(max_dEu[i], glm::abs(own[i].Eu - Eu_u));
    }
  }
  for (std::size_t i = 0; i < own.size(); ++i) {
    glm::vec3 dV = rho * own[i].Eu * max_dV[i];   // eq. (1): form factor held at the vertex's value
    glm::vec3 dF = rho * max_dEu[i] * own[i].V;   // eq. (2): visibility held at the vertex's value
    append_pair(entries, static_cast<std::uint32_t>(i), dF, dV);
  }
}

void link_oracle_entries(std::span<const LinkVariation> variation, glm::vec3 rho,
                         std::vector<VariationEntry>& entries) {
  for (std::size_t i = 0; i < variation.size(); ++i)
    append_pair(entries, static_cast<std::uint32_t>(i), rho * variation[i].dF, rho * variation[i].dV);
}

void classify_senders(std::span<VertexSender> senders, std::span<VariationEntry> entries, glm::vec3 Bref,
                      float display_scale, float jnd) {
  mark_sampled_entries(entries, Bref, display_scale, jnd);
  for (VertexSender& s : senders) s.classes = 0;
  for (const VariationEntry& e : entries)
    if (e.sampled) senders[e.sender].classes |= e.term == 0 ? kSampleF : kSampleV;
}

}  // namespace thrifty::gather
