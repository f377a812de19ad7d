#include "solver/visibility.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace thrifty::solver {
namespace {

std::uint64_t mix(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

// A tiny counter-based stream: every draw is a hash of (key, counter).
class Stream {
 public:
  explicit Stream(std::uint64_t key) : key_(key) {}
  float uniform() { return static_cast<float>(mix(key_ + counter_++) >> 40) * 0x1.0p-24f; }
  std::uint32_t below(std::uint32_t n) { return static_cast<std::uint32_t>((mix(key_ + counter_++) >> 32) % n); }

 private:
  std::uint64_t key_;
  std::uint64_t counter_ = 0;
};

struct SurfacePoint {
  glm::vec3 p;
  glm::vec3 n;
  bool double_sided;
};

// Heitz (2019) low-distortion map of the unit square onto a triangle; it keeps strata compact.
glm::vec3 on_triangle(const glm::vec3 (&c)[3], float u, float v) {
  float b1, b2;
  if (v > u) {
    b1 = 0.5f * u;
    b2 = v - b1;
  } else {
    b2 = 0.5f * v;
    b1 = u - b2;
  }
  return c[0] + b1 * (c[1] - c[0]) + b2 * (c[2] - c[0]);
}

SurfacePoint sample_node(const SolverState& state, NodeId id, float u, float v) {
  const Node& node = state.solution.nodes[id];
  if (node.kind == NodeKind::surface) return {on_triangle(node.corner, u, v), node.normal, node.double_sided};
  // A cluster end: choose a member triangle by area with u, then reuse the remainder of u inside it.
  const std::vector<double>& cdf = state.member_cdf;
  const double lo = cdf[node.first_member], hi = cdf[node.first_member + node.member_count];
  const double target = lo + u * (hi - lo);
  auto begin = cdf.begin() + node.first_member + 1, end = cdf.begin() + node.first_member + node.member_count;
  std::size_t k = static_cast<std::size_t>(std::upper_bound(begin, end, target) - cdf.begin()) - 1;
  double width = cdf[k + 1] - cdf[k];
  float rest = width > 0.0 ? static_cast<float>(std::clamp((target - cdf[k]) / width, 0.0, 0.99999994)) : 0.5f;
  const InputTriangle& t = state.geometry.triangles[state.solution.cluster_members[k]];
  return {on_triangle(t.p, rest, v), t.normal, t.double_sided};
}

// Latin-hypercube strata in the unit square: u stratified in order, v through a hashed permutation.
void stratify(Stream& stream, int n, float* u, float* v) {
  std::uint32_t perm[kMaxShadowRays];
  for (int i = 0; i < n; ++i) perm[i] = static_cast<std::uint32_t>(i);
  for (int i = n - 1; i > 0; --i) std::swap(perm[i], perm[stream.below(static_cast<std::uint32_t>(i + 1))]);
  for (int i = 0; i < n; ++i) {
    u[i] = std::min((static_cast<float>(i) + stream.uniform()) / static_cast<float>(n), 0.99999994f);
    v[i] = std::min((static_cast<float>(perm[i]) + stream.uniform()) / static_cast<float>(n), 0.99999994f);
  }
}

bool faces(const SurfacePoint& a, glm::vec3 other) {
  return a.double_sided || glm::dot(a.n, other - a.p) > 0.0f;
}

// The link's sample pairs that face each other, receiver point first. Returns their number.
int facing_pairs(const SolverState& state, NodeId r, NodeId s, Segment* out) {
  const int n = std::clamp(state.settings.shadow_rays, 1, kMaxShadowRays);
  Stream stream(mix(mix(state.seed) ^ (static_cast<std::uint64_t>(r) << 32 | s)));
  float ur[kMaxShadowRays], vr[kMaxShadowRays], us[kMaxShadowRays], vs[kMaxShadowRays];
  stratify(stream, n, ur, vr);
  stratify(stream, n, us, vs);
  int count = 0;
  for (int i = 0; i < n; ++i) {
    SurfacePoint x = sample_node(state, r, ur[i], vr[i]);
    SurfacePoint y = sample_node(state, s, us[i], vs[i]);
    if (faces(x, y.p) && faces(y, x.p)) out[count++] = {x.p, y.p};
  }
  return count;
}

}  // namespace

VisibilityEstimate estimate_visibility(const SolverState& state, NodeId r, NodeId s) {
  Segment segments[kMaxShadowRays];
  std::uint8_t blocked[kMaxShadowRays];
  VisibilityEstimate e;
  int count = facing_pairs(state, r, s, segments);
  if (count == 0) return e;
  state.geometry.tracer.occluded(std::span<const Segment>(segments, count), std::span<std::uint8_t>(blocked, count));
  int open = 0;
  for (int i = 0; i < count; ++i) open += blocked[i] ? 0 : 1;
  e.V = static_cast<float>(open) / static_cast<float>(count);
  e.partial = open > 0 && open < count;
  e.rays = static_cast<std::uint32_t>(count);
  return e;
}

BlockerEstimate nearest_blocker(const SolverState& state, NodeId r, NodeId s) {
  Segment segments[kMaxShadowRays];
  BlockerEstimate e;
  int count = facing_pairs(state, r, s, segments);
  float best = std::numeric_limits<float>::infinity();
  for (int i = 0; i < count; ++i) {
    // The segment runs receiver -> sender; the tracer starts at its `to` end, so pass the sender as `from`.
    Hit hit = state.geometry.tracer.nearest_blocker_to_end(segments[i].to, segments[i].from);
    ++e.rays;
    if (!hit.valid) continue;
    glm::vec3 d = segments[i].to - segments[i].from;
    float dist = hit.t * glm::length(d);
    if (dist < best) {
      best = dist;
      e.valid = true;
      e.point = segments[i].from + hit.t * d;
    }
  }
  return e;
}

}  // namespace thrifty::solver
