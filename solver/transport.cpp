#include "solver/transport.h"

#include <algorithm>
#include <cmath>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>
#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>

namespace thrifty::solver {
namespace {

// Paper 2 / docs/solver.md S3, gather: H_r = sum over links into r of F * V * B_s (front emission only).
// With seen parts, a link carries the B of the sender's leaves that its receiver sees (docs/solver.md S6).
void gather(std::vector<Node>& nodes, const WorkLinks& links, const std::vector<std::uint32_t>& offsets,
            const SeenParts& seen) {
  tbb::parallel_for(std::size_t(0), nodes.size(), [&](std::size_t r) {
    glm::vec3 H(0.0f);
    for (std::uint32_t k = offsets[r]; k < offsets[r + 1]; ++k) {
      const WorkLink& w = links[k];
      H += (w.link.F * w.link.V) * seen.sender_B(nodes, k, w.link.sender);
    }
    nodes[r].H = H;
  });
}

// A cluster's incoming light as its members see it: link k into cluster c sends w = 4 F V B_s (the cluster's
// 1/4, the mean cos+ over orientations, taken out again) from the sender's centroid y, F taken at distance
// |y - c|. A point x with normal n inside takes w cos+(n . (y - x)/|y - x|) |y - c|^2 / |y - x|^2.
struct Arrival {
  glm::vec3 y;
  glm::vec3 w;  ///< already scaled by the squared link distance: W/m^2 times m^2
};

enum class Side : std::uint8_t { front, back, both };

// The least exposed share a node's irradiance is divided by (docs/solver.md S6, leaves across a contact).
constexpr float kLeastExposedShare = 0.25f;

// A subtree takes an arrival into its matrix only while its bounding radius is below this fraction of the
// distance to the sender, squared: then direction and distance from its centroid are within about 1 degree and
// 4% of every member's own.
constexpr float kLinearRadius2 = 0.02f * 0.02f;

// Where a node's surfaces lie towards unit direction d: all in front (cos >= 0 for every member), all behind, or
// both.
Side side_towards(const Node& node, const NodeExtra& extra, glm::vec3 d) {
  constexpr float kHalfPi = 0.5f * glm::pi<float>();
  if (extra.cone_angle >= glm::pi<float>()) return Side::both;
  glm::vec3 axis = node.kind == NodeKind::surface ? node.normal : extra.cone_axis;
  float phi = node.kind == NodeKind::surface ? 0.0f : extra.cone_angle;
  float th = std::acos(std::clamp(glm::dot(axis, d), -1.0f, 1.0f));
  if (th + phi <= kHalfPi) return Side::front;
  if (th - phi >= kHalfPi) return Side::back;
  return Side::both;
}

// A cluster subtree with at least this many input triangles hands its children to parallel tasks (ClusterPush,
// PushPull); below it, the tasks would cost more than the work they share.
constexpr std::uint32_t kParallelMembers = 256;

// Paper 2 / docs/solver.md S3, push of a cluster's irradiance to its surfaces. A cluster gathers the mean over its
// members' orientations; pushing that mean down as is lit a sphere's unlit side and darkened its lit one. So each
// arrival travels down the cluster tree and every input triangle takes its own cosine and distance. An arrival
// that every surface of a small, distant subtree faces is linear in the normal there: it is summed into the
// subtree's matrix (rows RGB, columns xyz), with the direction and distance from the subtree's centroid. The
// others travel further down one by one.
// Sibling subtrees are independent: each reads only its parent's matrix and pending arrivals, in their fixed
// order, and writes only its own input triangles' `received`; so large subtrees run as parallel tasks, each on its
// own copy of the arrivals, and every sum is taken in the same order as on one thread.
class ClusterPush {
 public:
  ClusterPush(const SolverState& state, const WorkLinks& links, const std::vector<std::uint32_t>& offsets,
              const SeenParts& seen, std::vector<glm::vec3>& received)
      : nodes_(state.solution.nodes), extra_(state.extra), links_(links), offsets_(offsets), seen_(seen),
        received_(received) {}

  void run(NodeId root) {
    // Every input triangle is written below (each is a surface child of a visited cluster), so the vector is
    // cleared only when it is new, not at every sweep.
    if (received_.size() != nodes_.size()) received_.assign(nodes_.size(), glm::vec3(0.0f));
    std::vector<Arrival> pending;
    if (root != kNoNode && nodes_[root].kind == NodeKind::cluster) visit(root, glm::mat3(0.0f), pending, 0);
  }

