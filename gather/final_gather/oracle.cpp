#include "gather/final_gather/oracle.h"

#include <algorithm>
#include <cmath>

#include <glm/common.hpp>

#include "lang/numerics/luminance.h"

namespace thrifty::gather {
namespace {

void append_pair(std::vector<VariationEntry>& entries, std::uint32_t i, glm::vec3 dF, glm::vec3 dV) {
  entries.push_back({dF, i, 0, false});
  entries.push_back({dV, i, 1, false});
}

// The values a neighbour u holds for each of v's senders.
struct NeighbourValue {
  glm::vec3 Eu{0.0f};
  float V = 0.0f;
  int how = 0;  // 0: not held, 1: held as such, 2: held through descendants
  glm::vec3 seen{0.0f};
};

std::ptrdiff_t find_sender(std::span<const VertexSender> list, solver::NodeId s) {
  auto it = std::lower_bound(list.begin(), list.end(), s,
                             [](const VertexSender& e, solver::NodeId id) { return e.sender < id; });
  return it != list.end() && it->sender == s ? it - list.begin() : -1;
}

// Paper 2.3: the cost of the vertex oracle is in matching senders across neighbours. Both lists are sorted; a
// merge finds the exact matches, then unmatched entries of u are lifted to the sender of v that contains them.
void match_neighbour(const solver::Solution& solution, std::span<const VertexSender> own,
                     std::span<const VertexSender> other, const ReceiverPoint& p_u, const SenderSampler& sampler,
                     std::vector<NeighbourValue>& at_u) {
  std::fill(at_u.begin(), at_u.end(), NeighbourValue{});
  std::vector<char> matched(other.size(), 0);
  for (std::size_t i = 0, j = 0; i < own.size(); ++i) {
    while (j < other.size() && other[j].sender < own[i].sender) ++j;
    if (j < other.size() && other[j].sender == own[i].sender) {
      at_u[i] = {other[j].Eu, other[j].V, 1, glm::vec3(0.0f)};
      matched[j] = 1;
    }
  }
  for (std::size_t j = 0; j < other.size(); ++j) {
    if (matched[j]) continue;
    for (solver::NodeId a = solution.nodes[other[j].sender].parent; a != solver::kNoNode; a = solution.nodes[a].parent) {
      std::ptrdiff_t i = find_sender(own, a);
      if (i < 0) continue;
      at_u[i].how = 2;
      at_u[i].seen += other[j].Eu * other[j].V;
      break;
    }
  }
  for (std::size_t i = 0; i < own.size(); ++i) {
    NeighbourValue& n = at_u[i];
    if (n.how == 1) continue;
    n.Eu = sampler.unoccluded_estimate(own[i].sender, p_u, std::max(1.0f, own[i].N));
    if (n.how == 2) {
      float total = numerics::luminance(n.Eu);
      n.V = total > 0.0f ? std::min(1.0f, numerics::luminance(n.seen) / total) : 0.0f;
      continue;
    }
    n.V = 0.0f;  // dropped at u as invisible, unless u holds an ancestor
    for (solver::NodeId a = solution.nodes[own[i].sender].parent; a != solver::kNoNode; a = solution.nodes[a].parent) {
      std::ptrdiff_t j = find_sender(other, a);
      if (j < 0) continue;
      n.V = other[j].V;
      break;
    }
  }
}

}  // namespace

void vertex_oracle_entries(const solver::Solution& solution, std::span<const VertexSender> own, glm::vec3 rho,
                           std::span<const std::span<const VertexSender>> ring_lists,
                           std::span<const ReceiverPoint> ring_points, const SenderSampler& sampler,
                           std::vector<VariationEntry>& entries, std::vector<glm::vec3>* shaft_dV) {
  std::vector<float> max_dV(own.size(), 0.0f);
  if (shaft_dV) shaft_dV->clear();
  std::vector<glm::vec3> max_dEu(own.size(), glm::vec3(0.0f));
  std::vector<NeighbourValue> at_u(own.size());
  for (std::size_t u = 0; u < ring_lists.size(); ++u) {
    match_neighbour(solution, own, ring_lists[u], ring_points[u], sampler, at_u);
    for (std::size_t i = 0; i < own.size(); ++i) {
      max_dV[i] = std::max(max_dV[i], std::fabs(own[i].V - at_u[i].V));
      max_dEu[i] = glm::max(max_dEu[i], glm::abs(own[i].Eu - at_u[i].Eu));
    }
  }
  for (std::size_t i = 0; i < own.size(); ++i) {
    // docs/gather.md, "Shadows between the vertices": where v and its ring agree exactly, an occupied shaft from a
    // triangle around v may still hide a shadow that no vertex sees; its swing is the full one, as for a kept
    // invisible sender. Where they differ, the shadow reaches a vertex and eq. (1) measures it.
    const bool hidden = own[i].shaft && !(max_dV[i] > 0.0f);
    if (shaft_dV) shaft_dV->push_back(hidden ? rho * own[i].Eu : glm::vec3(0.0f));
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
