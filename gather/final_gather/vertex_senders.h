#pragma once
/// Per-vertex sender lists (paper 2.2, 2.4; docs/gather.md G2, G3): the union of the leaf links of the triangles
/// around a vertex, lifted to one hierarchy level, irradiance-type values averaged over P(v) (a patch without the
/// link counts 0) and variation-type values maximised; the sample numbers N_vs = mean over P(v) of
/// N * Eu_ts / sum_s' Eu_ts'. Plain data; built in parallel, then read-only.
#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "gather/final_gather/leaf_links.h"
#include "solver/solution.h"

namespace thrifty::gather {

/// P(v) (the triangles around each vertex) and Nb(v) (its 1-ring neighbours) of the leaf mesh, as CSR lists.
struct VertexAdjacency {
  std::vector<std::uint32_t> triangle_offsets, triangles;  ///< P(v) = triangles[triangle_offsets[v], +1)
  std::vector<std::uint32_t> neighbour_offsets, neighbours;  ///< Nb(v), sorted

  std::span<const std::uint32_t> around(std::uint32_t v) const {
    return {triangles.data() + triangle_offsets[v], triangles.data() + triangle_offsets[v + 1]};
  }
  std::span<const std::uint32_t> ring(std::uint32_t v) const {
    return {neighbours.data() + neighbour_offsets[v], neighbours.data() + neighbour_offsets[v + 1]};
  }
  std::size_t vertex_count() const { return triangle_offsets.empty() ? 0 : triangle_offsets.size() - 1; }
};

/// Builds P(v) and Nb(v) from the leaf mesh's indices. Deterministic.
VertexAdjacency build_vertex_adjacency(const solver::LeafMesh& mesh);

/// Class bits of a (vertex, sender) pair (paper 2.3): which term is resampled; both clear = interpolated.
inline constexpr std::uint8_t kSampleF = 1;
inline constexpr std::uint8_t kSampleV = 2;
/// With kSampleV: V is resampled only because an occupied shaft may hide a shadow between the corners (no
/// measured variation); a point whose own shaft to the sender is empty keeps the corners' V (docs/gather.md).
inline constexpr std::uint8_t kShaftOnly = 4;

/// One sender of a vertex (36 bytes). Before the vertex pass, V holds the links' FF-weighted V over P(v).
struct VertexSender {
  solver::NodeId sender = solver::kNoNode;
  float N = 0.0f;              ///< N_vs: real-valued sample count (paper 2.4)
  glm::vec3 Eu{0.0f};          ///< unoccluded irradiance at the vertex, B_s F_vs (W/m^2 RGB)
  float V = 0.0f;              ///< visibility at the vertex, V_vs
  std::uint8_t classes = 0;    ///< kSampleF | kSampleV
  std::uint8_t shaft = 0;      ///< 1 if the shaft from some triangle of P(v) to the sender is occupied (leaf links)
  float view = 0.0f;           ///< share of the vertex's view the sender fills, unoccluded (SenderResult::view)
  float seen = 1.0f;           ///< the seen-part factor c in Eu (SenderResult::seen), for points that sample F
                               ///< without tracing V (docs/gather.md, "The part of a sender a point sees")
};

/// What the links say about a (vertex, sender) pair, for the link oracle (eq. 3, 4), RGB exitance / rho.
struct LinkVariation {
  glm::vec3 dF{0.0f};  ///< max over P(v) of B_s V_ts (Fmax - Fmin)
  glm::vec3 dV{0.0f};  ///< max over P(v) of B_s F_ts min(1, h_t / P_ts) for partial links
  glm::vec3 dV_shaft{0.0f};  ///< max over P(v) of B_s F_ts if the sender's shaft is occupied: the full swing
};

/// The senders of one vertex, sorted by sender id, plus its link-based figures.
struct VertexSenderList {
  std::vector<VertexSender> senders;
  std::vector<LinkVariation> variation;  ///< same order; filled only when asked for
  std::vector<std::uint8_t> invisible;   ///< same order: 1 if V = 0 at v (links' V, then the vertex pass's)
};

/// Builds the list of vertex v from the pushed links of its triangles (`links` must hold all of P(v)). Senders present at several
/// levels are lifted to the topmost one present (so the list never counts a region twice). Senders with V = 0
/// on every patch around v are kept but flagged `invisible`, for drop_invisible_senders. Eu and V are left for
/// the vertex pass. Deterministic. Without `extras` the links' bounds and shaft flags are not read (the list's
/// variations are 0, no sender is flagged `shaft`): for a vertex without the vertex pass, which never reads them,
/// so that its list is the same whichever of its triangles the push gave them.
VertexSenderList collect_vertex_senders(const solver::Solution& solution, const VertexAdjacency& adjacency,
                                        const LeafLinkTable& links, std::uint32_t v, int N,
                                        bool with_variation, bool extras = true);


/// Paper 2.2: drops the senders flagged invisible at v, except those that some 1-ring neighbour holds as
/// visible: the shadow boundary then runs between v and u, and the oracle must see V change there. A kept
/// sender gets the full swing as its link visibility variation (eq. 4 with factor 1). Returns the number dropped.
/// The final gather calls it after the vertex pass has re-set the flags from its own shadow rays: an HR link
/// whose few rays were all blocked says V = 0 where the receiver sees part of the sender. `known` (one flag per
/// vertex, or empty for all): the vertices whose flags that pass set. Nothing is dropped at any other vertex,
/// and as a neighbour it counts as seeing every sender.
std::size_t drop_invisible_senders(const VertexAdjacency& adjacency, std::vector<VertexSenderList>& lists,
                                   std::span<const std::uint8_t> known = {});

}  // namespace thrifty::gather
