#include "solver/hierarchy.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <numeric>
#include <utility>
#include <vector>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>
#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>
#include <tbb/parallel_sort.h>

#include "solver/ordered.h"
#include "solver/visibility.h"

namespace thrifty::solver {
namespace {

// Centroid, bounding radius and box of a surface from its corners.
void set_surface_bounds(Node& node) {
  node.centroid = (node.corner[0] + node.corner[1] + node.corner[2]) / 3.0f;
  node.box_lo = glm::min(node.corner[0], glm::min(node.corner[1], node.corner[2]));
  node.box_hi = glm::max(node.corner[0], glm::max(node.corner[1], node.corner[2]));
  node.radius = 0.0f;
  for (const glm::vec3& p : node.corner) node.radius = std::max(node.radius, glm::length(p - node.centroid));
}

Node surface_root(const InputTriangle& t, std::uint32_t index, NodeId parent) {
  Node node;
  node.kind = NodeKind::surface;
  node.parent = parent;
  node.input_triangle = index;
  for (int k = 0; k < 3; ++k) node.corner[k] = t.p[k];
  node.normal = t.normal;
  node.area = t.area;
  node.rho = t.rho;
  node.Be = t.Be;
  node.B = t.Be;
  set_surface_bounds(node);
  return node;
}

// Ranges of at least this many triangles sort and build their two halves as parallel tasks.
constexpr std::size_t kParallelRange = 4096;

// A range whose largest member is this many times its smallest tries a split by size (split_point).
constexpr float kSizeSpread = 1000.0f;
// The split by size is taken when it costs less than this share of the median split (spread_cost).
constexpr double kSizeSplitGain = 0.25;

class BvhBuilder {
 public:
  explicit BvhBuilder(SolverState& state) : state_(state), tris_(state.geometry.triangles) {}

  void build() {
    Solution& sol = state_.solution;
    const std::size_t n = tris_.size();
    sol.cluster_members.resize(n);
    std::iota(sol.cluster_members.begin(), sol.cluster_members.end(), 0u);
    sol.triangle_root.assign(n, kNoNode);
    centroids_.resize(n);
    for (std::size_t i = 0; i < n; ++i) centroids_[i] = (tris_[i].p[0] + tris_[i].p[1] + tris_[i].p[2]) / 3.0f;
    sizes_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const glm::vec3* p = tris_[i].p;
      sizes_[i] = std::max(glm::length(glm::max(p[0], glm::max(p[1], p[2])) - glm::min(p[0], glm::min(p[1], p[2]))),
                           std::numeric_limits<float>::min());
    }
    sol.nodes.clear();
    state_.extra.clear();
    state_.member_cdf.assign(1, 0.0);
    state_.member_samples.clear();
    if (n == 0) {
      sol.root = kNoNode;
      return;
    }
    sol.nodes.emplace_back();
    sol.root = 0;
    if (n == 1) {  // the root is always a cluster, even over one triangle
      init_cluster(0, 0, 1, kNoNode);
      sol.nodes[0].first_child = 1;
      sol.nodes[0].child_count = 1;
      sol.nodes.push_back(surface_root(tris_[0], 0, 0));
      sol.triangle_root[0] = 1;
      finish_cluster(0);
    } else {
      sol.nodes.resize(2 * n - 1);  // a binary tree over n triangles
      build_range(0, 0, n, kNoNode, 1);
    }
    state_.extra.resize(sol.nodes.size());
    state_.facing.assign(sol.nodes.size(), {});
    tbb::parallel_for(NodeId(0), static_cast<NodeId>(sol.nodes.size()), [&](NodeId id) {
      set_cone(id);
      set_emitters(id);
    });
    state_.member_cdf.assign(n + 1, 0.0);
    for (std::size_t i = 0; i < n; ++i)
      state_.member_cdf[i + 1] = state_.member_cdf[i] + tris_[sol.cluster_members[i]].area;
    prepare_member_samples(state_);
  }

 private:
  void init_cluster(NodeId id, std::size_t begin, std::size_t end, NodeId parent) {
    Node& c = state_.solution.nodes[id];
    c.kind = NodeKind::cluster;
    c.parent = parent;
    c.first_member = static_cast<std::uint32_t>(begin);
    c.member_count = static_cast<std::uint32_t>(end - begin);
  }

