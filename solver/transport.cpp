#include "solver/transport.h"

#include <algorithm>
#include <cmath>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>
#include <tbb/parallel_for.h>

namespace thrifty::solver {
namespace {

// Paper 2 / docs/solver.md S3, gather: H_r = sum over links into r of F * V * B_s (front emission only).
// With seen parts, a link carries the B of the sender's leaves that its receiver sees (docs/solver.md S6).
void gather(std::vector<Node>& nodes, const std::vector<WorkLink>& links, const std::vector<std::uint32_t>& offsets,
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

// Paper 2 / docs/solver.md S3, push of a cluster's irradiance to its surfaces. A cluster gathers the mean over its
// members' orientations; pushing that mean down as is lit a sphere's unlit side and darkened its lit one. So each
// arrival travels down the cluster tree and every input triangle takes its own cosine and distance. An arrival
// that every surface of a small, distant subtree faces is linear in the normal there: it is summed into the
// subtree's matrix (rows RGB, columns xyz), with the direction and distance from the subtree's centroid. The
// others travel further down one by one.
class ClusterPush {
 public:
  ClusterPush(const SolverState& state, const std::vector<WorkLink>& links, const std::vector<std::uint32_t>& offsets,
              const SeenParts& seen, std::vector<glm::vec3>& received)
      : nodes_(state.solution.nodes), extra_(state.extra), links_(links), offsets_(offsets), seen_(seen),
        received_(received) {}

  void run(NodeId root) {
    received_.assign(nodes_.size(), glm::vec3(0.0f));
    pending_.clear();
    if (root != kNoNode && nodes_[root].kind == NodeKind::cluster) visit(root, glm::mat3(0.0f), 0);
  }

 private:
  // Files arrival `a` at cluster `c`: into the matrix, onto the pending list, or nowhere (every surface faces
  // away).
  void file(NodeId c, const Arrival& a, glm::mat3& linear) {
    glm::vec3 d = a.y - nodes_[c].centroid;
    float d2 = glm::dot(d, d);
    if (!(d2 > 0.0f)) return;
    d /= std::sqrt(d2);
    switch (side_towards(nodes_[c], extra_[c], d)) {
      case Side::front:
        if (nodes_[c].radius * nodes_[c].radius <= kLinearRadius2 * d2) linear += glm::outerProduct(a.w / d2, d);
        else pending_.push_back(a);
        break;
      case Side::both: pending_.push_back(a); break;
      case Side::back: break;
    }
  }

  void add_own_links(NodeId c, glm::mat3& linear) {
    const Node& node = nodes_[c];
    for (std::uint32_t k = offsets_[c]; k < offsets_[c + 1]; ++k) {
      const WorkLink& l = links_[k];
      const Node& s = nodes_[l.link.sender];
      glm::vec3 d = s.centroid - node.centroid;
      glm::vec3 w = (4.0f * l.link.F * l.link.V * glm::dot(d, d)) * seen_.sender_B(nodes_, k, l.link.sender);
      if (!(w.x > 0.0f || w.y > 0.0f || w.z > 0.0f)) continue;
      file(c, {s.centroid, w}, linear);
    }
  }

  void visit(NodeId c, glm::mat3 linear, std::size_t first) {
    add_own_links(c, linear);
    const std::size_t last = pending_.size();
    const Node& node = nodes_[c];
    for (std::uint32_t i = 0; i < node.child_count; ++i) {
      const NodeId child = node.first_child + i;
      const Node& ch = nodes_[child];
      if (ch.kind == NodeKind::surface) {
        received_[child] = at_surface(ch, linear, first, last);
        continue;
      }
      glm::mat3 child_linear = linear;
      for (std::size_t k = first; k < last; ++k) file(child, pending_[k], child_linear);
      visit(child, child_linear, last);
      pending_.resize(last);
    }
  }

  glm::vec3 at_surface(const Node& s, const glm::mat3& linear, std::size_t first, std::size_t last) const {
    glm::vec3 H = linear * s.normal;
    for (std::size_t k = first; k < last; ++k) {
      glm::vec3 d = pending_[k].y - s.centroid;
      float d2 = glm::dot(d, d);
      if (!(d2 > 0.0f)) continue;
      float c = glm::dot(s.normal, d) / std::sqrt(d2);
      H += (std::max(0.0f, c) / d2) * pending_[k].w;
    }
    return glm::max(H, glm::vec3(0.0f));
  }

  const std::vector<Node>& nodes_;
  const std::vector<NodeExtra>& extra_;
  const std::vector<WorkLink>& links_;
  const std::vector<std::uint32_t>& offsets_;
  const SeenParts& seen_;
  std::vector<glm::vec3>& received_;
  std::vector<Arrival> pending_;
};

// Paper 2 / docs/solver.md S3, push-pull: surfaces push their irradiance down as is, input triangles take what
// their clusters received along their own normal (ClusterPush), leaves take B = Be + rho * H, parents pull the
// area-weighted mean. Children always follow their parent in `nodes`.
// Returns the largest change of a leaf's Y(B) and the largest leaf Y(B).
std::pair<float, float> push_pull(SolverState& state, const std::vector<WorkLink>& links,
                                  const std::vector<std::uint32_t>& offsets, const SeenParts& seen,
                                  std::vector<glm::vec3>& pushed, std::vector<glm::vec3>& area_B) {
  std::vector<Node>& nodes = state.solution.nodes;
  const std::size_t n = nodes.size();
  ClusterPush(state, links, offsets, seen, pushed).run(state.solution.root);
  area_B.assign(n, glm::vec3(0.0f));
  float change = 0.0f, largest = 0.0f;
  for (std::size_t i = 0; i < n; ++i) {
    Node& node = nodes[i];
    if (node.kind == NodeKind::cluster) continue;
    const bool under_surface = node.parent != kNoNode && nodes[node.parent].kind == NodeKind::surface;
    // docs/solver.md S6, leaves across a contact: a node's links average over its pressed part too, where no light
    // arrives; the part that exists takes that average over its exposed share.
    const float share = seen.exposed.empty() ? 1.0f : seen.exposed[i];
    const glm::vec3 own = share > 0.0f ? node.H / share : glm::vec3(0.0f);
    pushed[i] = own + (under_surface ? pushed[node.parent] : pushed[i]);
    if (!node.is_leaf()) continue;
    glm::vec3 B = share > 0.0f ? node.Be + node.rho * pushed[i] : node.Be;
    change = std::max(change, std::fabs(luminance(B) - luminance(node.B)));
    largest = std::max(largest, luminance(B));
    node.B = B;
  }
  for (std::size_t i = n; i-- > 0;) {
    Node& node = nodes[i];
    if (!node.is_leaf()) node.B = area_B[i] / node.area;
    if (node.parent != kNoNode) area_B[node.parent] += node.area * node.B;
  }
  return {change, largest};
}

}  // namespace

void index_links(std::vector<WorkLink>& links, std::size_t node_count, std::vector<std::uint32_t>& offsets) {
  std::sort(links.begin(), links.end(), [](const WorkLink& a, const WorkLink& b) {
    return a.link.receiver != b.link.receiver ? a.link.receiver < b.link.receiver : a.link.sender < b.link.sender;
  });
  offsets.assign(node_count + 1, 0);
  for (const WorkLink& w : links) ++offsets[w.link.receiver + 1];
  for (std::size_t i = 0; i < node_count; ++i) offsets[i + 1] += offsets[i];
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

int solve_links(SolverState& state, const std::vector<WorkLink>& links, const std::vector<std::uint32_t>& offsets,
                const SeenParts& seen, double tolerance, int max_sweeps, const scene::Progress& progress) {
  std::vector<Node>& nodes = state.solution.nodes;
  std::vector<glm::vec3> pushed, area_B;
  int sweeps = 0;
  while (sweeps < max_sweeps && !progress.cancelled()) {
    gather(nodes, links, offsets, seen);
    auto [change, largest] = push_pull(state, links, offsets, seen, pushed, area_B);
    ++sweeps;
    if (!(change > tolerance * largest)) break;
  }
  return sweeps;
}

}  // namespace thrifty::solver