 private:
  // Files arrival `a` at cluster `c`: into the matrix, onto the pending list, or nowhere (every surface faces
  // away). `a` is copied first: it may be an element of `pending`.
  void file(NodeId c, const Arrival a, glm::mat3& linear, std::vector<Arrival>& pending) const {
    glm::vec3 d = a.y - nodes_[c].centroid;
    float d2 = glm::dot(d, d);
    if (!(d2 > 0.0f)) return;
    d /= std::sqrt(d2);
    switch (side_towards(nodes_[c], extra_[c], d)) {
      case Side::front:
        if (nodes_[c].radius * nodes_[c].radius <= kLinearRadius2 * d2) linear += glm::outerProduct(a.w / d2, d);
        else pending.push_back(a);
        break;
      case Side::both: pending.push_back(a); break;
      case Side::back: break;
    }
  }

  void add_own_links(NodeId c, glm::mat3& linear, std::vector<Arrival>& pending) const {
    const Node& node = nodes_[c];
    for (std::uint32_t k = offsets_[c]; k < offsets_[c + 1]; ++k) {
      const WorkLink& l = links_[k];
      const Node& s = nodes_[l.link.sender];
      glm::vec3 d = s.centroid - node.centroid;
      glm::vec3 w = (4.0f * l.link.F * l.link.V * glm::dot(d, d)) * seen_.sender_B(nodes_, k, l.link.sender);
      if (!(w.x > 0.0f || w.y > 0.0f || w.z > 0.0f)) continue;
      file(c, {s.centroid, w}, linear, pending);
    }
  }

  // Cluster `c` with its matrix; its own pending arrivals are pending[first, end).
  void visit(NodeId c, glm::mat3 linear, std::vector<Arrival>& pending, std::size_t first) const {
    add_own_links(c, linear, pending);
    const std::size_t last = pending.size();
    const Node& node = nodes_[c];
    if (node.member_count >= kParallelMembers) {
      tbb::parallel_for(std::uint32_t(0), node.child_count, [&](std::uint32_t i) {
        std::vector<Arrival> own(pending.begin() + static_cast<std::ptrdiff_t>(first),
                                 pending.begin() + static_cast<std::ptrdiff_t>(last));
        visit_child(node.first_child + i, linear, own, 0, own.size());
      });
      return;
    }
    for (std::uint32_t i = 0; i < node.child_count; ++i) {
      visit_child(node.first_child + i, linear, pending, first, last);
      pending.resize(last);
    }
  }

  // A child of a cluster whose arrivals are pending[first, last).
  void visit_child(NodeId child, const glm::mat3& linear, std::vector<Arrival>& pending, std::size_t first,
                   std::size_t last) const {
    const Node& ch = nodes_[child];
    if (ch.kind == NodeKind::surface) {
      received_[child] = at_surface(ch, linear, pending, first, last);
      return;
    }
    glm::mat3 child_linear = linear;
    for (std::size_t k = first; k < last; ++k) file(child, pending[k], child_linear, pending);
    visit(child, child_linear, pending, last);
  }

  glm::vec3 at_surface(const Node& s, const glm::mat3& linear, const std::vector<Arrival>& pending,
                       std::size_t first, std::size_t last) const {
    glm::vec3 H = linear * s.normal;
    for (std::size_t k = first; k < last; ++k) {
      glm::vec3 d = pending[k].y - s.centroid;
      float d2 = glm::dot(d, d);
      if (!(d2 > 0.0f)) continue;
      float c = glm::dot(s.normal, d) / std::sqrt(d2);
      H += (std::max(0.0f, c) / d2) * pending[k].w;
    }
    return glm::max(H, glm::vec3(0.0f));
  }