  // Median split along the longest axis of the centroid box; ties broken by index so the order is unique.
  // Node ids are those of a depth-first build that appends both children, then the left subtree, then the right:
  // a range of m triangles has 2m - 1 nodes, so every subtree knows where its nodes go (`next`, the first id after
  // the children of `id`) and large subtrees build as parallel tasks.
  void build_range(NodeId id, std::size_t begin, std::size_t end, NodeId parent, NodeId next) {
    Solution& sol = state_.solution;
    if (end - begin == 1) {
      std::uint32_t t = sol.cluster_members[begin];
      sol.nodes[id] = surface_root(tris_[t], t, parent);
      sol.triangle_root[t] = id;
      return;
    }
    init_cluster(id, begin, end, parent);
    const std::size_t mid = split_point(begin, end, parent == kNoNode);
    const NodeId child = next;
    sol.nodes[id].first_child = child;
    sol.nodes[id].child_count = 2;
    const NodeId left_next = child + 2, right_next = left_next + static_cast<NodeId>(2 * (mid - begin) - 2);
    auto left = [&] { build_range(child, begin, mid, id, left_next); };
    auto right = [&] { build_range(child + 1, mid, end, id, right_next); };
    if (end - begin >= kParallelRange) {
      tbb::parallel_invoke(left, right);
    } else {
      left();
      right();
    }
    finish_cluster(id);
  }

  // Sorts the range along the longest axis of its centroid box and returns where it splits: at the median, or,
  // at the root, between the lights and the rest.
  std::size_t split_point(std::size_t begin, std::size_t end, bool root) {
    Solution& sol = state_.solution;
    glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
    for (std::size_t i = begin; i < end; ++i) {
      lo = glm::min(lo, centroids_[sol.cluster_members[i]]);
      hi = glm::max(hi, centroids_[sol.cluster_members[i]]);
    }
    glm::vec3 ext = hi - lo;
    int axis = ext.x >= ext.y && ext.x >= ext.z ? 0 : (ext.y >= ext.z ? 1 : 2);
    auto first = sol.cluster_members.begin() + static_cast<std::ptrdiff_t>(begin);
    auto last = sol.cluster_members.begin() + static_cast<std::ptrdiff_t>(end);
    auto before = [&](std::uint32_t a, std::uint32_t b) {
      float ca = centroids_[a][axis], cb = centroids_[b][axis];
      return ca < cb || (ca == cb && a < b);
    };
    // A total order: the parallel sort gives the serial one.
    if (end - begin >= kParallelRange) tbb::parallel_sort(first, last, before);
    else std::sort(first, last, before);
    std::size_t mid = begin + (end - begin) / 2;
    // The root's first split puts the lights apart from the rest: a cluster mixing both radiates a light's
    // one-sided, concentrated emission as its isotropic mean, which is far off for every receiver near it.
    if (root) {
      auto emits = [&](std::uint32_t t) { return tris_[t].Be.x > 0.0f || tris_[t].Be.y > 0.0f || tris_[t].Be.z > 0.0f; };
      auto split = std::stable_partition(first, last, emits);
      if (split != first && split != last) return static_cast<std::size_t>(split - sol.cluster_members.begin());
    }
    return by_size(begin, end, mid);
  }

  // How badly a split's members fit their clusters: the sum over members of their cluster's box diagonal over the
  // member's own size. A small object inside a huge sky sphere is the case it exists for.
  double spread_cost(const std::uint32_t* members, std::size_t count, std::size_t mid) const {
    double cost = 0.0;
    for (const auto [from, to] : {std::pair<std::size_t, std::size_t>{0, mid}, {mid, count}}) {
      glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
      double inverse = 0.0;
      for (std::size_t i = from; i < to; ++i) {
        for (const glm::vec3& p : tris_[members[i]].p) lo = glm::min(lo, p), hi = glm::max(hi, p);
        inverse += 1.0 / sizes_[members[i]];
      }
      cost += static_cast<double>(glm::length(hi - lo)) * inverse;
    }
    return cost;
  }

  // A split by size instead of the median one (whose order the range holds), where members of very different
  // sizes share the range: a POV-Ray sky sphere of radius 30000 round a set of unit-size objects at its centre.
  // Every median split through the centre puts the set in with half the sky, and such a cluster, its area all
  // sky, carries the set's light as the sky's (dark) mean: the set lost its indirect light (issue 13). The
  // members sorted by size split at the widest ratio between neighbours; the split is taken if its spread_cost
  // is under kSizeSplitGain of the median's, which ordinary scenes (a room and its furniture) do not reach.
  std::size_t by_size(std::size_t begin, std::size_t end, std::size_t mid) {
    Solution& sol = state_.solution;
    const std::size_t count = end - begin;
    if (count < 3) return mid;
    float smallest = std::numeric_limits<float>::max(), largest = 0.0f;
    for (std::size_t i = begin; i < end; ++i) {
      smallest = std::min(smallest, sizes_[sol.cluster_members[i]]);
      largest = std::max(largest, sizes_[sol.cluster_members[i]]);
    }
    if (!(largest > kSizeSpread * smallest)) return mid;
    std::vector<std::uint32_t> sorted(sol.cluster_members.begin() + static_cast<std::ptrdiff_t>(begin),
                                      sol.cluster_members.begin() + static_cast<std::ptrdiff_t>(end));
    std::sort(sorted.begin(), sorted.end(), [&](std::uint32_t a, std::uint32_t b) {
      return sizes_[a] < sizes_[b] || (sizes_[a] == sizes_[b] && a < b);
    });
    std::size_t gap = 1;
    float widest = 0.0f;
    for (std::size_t i = 1; i < count; ++i) {
      const float ratio = sizes_[sorted[i]] / sizes_[sorted[i - 1]];
      if (ratio > widest) widest = ratio, gap = i;
    }
    const double median = spread_cost(sol.cluster_members.data() + begin, count, mid - begin);
    if (!(spread_cost(sorted.data(), count, gap) < kSizeSplitGain * median)) return mid;
    std::copy(sorted.begin(), sorted.end(), sol.cluster_members.begin() + static_cast<std::ptrdiff_t>(begin));
    return begin + gap;
  }

