#include "solver/visibility.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include <glm/geometric.hpp>
#include <tbb/parallel_for.h>

#include "lang/numerics/counter_stream.h"
#include "lang/numerics/hash.h"
#include "lang/numerics/square_maps.h"

namespace thrifty::solver {
namespace {

// One splitmix64 step: the finaliser of x advanced by the golden gamma.
std::uint64_t mix(std::uint64_t x) { return numerics::splitmix64_finalise(x + numerics::kGoldenGamma); }

// The kernel's counter-based stream: draw k of a link is mix(key + k).
struct Stream : numerics::CounterStream {
  explicit Stream(std::uint64_t key) : CounterStream(key + numerics::kGoldenGamma, 1, 0) {}
};

struct SurfacePoint {
  glm::vec3 p;
  glm::vec3 n;
  std::uint32_t triangle = 0;  ///< the input triangle it lies on
};

// Heitz (2019) low-distortion map of the unit square onto a triangle; it keeps strata compact.
glm::vec3 on_triangle(const glm::vec3 (&c)[3], float u, float v) {
  return numerics::point_on_triangle({u, v}, c[0], c[1], c[2]);
}

// How far a sample point on triangle c (lying on input triangle `triangle`) is pulled towards its centroid, so
// that it lies a few epsilons inside every edge. A segment to a point on an edge where another face meets the
// triangle (the inside of a box's wall at its corner, seen from outside) crosses that face within the epsilon the
// tracer trims at the segment's ends, and so passed through the wall: a lamp inside a closed box lit the floor
// outside. The epsilon is the tracer's largest over the triangle (epsilon_on), which bounds its trim at any point.
struct Inset {
  glm::vec3 centre;
  float pull = 0.0f;

  Inset(const SolverState& state, const glm::vec3 (&c)[3], std::uint32_t triangle)
      : centre((c[0] + c[1] + c[2]) / 3.0f) {
    const float reach =
        std::max({glm::length(c[0] - centre), glm::length(c[1] - centre), glm::length(c[2] - centre)});
    const float epsilon = state.geometry.tracer.epsilon_on(c, triangle);
    pull = reach > 0.0f ? std::clamp(16.0f * epsilon / reach, 1e-4f, 0.05f) : 0.0f;
  }
  // A member's, with the pull computed once for it (MemberSample).
  explicit Inset(const MemberSample& m) : centre((m.p[0] + m.p[1] + m.p[2]) / 3.0f), pull(m.pull) {}

  glm::vec3 point(const glm::vec3 (&c)[3], float u, float v) const {
    const glm::vec3 p = on_triangle(c, u, v);
    return centre + (1.0f - pull) * (p - centre);
  }
};

// One end of a link, prepared once for all its samples: a surface end's inset is the same for every one of them
// (computing it per sample was the largest single cost of the visibility, docs/performance.md).
struct End {
  const Node& node;
  std::optional<Inset> inset;  ///< a surface end's