  const std::vector<Node>& nodes_;
  const std::vector<NodeExtra>& extra_;
  const WorkLinks& links_;
  const std::vector<std::uint32_t>& offsets_;
  const SeenParts& seen_;
  std::vector<glm::vec3>& received_;
};

// The largest change of a leaf's Y(B) and the largest leaf Y(B) of a sweep. std::max keeps the first argument
// when the other is NaN, and a maximum does not depend on the order it is taken in, so subtrees may combine in
// any order.
struct Settle {
  float change = 0.0f, largest = 0.0f;
  void add(const Settle& o) {
    change = std::max(change, o.change);
    largest = std::max(largest, o.largest);
  }
};

// Paper 2 / docs/solver.md S3, push-pull: surfaces push their irradiance down as is, input triangles take what
// their clusters received along their own normal (ClusterPush), leaves take B = Be + rho * H, parents pull the
// area-weighted mean. A subtree touches only its own nodes, so large cluster subtrees run as parallel tasks. A
// parent sums its children from the last to the first, the order of the serial sweep this replaced (node order
// backwards), so B is bit-identical to it.
class PushPull {
 public:
  PushPull(std::vector<Node>& nodes, const std::vector<glm::vec3>& received, const std::vector<float>& exposed,
           const std::vector<glm::vec3>& missing)
      : nodes_(nodes), received_(received), exposed_(exposed), missing_(missing) {}

  /// Instead of setting B, writes each leaf's pushed irradiance (green channel) to `linked`, which must have one
  /// entry per node, and leaves every B as it is (linked_shares()).
  void measure_into(std::vector<float>& linked) { linked_ = &linked; }

  Settle run(NodeId root) { return root == kNoNode ? Settle{} : cluster(root); }

 private:
  Settle cluster(NodeId c) {
    const Node& node = nodes_[c];
    Settle settle;
    if (node.member_count >= kParallelMembers) {
      std::vector<Settle> part(node.child_count);
      tbb::parallel_for(std::uint32_t(0), node.child_count,
                        [&](std::uint32_t i) { part[i] = child(node.first_child + i); });
      for (const Settle& p : part) settle.add(p);
    } else {
      for (std::uint32_t i = 0; i < node.child_count; ++i) settle.add(child(node.first_child + i));
    }
    if (linked_ == nullptr) pull(c);
    return settle;
  }

  Settle child(NodeId id) {
    return nodes_[id].kind == NodeKind::cluster ? cluster(id) : surface(id, received_[id]);
  }

  // Surface `id` with the irradiance pushed from above it.
  Settle surface(NodeId id, glm::vec3 above) {
    Node& node = nodes_[id];
    // docs/solver.md S6, leaves across a contact: a node's links average over its pressed part too, where no light
    // arrives; the part that exists takes that average over its exposed share. The share is floored at
    // kLeastExposedShare: a few probes cannot say how little of a leaf is left, and an estimate off by a probe
    // must not multiply the light it brings many times.
    const float share = exposed_.empty() ? 1.0f : exposed_[id];
    const glm::vec3 own = share > 0.0f ? node.H / std::max(share, kLeastExposedShare) : glm::vec3(0.0f);
    const glm::vec3 pushed = own + above;
    Settle settle;
    if (node.is_leaf()) {
      if (linked_ != nullptr) {
        (*linked_)[id] = share > 0.0f ? pushed.y : 0.0f;
        return settle;
      }
      // The closure rule (S6): what the links miss, at the B of what the leaf's rays met; never below no light.
      const glm::vec3 arrived = missing_.empty() ? pushed : glm::max(pushed + missing_[id], glm::vec3(0.0f));
      glm::vec3 B = share > 0.0f ? node.Be + node.rho * arrived : node.Be;
      settle.change = std::fabs(luminance(B) - luminance(node.B));
      settle.largest = luminance(B);
      node.B = B;
      return settle;
    }
    for (std::uint32_t i = 0; i < node.child_count; ++i) settle.add(surface(node.first_child + i, pushed));
    if (linked_ == nullptr) pull(id);
    return settle;
  }

  void pull(NodeId id) {
    Node& node = nodes_[id];
    glm::vec3 area_B(0.0f);
    for (std::uint32_t i = node.child_count; i-- > 0;) {
      const Node& ch = nodes_[node.first_child + i];
      area_B += ch.area * ch.B;
    }
    if (node.child_count > 0) node.B = area_B / node.area;
  }