  // Paper 2 / docs/solver.md S1: a cluster's area, mean emission and radiosity, largest reflectance, bounds.
  void finish_cluster(NodeId id) {
    Solution& sol = state_.solution;
    Node& c = sol.nodes[id];
    c.area = 0.0f;
    glm::vec3 power(0.0f), weighted_centroid(0.0f);
    c.box_lo = glm::vec3(std::numeric_limits<float>::max());
    c.box_hi = -c.box_lo;
    for (std::uint32_t k = 0; k < c.member_count; ++k) {
      const InputTriangle& t = tris_[sol.cluster_members[c.first_member + k]];
      c.area += t.area;
      power += t.area * t.Be;
      weighted_centroid += t.area * centroids_[sol.cluster_members[c.first_member + k]];
      c.rho = glm::max(c.rho, t.rho);
      for (const glm::vec3& p : t.p) {
        c.box_lo = glm::min(c.box_lo, p);
        c.box_hi = glm::max(c.box_hi, p);
      }
    }
    c.Be = power / c.area;
    c.B = c.Be;
    c.centroid = weighted_centroid / c.area;
    c.radius = 0.0f;
    for (std::uint32_t k = 0; k < c.member_count; ++k)
      for (const glm::vec3& p : tris_[sol.cluster_members[c.first_member + k]].p)
        c.radius = std::max(c.radius, glm::length(p - c.centroid));
  }

  // The normal cone of a cluster: area-weighted mean normal and the widest member normal about it.
  void set_cone(NodeId id) {
    const Solution& sol = state_.solution;
    const Node& node = sol.nodes[id];
    NodeExtra& e = state_.extra[id];
    if (node.kind == NodeKind::surface) {
      e.cone_axis = node.normal;
      e.cone_angle = 0.0f;
      return;
    }
    glm::vec3 sum(0.0f);
    std::array<glm::vec3, 6>& facing = state_.facing[id];
    for (std::uint32_t k = 0; k < node.member_count; ++k) {
      const InputTriangle& t = tris_[sol.cluster_members[node.first_member + k]];
      sum += t.area * t.normal;
      const glm::vec3 a = glm::abs(t.normal);
      const int axis = a.x >= a.y && a.x >= a.z ? 0 : (a.y >= a.z ? 1 : 2);
      facing[2 * axis + (t.normal[axis] < 0.0f ? 1 : 0)] += t.area * t.normal;
    }
    float len = glm::length(sum);
    if (!(len > 1e-6f * node.area)) {
      e.cone_axis = glm::vec3(0.0f);
      e.cone_angle = glm::pi<float>();
      return;
    }
    e.cone_axis = sum / len;
    float min_cos = 1.0f;
    for (std::uint32_t k = 0; k < node.member_count; ++k)
      min_cos = std::min(min_cos, glm::dot(e.cone_axis, tris_[sol.cluster_members[node.first_member + k]].normal));
    e.cone_angle = std::acos(std::clamp(min_cos, -1.0f, 1.0f));
  }

  // The emitting members of a cluster, for the oracle's bound on a light inside a cluster sender.
  void set_emitters(NodeId id) {
    const Node& node = state_.solution.nodes[id];
    NodeExtra& e = state_.extra[id];
    if (node.kind != NodeKind::cluster) return;
    glm::vec3 weighted(0.0f);
    for (std::uint32_t k = 0; k < node.member_count; ++k) {
      const InputTriangle& t = tris_[state_.solution.cluster_members[node.first_member + k]];
      if (!(t.Be.x > 0.0f || t.Be.y > 0.0f || t.Be.z > 0.0f)) continue;
      e.emitted += t.area * t.Be;
      e.emitting_area += t.area;
      weighted += t.area * (t.p[0] + t.p[1] + t.p[2]) / 3.0f;
    }
    if (!(e.emitting_area > 0.0f)) return;
    e.emitter_centre = weighted / e.emitting_area;
    for (std::uint32_t k = 0; k < node.member_count; ++k) {
      const InputTriangle& t = tris_[state_.solution.cluster_members[node.first_member + k]];
      if (!(t.Be.x > 0.0f || t.Be.y > 0.0f || t.Be.z > 0.0f)) continue;
      for (const glm::vec3& p : t.p) e.emitter_radius = std::max(e.emitter_radius, glm::length(p - e.emitter_centre));
    }
  }

