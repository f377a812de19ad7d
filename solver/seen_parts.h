#pragma once
/// The parts of a sender that a link's receiver sees (docs/solver.md S6, "The part of a sender a receiver sees").
/// A link carries F V B_s, with B_s the sender's mean; but a receiver that sees only part of a sender sees the lit
/// part (the wall beside a bookcase, not the strip behind it; a bookcase's outside, not the books in its shadow),
/// so the mean under-states what arrives; and a near receiver weights the parts of the sender near it more. For
/// every link whose sender has leaves below it, the open shadow-ray pairs name the leaves they end on, each with
/// its kernel weight; the transport then uses their weighted B. Built once the links are final; deterministic
/// (per link, no shared state).
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "solver/refine.h"
#include "solver/solver_state.h"

namespace thrifty::solver {

struct SeenLeaf {
  NodeId leaf = kNoNode;
  float weight = 0.0f;  ///< share of the link's open kernel weight; a link's shares sum to 1
};

struct SeenParts {
  std::vector<std::uint32_t> offsets;  ///< per link (same order as the links), size links + 1; empty if none
  std::vector<SeenLeaf> leaves;
  std::uint64_t rays = 0;              ///< shadow rays traced to find them
  std::vector<float> exposed;          ///< per node, exposed_shares(); empty: every node wholly exposed

  /// The radiosity the link's receiver sees of its sender: the weighted B of the seen leaves, or B_s.
  glm::vec3 sender_B(const std::vector<Node>& nodes, std::size_t link, NodeId sender) const {
    if (offsets.empty() || offsets[link] == offsets[link + 1]) return nodes[sender].B;
    glm::vec3 B(0.0f);
    for (std::uint32_t k = offsets[link]; k < offsets[link + 1]; ++k) B += leaves[k].weight * nodes[leaves[k].leaf].B;
    return B;
  }
};

/// Probes per leaf for its exposed share: a 4 x 4 stratified grid over the triangle.
inline constexpr int kExposedProbes = 16;

/// Probe k in [0, kExposedProbes) of a surface leaf: the centre of cell (k mod 4, k / 4) of its unit square,
/// Heitz-mapped onto the triangle.
glm::vec3 probe_point(const Node& leaf, int k);

/// True if point p of a surface with normal n lies pressed against another surface: two of three rays about n
/// meet the back of a surface first (p is inside a closed object: the floor under a block). `triangle`: the input
/// triangle p lies on, if known; the probe's offset is the tracer's epsilon there.
bool pressed(const InputGeometry& geometry, glm::vec3 p, glm::vec3 n, std::uint32_t triangle = kNoTriangle);

/// Columns of the finer grid of probes a leaf tries when every one of its kExposedProbes is pressed.
inline constexpr int kFineProbeColumns = 8;

/// Probes per edge, and bisection steps per open one, of the third tier of open_probes().
inline constexpr int kEdgeProbes = 16;
inline constexpr int kStripSteps = 8;

/// What of a leaf is not pressed against another surface: open points on it and the share of its area they stand
/// for.
struct OpenProbes {
  std::vector<glm::vec3> points;  ///< unpressed probes, where rays may leave the leaf
  float share = 0.0f;             ///< the leaf's exposed share of area
  int tested = 0;                 ///< pressed() tests made, three rays each
};

/// The open probes of a leaf, in three tiers, each tried only if the one before found none open: the
/// kExposedProbes grid (share: open over 16), the finer kFineProbeColumns^2 grid (the strip of a shelf board left
/// open in front of a row of books; open over 64), then kEdgeProbes probes along each edge, each open one bisected
/// towards the centroid to measure the width of the open strip there (a book's bottom overhanging a plinth by 5 mm
/// of its 29 cm; the share is the strips' area). docs/solver.md S6, "Leaves across a contact".
OpenProbes open_probes(const InputGeometry& geometry, const Node& leaf);

/// The share of each surface node's area that is not pressed against another surface (the floor under a block, a
/// board under a book): what a leaf's links average over includes that hidden part, where no light arrives, so the
/// light of the part that exists is the average over this share (docs/solver.md S6, "Leaves across a contact").
/// Per node (clusters 1); 1 for a node no probe finds pressed. Deterministic.
std::vector<float> exposed_shares(const SolverState& state);

/// The seen leaves of every link with some visibility whose sender is not a leaf.
SeenParts find_seen_parts(const SolverState& state, const WorkLinks& links);

}  // namespace thrifty::solver