  std::vector<Node>& nodes_;
  const std::vector<glm::vec3>& received_;
  const std::vector<float>& exposed_;
  const std::vector<glm::vec3>& missing_;
  std::vector<float>* linked_ = nullptr;
};

// One push-pull of the current H; returns the largest change of a leaf's Y(B) and the largest leaf Y(B).
std::pair<float, float> push_pull(SolverState& state, const WorkLinks& links,
                                  const std::vector<std::uint32_t>& offsets, const SeenParts& seen,
                                  const Closure* closure, std::vector<glm::vec3>& received,
                                  std::vector<glm::vec3>& missing) {
  ClusterPush(state, links, offsets, seen, received).run(state.solution.root);
  std::vector<Node>& nodes = state.solution.nodes;
  if (closure != nullptr && !closure->deficit.empty()) {
    // Read from the B of the last sweep before any leaf changes: the order of the sweep does not matter.
    missing.resize(nodes.size());
    tbb::parallel_for(std::size_t(0), nodes.size(), [&](std::size_t i) { missing[i] = closure->missing_H(nodes, i); });
  }
  Settle settle = PushPull(nodes, received, seen.exposed, missing).run(state.solution.root);
  return {settle.change, settle.largest};
}

}  // namespace

void index_links(WorkLinks& links, std::size_t node_count, std::vector<std::uint32_t>& offsets) {
  // Sorted by (receiver, sender, position): a total order, so the parallel sort gives one answer whatever the
  // thread count. Links are unique per (receiver, sender), so the position never decides in practice, and the
  // order is the one std::sort gave before.
  struct Key {
    std::uint64_t pair;
    std::uint32_t at;
    bool operator<(const Key& o) const { return pair != o.pair ? pair < o.pair : at < o.at; }
  };
  const std::size_t n = links.size();
  std::vector<Key, FillLater<Key>> keys(n);
  tbb::parallel_for(std::size_t(0), n, [&](std::size_t i) {
    keys[i] = {(std::uint64_t(links[i].link.receiver) << 32) | links[i].link.sender, static_cast<std::uint32_t>(i)};
  });
  tbb::parallel_sort(keys.begin(), keys.end());
  WorkLinks sorted(n);
  tbb::parallel_for(std::size_t(0), n, [&](std::size_t i) { sorted[i] = links[keys[i].at]; });
  links = std::move(sorted);
  // offsets[r] is the first link into a receiver >= r; each entry is written by exactly one i.
  offsets.assign(node_count + 1, 0);
  tbb::parallel_for(std::size_t(0), n + 1, [&](std::size_t i) {
    const std::size_t from = i == 0 ? 0 : std::size_t(links[i - 1].link.receiver) + 1;
    const std::size_t to = i == n ? node_count : std::size_t(links[i].link.receiver);
    for (std::size_t r = from; r <= to; ++r) offsets[r] = static_cast<std::uint32_t>(i);
  });
}

void reset_to_emission(SolverState& state) {
  std::vector<Node>& nodes = state.solution.nodes;
  std::vector<glm::vec3> area_B(nodes.size(), glm::vec3(0.0f));
  for (std::size_t i = nodes.size(); i-- > 0;) {
    Node& node = nodes[i];
    node.H = glm::vec3(0.0f);
    node.B = node.is_leaf() ? node.Be : area_B[i] / node.area;
    if (node.parent != kNoNode) area_B[node.parent] += node.area * node.B;
  }
}

std::vector<float> linked_shares(SolverState& state, const WorkLinks& links, const std::vector<std::uint32_t>& offsets,
                                 const SeenParts& seen) {
  std::vector<Node>& nodes = state.solution.nodes;
  std::vector<glm::vec3> kept_B(nodes.size()), kept_H(nodes.size());
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    kept_B[i] = nodes[i].B;
    kept_H[i] = nodes[i].H;
  }
  for (Node& n : nodes) n.B = glm::vec3(1.0f);
  gather(nodes, links, offsets, seen);
  std::vector<glm::vec3> received;
  ClusterPush(state, links, offsets, seen, received).run(state.solution.root);
  std::vector<float> linked(nodes.size(), 0.0f);
  const std::vector<glm::vec3> none;
  PushPull measure(nodes, received, seen.exposed, none);
  measure.measure_into(linked);
  measure.run(state.solution.root);
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    nodes[i].B = kept_B[i];
    nodes[i].H = kept_H[i];
  }
  return linked;
}

int solve_links(SolverState& state, const WorkLinks& links, const std::vector<std::uint32_t>& offsets,
                const SeenParts& seen, const Closure* closure, double tolerance, int max_sweeps,
                const scene::Progress& progress) {
  std::vector<Node>& nodes = state.solution.nodes;
  std::vector<glm::vec3> received, missing;
  int sweeps = 0;
  while (sweeps < max_sweeps && !progress.cancelled()) {
    gather(nodes, links, offsets, seen);
    auto [change, largest] = push_pull(state, links, offsets, seen, closure, received, missing);
    ++sweeps;
    if (!(change > tolerance * largest)) break;
  }
  return sweeps;
}

}  // namespace thrifty::solver
