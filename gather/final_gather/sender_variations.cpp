#include "gather/final_gather/sender_variations.h"

#include <algorithm>

#include <glm/common.hpp>

#include "gather/image/cielab.h"
#include "lang/numerics/luminance.h"

namespace thrifty::gather {
namespace {

// The worst case of a total variation T around Bref: the darker side, and the brighter side to be safe.
float worst_delta_e(Lab ref, glm::vec3 Bref, glm::vec3 T, float k) {
  float darker = delta_e(ref, to_lab(k * glm::max(Bref - T, glm::vec3(0.0f))));
  return std::max(darker, delta_e(ref, to_lab(k * (Bref + T))));
}

}  // namespace

void mark_sampled_entries(std::span<VariationEntry> entries, glm::vec3 Bref, float k, float jnd) {
  std::sort(entries.begin(), entries.end(), [](const VariationEntry& p, const VariationEntry& q) {
    float yp = numerics::luminance(p.dB), yq = numerics::luminance(q.dB);
    if (yp != yq) return yp > yq;
    if (p.sender != q.sender) return p.sender < q.sender;
    return p.term < q.term;
  });
  // Paper 2.3: the total is summed in the sorted order and reduced from the largest, so the result does not
  // depend on the order the entries arrived in.
  glm::dvec3 T(0.0);
  for (const VariationEntry& e : entries) T += glm::dvec3(glm::max(e.dB, glm::vec3(0.0f)));
  std::size_t next = 0;
  auto has_variation = [](glm::vec3 d) { return d.x > 0.0f || d.y > 0.0f || d.z > 0.0f; };
  const Lab ref = to_lab(k * Bref);
  while (next < entries.size() && has_variation(entries[next].dB) && worst_delta_e(ref, Bref, glm::vec3(T), k) > jnd) {
    VariationEntry& e = entries[next++];
    e.sampled = true;
    T -= glm::dvec3(glm::max(e.dB, glm::vec3(0.0f)));
    T = glm::max(T, glm::dvec3(0.0));
  }
  for (std::size_t i = next; i < entries.size(); ++i) entries[i].sampled = false;
}

}  // namespace thrifty::gather
