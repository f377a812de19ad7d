#pragma once
/// The final gather's preparation as named steps over plain data (paper 2.2 - 2.4): which vertices the pixels
/// need, the sender lists, the vertex pass, the classification, and the flat per-vertex array the point shader
/// reads. Each step takes what it needs and returns what it made with its counts and timings; FinalGather
/// chains them. Each step runs in parallel over vertices, every item independent, so results do not depend on
/// the thread count.
#include <cstdint>
#include <span>
#include <vector>

#include "gather/final_gather/costs.h"
#include "gather/final_gather/point_shader.h"
#include "gather/final_gather/sender_list_cache.h"
#include "gather/final_gather/sender_sampler.h"
#include "gather/final_gather/vertex_senders.h"
#include "lang/scene/progress.h"
#include "solver/solution.h"

namespace thrifty::gather {

/// What a vertex needs (bits), by how the pixels use it.
enum VertexNeeds : std::uint8_t {
  kList = 1,     ///< a sender list (every corner of a seen triangle)
  kValues = 2,   ///< the vertex pass (a corner that many samples share, and the 1-ring the vertex oracle reads)
  kClasses = 4,  ///< a classification
  kCorner = 8,   ///< a corner of a seen triangle (the shader reads it)
};

/// A corner earns the vertex pass (about N + |S| shadow rays, one brute point's worth) only if at least this many
/// pixel samples share it (a sample on a triangle counts 1/3 for each corner); below, its senders are all resampled.
inline constexpr float kMinVertexSamples = 2.0f;

/// Step 1's result: the needs of every vertex and the vertex sets they give.
struct VertexRoles {
  std::vector<std::uint8_t> needs;      ///< VertexNeeds bits per leaf-mesh vertex
  std::vector<std::uint32_t> listed;    ///< the vertices that need a list, ascending
  std::vector<std::uint32_t> valued;    ///< the vertices that get the vertex pass, ascending
  std::vector<std::uint8_t> prepared;   ///< per leaf-mesh triangle: 1 if its corners have lists
  std::size_t resampled = 0;            ///< corners left to full resampling (no classification), thrifty only
};

/// Step 1: what each vertex needs. `samples` per leaf-mesh triangle (empty or of another size: every triangle, as
/// if seen by many): corners of seen triangles get lists; with `thrifty`, those shared by kMinVertexSamples
/// samples get the vertex pass and classes, and with `vertex_oracle` their 1-ring gets lists and the vertex pass.
VertexRoles assign_roles(const solver::LeafMesh& mesh, const VertexAdjacency& adjacency,
                         std::span<const std::uint32_t> samples, bool thrifty, bool vertex_oracle);

/// Step 2's result: a sender list per vertex (empty where none is needed).
struct SenderLists {
  std::vector<VertexSenderList> lists;  ///< per leaf-mesh vertex
  std::size_t leaf_links = 0;           ///< leaf links pushed, summed over the chunks
  std::size_t reused = 0;               ///< lists copied from the cache (no push)
  double push_seconds = 0.0;            ///< wall seconds of the push
};

/// Step 2 (paper 2.2, 2.4): links pushed to the triangles around `listed` (F recomputed, visibility reused),
/// then each listed vertex's senders and sample numbers for N samples; `with_shafts` (thrifty) marks the senders
/// whose shaft from a triangle around the vertex is occupied (shaft_occupied). Works in chunks of vertices to bound the
/// memory of the pushed links. Stops early if progress is cancelled. With a `cache` (of this solution), a vertex
/// whose list it holds gets a copy, the same list bit for bit, and the lists made here are kept in it. `full`
/// (per leaf-mesh vertex, or empty for every vertex): the vertices whose lists need the variations and shaft flags
/// (those with the vertex pass, which alone read them); the others get lists without them (collect_vertex_senders'
/// `extras`), and their triangles are pushed without bounds and shaft tests unless a full vertex lies around them.
SenderLists collect_sender_lists(const solver::Solution& solution, const VertexAdjacency& adjacency,
                                 std::span<const std::uint32_t> listed, int N, bool with_variation,
                                 scene::Progress& progress, bool with_shafts = false,
                                 SenderListCache* cache = nullptr, std::span<const std::uint8_t> full = {});

/// Step 3's figures.
struct VertexPassCosts {
  double shadow_rays = 0.0;  ///< traced by the pass
  GatherTimers threads;      ///< thread-seconds of sampling
};

/// Step 3 (paper 2.4): the irradiance at each vertex of `valued` from ceil(N_vs) fixed samples per sender, with
/// the estimator the point shader uses; sets Eu, V and the invisible flags of `lists`.
VertexPassCosts vertex_irradiance(const solver::Solution& solution, const VertexAdjacency& adjacency,
                                  const SenderSampler& sampler, std::span<const std::uint32_t> valued,
                                  std::vector<VertexSenderList>& lists, scene::Progress& progress);

/// Step 4's parameters.
struct ClassifyParameters {
  bool link_oracle = false;    ///< eq. 3-5 from the links; else eq. 1-2 from the vertex values
  float display_scale = 1.0f;  ///< exposure / pi
  float jnd = 1.0f;            ///< the colour test's threshold, Delta E*ab
};

/// Step 4's figures: the shares of the (corner, sender) pairs whose V / F is resampled.
struct ClassShares {
  double fraction_vis = 0.0, fraction_ff = 0.0;  ///< weighted by N_vs
  double pairs_vis = 0.0, pairs_ff = 0.0;        ///< unweighted
};

/// Step 4 (paper 2.3): the oracle and colour test at every vertex with kClasses, then the class bits of every
/// corner (a corner without a classification resamples both terms). vertex_classes, then apply_classes.
ClassShares classify_vertices(const solver::Solution& solution, const VertexAdjacency& adjacency,
                              const SenderSampler& sampler, std::span<const std::uint8_t> needs,
                              std::vector<VertexSenderList>& lists, const ClassifyParameters& parameters);

/// Step 4's first half: the class bits of the senders of each vertex of `vertices` with kClasses, in list order
/// (empty for every other vertex); reads the lists of the vertex and, with the vertex oracle, of its 1-ring. Each
/// vertex's bits depend on those lists alone, so a process that holds them may classify any share.
std::vector<std::vector<std::uint8_t>> vertex_classes(const solver::Solution& solution,
                                                      const VertexAdjacency& adjacency, const SenderSampler& sampler,
                                                      std::span<const std::uint8_t> needs,
                                                      const std::vector<VertexSenderList>& lists,
                                                      const ClassifyParameters& parameters,
                                                      std::span<const std::uint32_t> vertices);

/// Step 4's second half: sets the class bits of every corner's senders from `classes` (kClasses vertices) or to
/// both terms resampled (other corners), and returns the shares.
ClassShares apply_classes(std::span<const std::uint8_t> needs, const std::vector<std::vector<std::uint8_t>>& classes,
                          std::vector<VertexSenderList>& lists);

/// Step 5: the lists as one CSR array for the point shader, each list freed once copied so the two never
/// coexist whole; with `thrifty`, also the per-vertex sums of the interpolated pairs' irradiance and share of
/// view, and with `reflecting` (per node, solver::ClosureShares) the luminance of their irradiance from
/// reflecting senders. Returns the senders copied.
std::size_t flatten_lists(std::vector<VertexSenderList>& lists, bool thrifty, VertexData& data,
                          std::span<const float> reflecting = {});

/// The receiving point of vertex v: nudged a little into its fan, with the normal of a triangle around it.
ReceiverPoint vertex_point(const solver::Solution& solution, const VertexAdjacency& adjacency, std::uint32_t v);

}  // namespace thrifty::gather
