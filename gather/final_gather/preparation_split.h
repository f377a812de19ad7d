#pragma once
/// The final gather's preparation shared among the processes of one job (`mpirun`, docs/cli.md "Many machines").
/// Every process assigns the roles from the whole image's counts (preparation.h, step 1: the same everywhere), then
/// takes a fixed share of the listed vertices (blocks of consecutive ids of about equal estimated cost, dealt in
/// turn) and makes their sender lists (with the push) and vertex pass. The processes exchange those lists; each drops the invisible
/// senders over all of them, classifies its own share, and the processes exchange the class bits. A vertex's list
/// and vertex-pass values depend on the vertex alone, its drop and classes on its own list and those of its 1-ring,
/// which every process holds by then: so every process ends with the data one process prepares, bit for bit,
/// whatever the number of parts and threads. What travels is plain bytes in a fixed order; the transport
/// (PreparationExchange in costs.h; MPI in gather/cli) is the caller's.
#include <cstdint>
#include <span>
#include <vector>

#include "gather/final_gather/costs.h"
#include "gather/final_gather/preparation.h"
#include "gather/final_gather/vertex_senders.h"
#include "solver/solution.h"

namespace thrifty::gather {

/// The fixed split: the listed vertices in blocks of consecutive ids of about equal estimated cost, dealt to the
/// parts in turn (block b to part b mod parts), so that a region dearer than the estimate says is shared out too.
struct VertexSplit {
  int parts = 1;
  std::vector<std::uint32_t> bounds;  ///< blocks + 1 ids: block b holds the vertices with ids in [bounds[b], bounds[b + 1])

  /// The ids of `ids` (ascending) in part `part`'s blocks, ascending.
  std::vector<std::uint32_t> share(std::span<const std::uint32_t> ids, int part) const;
};

/// At most this many blocks a part, and blocks of at least about this many listed vertices (a triangle around
/// vertices of two blocks is pushed twice).
inline constexpr int kBlocksPerPart = 16;
inline constexpr std::size_t kBlockVertices = 64;

/// The split of `roles.listed` among `parts`. The estimated cost of a vertex: the links the push brings to the
/// triangles around it (each triangle's shared among its three corners) and, with the vertex pass, N samples plus
/// one per link of a triangle around it. Depends on the solution, the roles, N and `parts` only, never on timings
/// or threads.
VertexSplit split_vertices(const solver::Solution& solution, const VertexAdjacency& adjacency,
                           const VertexRoles& roles, int N, int parts);

/// The ids of `ids` (ascending) in [begin, end).
std::span<const std::uint32_t> ids_within(std::span<const std::uint32_t> ids, std::uint32_t begin, std::uint32_t end);

/// The lists of `listed` (one part's share, ascending) as bytes: per vertex its id, senders and invisible flags.
/// The link variations stay behind: only the part that classifies a vertex reads them.
std::vector<std::uint8_t> encode_lists(int part, std::span<const std::uint32_t> listed,
                                       const std::vector<VertexSenderList>& lists);

/// Puts part `part`'s lists into `lists`. Throws std::runtime_error unless the bytes hold exactly the lists of
/// `listed` in that order, made by that part (a lost, added or reordered vertex, or a part's bytes in another's
/// place).
void decode_lists(std::span<const std::uint8_t> bytes, int part, std::span<const std::uint32_t> listed,
                  std::vector<VertexSenderList>& lists);

/// The class bits of `classified` (one part's share, ascending; classes[v] in list order) as bytes, with the
/// part's figures.
std::vector<std::uint8_t> encode_classes(int part, std::span<const std::uint32_t> classified,
                                         const std::vector<std::vector<std::uint8_t>>& classes,
                                         const PartFigures& figures);

/// Puts part `part`'s class bits into `classes` and returns its figures. Throws std::runtime_error unless the
/// bytes hold the bits of exactly `classified`, in order, each as long as the vertex's list in `lists`.
PartFigures decode_classes(std::span<const std::uint8_t> bytes, int part, std::span<const std::uint32_t> classified,
                           const std::vector<VertexSenderList>& lists,
                           std::vector<std::vector<std::uint8_t>>& classes);

}  // namespace thrifty::gather
