#pragma once
/// Rendering a point (paper 2.5; docs/gather.md G6): per sender of the three vertices, the sample count is the
/// barycentric blend of the vertex counts (N_min = 1, fractional last weight), and each vertex contributes its
/// own estimate weighted by its barycentric coordinate: an interpolated term takes the vertex's value, a
/// sampled term the value resampled at the point. The result is continuous across edges.
/// Const and thread-safe; scratch is per thread.
#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "gather/final_gather/costs.h"
#include "gather/final_gather/sender_sampler.h"
#include "gather/final_gather/vertex_senders.h"

namespace thrifty::gather {

/// All vertex sender lists as one CSR array.
struct VertexData {
  std::vector<std::uint32_t> offsets{0};
  std::vector<VertexSender> senders;
  std::vector<glm::vec3> interpolated;  ///< per vertex, sum of Eu V over its senders with no class bit (thrifty)
  std::vector<float> interpolated_share;  ///< per vertex, sum of view V over the same senders (docs/gather.md,
                                          ///< "The closure at a point")
  std::vector<float> interpolated_reflected;  ///< per vertex, sum of Y(Eu V) times the sender's reflecting share

  std::span<const VertexSender> at(std::uint32_t v) const {
    return {senders.data() + offsets[v], senders.data() + offsets[v + 1]};
  }
};

/// Per-thread buffers of the point shader.
struct PointScratch {
  struct Entry {
    solver::NodeId sender;
    const VertexSender* at[3];
    std::int32_t request;
    bool skip_V = false;  ///< V resampled only for an occupied shaft (kShaftOnly) and this point's shaft is empty
  };
  std::vector<Entry> entries;     ///< the senders of the three corner lists of `merged` that some corner resamples
  std::uint32_t merged = ~0u;     ///< the triangle `entries` belong to (consecutive pixels often share one)
  std::vector<SenderRequest> requests;
  std::vector<SenderResult> results;
  SamplerScratch sampler;
  std::vector<solver::NodeId> shaft_hints;  ///< per sender id, the blocker the last point test found (a hint only)
};

struct ShaftIndex;

class PointShader {
 public:
  /// `brute`: every sender resampled, F and V, at its full share N_x (the classic importance-weighted gather).
  /// With `solution`, a sender whose V every resampling corner holds as kShaftOnly is resampled only at points
  /// whose own shaft to it is occupied (point_shaft_occupied); elsewhere the corners' V is kept. `index`
  /// (make_shaft_index of `solution`) only speeds those tests up.
  PointShader(const solver::LeafMesh& mesh, const VertexData& data, const SenderSampler& sampler, bool brute,
              const solver::Solution* solution = nullptr, const ShaftIndex* index = nullptr);

  /// Irradiance (W/m^2 RGB) at `r`, a point of leaf-mesh triangle `triangle` with barycentrics `l`
  /// (l[i] the weight of the triangle's corner i). Deterministic.
  glm::vec3 irradiance(std::uint32_t triangle, glm::vec3 l, const ReceiverPoint& r, SampleCounts& counts,
                       GatherTimers& timers, PointScratch& scratch) const;

 private:
  void merge_senders(std::uint32_t triangle, PointScratch& scratch) const;
  glm::vec3 combine(const VertexSender* const at[3], glm::vec3 l, const SenderResult* result, bool skip_V,
                    bool traced, float& share) const;
  glm::vec3 close(std::uint32_t triangle, glm::vec3 E, float share, float reflected) const;

  const solver::LeafMesh& mesh_;
  const VertexData& data_;
  const SenderSampler& sampler_;
  bool brute_;
  const solver::Solution* solution_;
  const ShaftIndex* index_;
};

}  // namespace thrifty::gather