  End(const SolverState& state, NodeId id) : node(state.solution.nodes[id]) {
    if (node.kind == NodeKind::surface) inset.emplace(state, node.corner, node.input_triangle);
  }
};

SurfacePoint sample_node(const SolverState& state, const End& end, float u, float v) {
  const Node& node = end.node;
  if (node.kind == NodeKind::surface) return {end.inset->point(node.corner, u, v), node.normal, node.input_triangle};
  // A cluster end: choose a member triangle by area with u, then reuse the remainder of u inside it.
  const std::vector<double>& cdf = state.member_cdf;
  const double lo = cdf[node.first_member], hi = cdf[node.first_member + node.member_count];
  const double target = lo + u * (hi - lo);
  auto begin = cdf.begin() + node.first_member + 1, end_it = cdf.begin() + node.first_member + node.member_count;
  std::size_t k = static_cast<std::size_t>(std::upper_bound(begin, end_it, target) - cdf.begin()) - 1;
  double width = cdf[k + 1] - cdf[k];
  float rest = width > 0.0 ? static_cast<float>(std::clamp((target - cdf[k]) / width, 0.0, 0.99999994)) : 0.5f;
  if (!state.member_samples.empty()) {
    const MemberSample& m = state.member_samples[k];
    return {Inset(m).point(m.p, rest, v), m.normal, m.triangle};
  }
  const std::uint32_t triangle = state.solution.cluster_members[k];
  const InputTriangle& t = state.geometry.triangles[triangle];
  return {Inset(state, t.p, triangle).point(t.p, rest, v), t.normal, triangle};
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
  return glm::dot(a.n, other - a.p) > 0.0f;
}

// The centroid of the part of triangle c in front of the plane (p, n), if that part has area.
bool front_centroid(const glm::vec3 (&c)[3], glm::vec3 p, glm::vec3 n, glm::vec3& out) {
  glm::vec3 poly[4];
  int count = 0;
  for (int i = 0; i < 3; ++i) {
    const glm::vec3 a = c[i], b = c[(i + 1) % 3];
    const float ha = glm::dot(n, a - p), hb = glm::dot(n, b - p);
    if (ha > 0.0f) poly[count++] = a;
    if ((ha > 0.0f) != (hb > 0.0f)) poly[count++] = a + (ha / (ha - hb)) * (b - a);
  }
  if (count < 3) return false;
  out = glm::vec3(0.0f);
  for (int i = 0; i < count; ++i) out += poly[i];
  out /= static_cast<float>(count);
  return true;
}

// A flat piece of one end of a link.
struct Facet {
  glm::vec3 corner[3];
  glm::vec3 normal;
  std::uint32_t triangle;  ///< the input triangle it lies on
};

// The end itself if it is a surface; for a cluster, the member input triangle that faces `toward` most.
Facet facing_facet(const SolverState& state, NodeId id, glm::vec3 toward) {
  const Node& node = state.solution.nodes[id];
  if (node.kind == NodeKind::surface)
    return {{node.corner[0], node.corner[1], node.corner[2]}, node.normal, node.input_triangle};
  const InputTriangle* best = nullptr;
  std::uint32_t best_index = kNoTriangle;
  float best_cos = -2.0f;
  for (std::uint32_t k = 0; k < node.member_count; ++k) {
    const std::uint32_t index = state.solution.cluster_members[node.first_member + k];
    const InputTriangle& t = state.geometry.triangles[index];
    glm::vec3 d = toward - (t.p[0] + t.p[1] + t.p[2]) / 3.0f;
    float len = glm::length(d);
    float c = len > 0.0f ? glm::dot(t.normal, d) / len : -1.0f;
    if (c > best_cos) best_cos = c, best = &t, best_index = index;
  }
  return {{best->p[0], best->p[1], best->p[2]}, best->normal, best_index};
}

// Two ends whose stratified pairs all miss each other's front can still exchange light through the parts that
// face (a sphere's facets with a light low on their horizon: F > 0, yet V was 0 for want of a pair, and the
// gather dropped the light there). The pair then joins the centroids of those parts of the two facets that face
// each other most (a cluster's best-facing member).
bool fallback_pair(const SolverState& state, NodeId r, NodeId s, Segment& out) {
  const Node& rn = state.solution.nodes[r];
  const Node& sn = state.solution.nodes[s];
  if (rn.kind == NodeKind::cluster && rn.member_count == 0) return false;
  if (sn.kind == NodeKind::cluster && sn.member_count == 0) return false;
  const Facet a = facing_facet(state, r, sn.centroid), b = facing_facet(state, s, rn.centroid);
  glm::vec3 x = (a.corner[0] + a.corner[1] + a.corner[2]) / 3.0f, y = (b.corner[0] + b.corner[1] + b.corner[2]) / 3.0f;
  if (!front_centroid(a.corner, b.corner[0], b.normal, x)) return false;
  if (!front_centroid(b.corner, a.corner[0], a.normal, y)) return false;
  const SurfacePoint px{x, a.normal}, py{y, b.normal};
  if (!faces(px, y) || !faces(py, x)) return false;
  out = {x, y, a.triangle, b.triangle};
  return true;
}

// How many of a link's sample pairs are traced first when the caller needs only to know whether it is partial.
constexpr int kFirstRays = 4;

// The point-to-point form-factor kernel cos cos / d^2 of a facing pair (without the 1 / pi), the weight of the
// pair in the visibility estimate.
float kernel(const SurfacePoint& x, const SurfacePoint& y) {
  glm::vec3 d = y.p - x.p;
  float d2 = glm::dot(d, d);
  if (!(d2 > 0.0f)) return 0.0f;
  float c = std::fabs(glm::dot(x.n, d) * glm::dot(y.n, d));
  return c / (d2 * d2);
}

// The link's sample pairs that face each other, receiver point first, with each pair's kernel and (if asked)
// the input triangle of its sender point. Returns their number.
int facing_pairs(const SolverState& state, NodeId r, NodeId s, Segment* out, float* weight,
                 std::uint32_t* sender_triangle = nullptr) {
  const int n = std::clamp(state.settings.shadow_rays, 1, kMaxShadowRays);
  Stream stream(mix(mix(state.seed) ^ (static_cast<std::uint64_t>(r) << 32 | s)));
  float ur[kMaxShadowRays], vr[kMaxShadowRays], us[kMaxShadowRays], vs[kMaxShadowRays];
  stratify(stream, n, ur, vr);
  stratify(stream, n, us, vs);
  const End receiver(state, r), sender(state, s);
  int count = 0;
  for (int i = 0; i < n; ++i) {
    SurfacePoint x = sample_node(state, receiver, ur[i], vr[i]);
    SurfacePoint y = sample_node(state, sender, us[i], vs[i]);
    if (!faces(x, y.p) || !faces(y, x.p)) continue;
    weight[count] = kernel(x, y);
    if (sender_triangle) sender_triangle[count] = y.triangle;
    out[count++] = {x.p, y.p, x.triangle, y.triangle};
  }
  // The fallback pair's sender point has no triangle recorded: open_sender_points reports none for it.
  if (count == 0 && fallback_pair(state, r, s, out[0])) weight[count++] = 1.0f;
  return count;
}

}  // namespace

void prepare_member_samples(SolverState& state) {
  const std::vector<std::uint32_t>& members = state.solution.cluster_members;
  state.member_samples.resize(members.size());
  tbb::parallel_for(std::size_t(0), members.size(), [&](std::size_t k) {
    const InputTriangle& t = state.geometry.triangles[members[k]];
    MemberSample& m = state.member_samples[k];
    std::copy(t.p, t.p + 3, m.p);
    m.normal = t.normal;
    m.pull = Inset(state, t.p, members[k]).pull;
    m.triangle = members[k];
  });
}

VisibilityEstimate estimate_visibility(const SolverState& state, NodeId r, NodeId s, bool stop_when_partial) {
  Segment segments[kMaxShadowRays];
  std::uint8_t blocked[kMaxShadowRays];
  float weight[kMaxShadowRays];
  VisibilityEstimate e;
  int count = facing_pairs(state, r, s, segments, weight);
  if (count == 0) return e;
  const RayTracer& tracer = state.geometry.tracer;
  if (stop_when_partial && count > kFirstRays) {
    // A spread subset first (every count / kFirstRays-th pair, across the receiver's u strata): a link that shows
    // an open and a blocked pair among them is partial, whatever the others show, and the caller only needs that.
    Segment first[kFirstRays];
    std::uint8_t first_blocked[kFirstRays];
    int index[kFirstRays];
    for (int k = 0; k < kFirstRays; ++k) index[k] = k * count / kFirstRays, first[k] = segments[index[k]];
    tracer.occluded(std::span<const Segment>(first, kFirstRays), std::span<std::uint8_t>(first_blocked, kFirstRays));
    int open = 0;
    for (int k = 0; k < kFirstRays; ++k) open += first_blocked[k] ? 0 : 1;
    if (open > 0 && open < kFirstRays) {
      e.partial = true;
      e.V = static_cast<float>(open) / static_cast<float>(kFirstRays);  // not the estimate; the caller splits
      e.rays = kFirstRays;
      return e;
    }
    // They agree: the rest decide. Each pair's result does not depend on which rays are traced with it.
    Segment rest[kMaxShadowRays];
    std::uint8_t rest_blocked[kMaxShadowRays];
    int rest_index[kMaxShadowRays], n = 0;
    for (int i = 0, k = 0; i < count; ++i) {
      if (k < kFirstRays && index[k] == i) {
        blocked[i] = first_blocked[k++];
        continue;
      }
      rest_index[n] = i;
      rest[n++] = segments[i];
    }
    tracer.occluded(std::span<const Segment>(rest, n), std::span<std::uint8_t>(rest_blocked, n));
    for (int k = 0; k < n; ++k) blocked[rest_index[k]] = rest_blocked[k];
  } else {
    tracer.occluded(std::span<const Segment>(segments, count), std::span<std::uint8_t>(blocked, count));
  }
  // Paper eq. (6): V weighted by the form-factor kernel of each pair, so that the pairs that carry the light
  // decide. The plain fraction of open pairs gave a bookcase's back 1 mm from the wall V = 0.035 from the whole
  // wall: the few pairs that see each other are the ones at 1 mm, which carry nearly all of F.
  int open = 0;
  double open_weight = 0.0, all_weight = 0.0;
  for (int i = 0; i < count; ++i) {
    open += blocked[i] ? 0 : 1;
    all_weight += weight[i];
    open_weight += blocked[i] ? 0.0 : weight[i];
  }
  e.V = all_weight > 0.0 ? static_cast<float>(open_weight / all_weight)
                         : static_cast<float>(open) / static_cast<float>(count);
  e.partial = open > 0 && open < count;
  e.rays = static_cast<std::uint32_t>(count);
  for (int i = 0; i < std::min(count, kKnownPairs); ++i) e.blocked |= static_cast<std::uint16_t>(blocked[i] ? 1u << i : 0u);
  return e;
}

BlockerEstimate nearest_blocker(const SolverState& state, NodeId r, NodeId s, const std::uint16_t* blocked) {
  Segment segments[kMaxShadowRays];
  float weight[kMaxShadowRays];
  BlockerEstimate e;
  int count = facing_pairs(state, r, s, segments, weight);
  // A pair the link's own rays found open has no blocker: the segment is the same ray.
  const bool known = blocked != nullptr && count <= kKnownPairs;
  float best = std::numeric_limits<float>::infinity();
  for (int i = 0; i < count; ++i) {
    if (known && !(*blocked >> i & 1u)) continue;
    // The segment runs receiver -> sender; the tracer starts at its `to` end, so pass the sender as `from`.
    Hit hit = state.geometry.tracer.nearest_blocker_to_end(segments[i].to, segments[i].from, segments[i].to_triangle,
                                                           segments[i].from_triangle);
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

int open_sender_points(const SolverState& state, NodeId r, NodeId s, bool trace, SenderPoint* out,
                       std::uint32_t& traced, const std::uint16_t* known_blocked) {
  Segment segments[kMaxShadowRays];
  std::uint8_t blocked[kMaxShadowRays];
  float weight[kMaxShadowRays];
  std::uint32_t triangle[kMaxShadowRays];
  std::fill(triangle, triangle + kMaxShadowRays, kNoNode);
  int count = facing_pairs(state, r, s, segments, weight, triangle);
  if (known_blocked != nullptr && count <= kKnownPairs) {
    for (int i = 0; i < count; ++i) blocked[i] = trace && (*known_blocked >> i & 1u) ? 1 : 0;
    trace = false;
  } else {
    std::fill(blocked, blocked + count, std::uint8_t(0));
  }
  traced = trace ? static_cast<std::uint32_t>(count) : 0u;
  if (count == 0) return 0;
  if (trace)
    state.geometry.tracer.occluded(std::span<const Segment>(segments, count), std::span<std::uint8_t>(blocked, count));
  int open = 0;
  for (int i = 0; i < count; ++i)
    if (!blocked[i] && triangle[i] != kNoNode) out[open++] = {segments[i].to, triangle[i], weight[i]};
  return open;
}

}  // namespace thrifty::solver