  SolverState& state_;
  const std::vector<InputTriangle>& tris_;
  std::vector<glm::vec3> centroids_;
  std::vector<float> sizes_;  ///< per input triangle: its corners' box diagonal
};

}  // namespace

void build_hierarchy(SolverState& state) { BvhBuilder(state).build(); }

bool splittable(const SolverState& state, NodeId id) {
  const Node& node = state.solution.nodes[id];
  if (node.kind == NodeKind::cluster) return node.child_count > 0;
  if (!node.is_leaf()) return true;
  return node.area * 0.25 >= state.settings.min_area && state.extra[id].level < kMaxSurfaceLevel;
}

namespace {

// Writes surface `id`'s four midpoint children at nodes[first, first + 4), which exist already.
void write_children(SolverState& state, NodeId id, NodeId first) {
  std::vector<Node>& nodes = state.solution.nodes;
  const Node parent = nodes[id];
  const glm::vec3 p0 = parent.corner[0], p1 = parent.corner[1], p2 = parent.corner[2];
  const glm::vec3 m01 = 0.5f * (p0 + p1), m12 = 0.5f * (p1 + p2), m20 = 0.5f * (p2 + p0);
  // Midpoint split; the centre child keeps the parent's winding: (m12, m20, m01) is a rotation of (m01, m12, m20).
  const glm::vec3 corners[4][3] = {{p0, m01, m20}, {m01, p1, m12}, {m20, m12, p2}, {m12, m20, m01}};
  nodes[id].first_child = first;
  nodes[id].child_count = 4;
  NodeExtra child_extra = state.extra[id];
  child_extra.level = static_cast<std::uint8_t>(child_extra.level + 1);
  for (NodeId k = 0; k < 4; ++k) {
    Node child = parent;
    child.parent = id;
    child.first_child = kNoNode;
    child.child_count = 0;
    for (int j = 0; j < 3; ++j) child.corner[j] = corners[k][j];
    child.area = 0.25f * parent.area;
    child.H = glm::vec3(0.0f);
    set_surface_bounds(child);
    nodes[first + k] = child;
    state.extra[first + k] = child_extra;
  }
}

bool splits(const std::vector<Node>& nodes, NodeId id) {
  return id != kNoNode && nodes[id].kind == NodeKind::surface && nodes[id].is_leaf();
}

}  // namespace

void split_surface(SolverState& state, NodeId id) {
  std::vector<Node>& nodes = state.solution.nodes;
  if (!splits(nodes, id)) return;
  const NodeId first = static_cast<NodeId>(nodes.size());
  nodes.resize(first + 4);
  state.extra.resize(first + 4);
  write_children(state, id, first);
}

void split_surfaces(SolverState& state, const std::vector<NodeId>& targets) {
  std::vector<Node>& nodes = state.solution.nodes;
  // The first request for a node, in target order, is the one that splits it: the smallest index claims it.
  std::vector<std::uint32_t> claim(nodes.size(), kNoNode);
  tbb::parallel_for(std::size_t(0), targets.size(), [&](std::size_t i) {
    if (!splits(nodes, targets[i])) return;
    std::atomic_ref<std::uint32_t> slot(claim[targets[i]]);
    std::uint32_t seen = slot.load(std::memory_order_relaxed);
    while (i < seen && !slot.compare_exchange_weak(seen, static_cast<std::uint32_t>(i), std::memory_order_relaxed)) {
    }
  });
  std::vector<std::size_t> first = ordered_offsets(targets.size(), [&](std::size_t i) -> std::size_t {
    return splits(nodes, targets[i]) && claim[targets[i]] == i ? 4 : 0;
  });
  const std::size_t old_size = nodes.size();
  nodes.resize(old_size + first.back());
  state.extra.resize(old_size + first.back());
  tbb::parallel_for(std::size_t(0), targets.size(), [&](std::size_t i) {
    if (first[i + 1] != first[i]) write_children(state, targets[i], static_cast<NodeId>(old_size + first[i]));
  });
}

float node_size(const Node& node, bool compare_areas) { return compare_areas ? node.area : node.radius; }

}  // namespace thrifty::solver
