#include "gather/image/cielab.h"

#include <algorithm>
#include <cmath>

#include <glm/common.hpp>

namespace thrifty::gather {
namespace {

// D65 reference white in XYZ (algorithm.md 2.4).
constexpr float kXn = 0.9505f, kYn = 1.0f, kZn = 1.089f;
constexpr float kDelta = 6.0f / 29.0f;

float lab_f(float q) {
  if (q > kDelta * kDelta * kDelta) return std::cbrt(q);
  return q / (3.0f * kDelta * kDelta) + 4.0f / 29.0f;
}

// The worst case of a total variation T around Bref: the darker side, and the brighter side to be safe.
float worst_delta_e(Lab ref, glm::vec3 Bref, glm::vec3 T, float k) {
  float darker = delta_e(ref, to_lab(k * glm::max(Bref - T, glm::vec3(0.0f))));
  return std::max(darker, delta_e(ref, to_lab(k * (Bref + T))));
}

}  // namespace

float luminance(glm::vec3 c) { return 0.2126f * c.x + 0.7152f * c.y + 0.0722f * c.z; }

Lab to_lab(glm::vec3 rgb) {
  rgb = glm::max(rgb, glm::vec3(0.0f));
  float X = 0.4124f * rgb.x + 0.3576f * rgb.y + 0.1805f * rgb.z;
  float Y = 0.2126f * rgb.x + 0.7152f * rgb.y + 0.0722f * rgb.z;
  float Z = 0.0193f * rgb.x + 0.1192f * rgb.y + 0.9505f * rgb.z;
  float fx = lab_f(X / kXn), fy = lab_f(Y / kYn), fz = lab_f(Z / kZn);
  return {116.0f * fy - 16.0f, 500.0f * (fx - fy), 200.0f * (fy - fz)};
}

float delta_e(Lab p, Lab q) {
  float dL = p.L - q.L, da = p.a - q.a, db = p.b - q.b;
  return std::sqrt(dL * dL + da * da + db * db);
}

void mark_sampled_entries(std::span<VariationEntry> entries, glm::vec3 Bref, float k, float jnd) {
  std::sort(entries.begin(), entries.end(), [](const VariationEntry& p, const VariationEntry& q) {
    float yp = luminance(p.dB), yq = luminance(q.dB);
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
