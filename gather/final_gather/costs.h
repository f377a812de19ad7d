#pragma once
/// The plain records the final gather shares with its callers: what a shading point cost, the seconds a thread
/// spent, a receiving point, and the figures of the preparation and of the points; and the one interface a caller
/// implements, the exchange through which the processes of a job share the preparation. Kept apart from the facade
/// so that no module includes final_gather.h for a type. The figures flow forward: the caller puts them into the
/// statistics bag once (add_to_statistics in final_gather.h); nothing reads them back from it.
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

namespace thrifty::gather {

/// What one shading point cost, as the paper counts it (Table 1).
struct SampleCounts {
  double visibility = 0.0;   ///< shadow rays traced
  double form_factor = 0.0;  ///< form-factor kernel or analytic evaluations
};

/// Seconds spent, per thread.
struct GatherTimers {
  double visibility = 0.0;
  double form_factor = 0.0;
};

/// A receiving point.
struct ReceiverPoint {
  glm::vec3 x{0.0f};
  glm::vec3 n{0.0f, 0.0f, 1.0f};  ///< front normal
};

/// What one process of a shared preparation (preparation_split.h) did with its share.
struct PartFigures {
  double vertices_listed = 0.0;     ///< listed vertices in its share: their lists (and push) were its work
  double vertices_prepared = 0.0;   ///< of those, with the vertex pass
  double vertices_classified = 0.0; ///< of those, classified
  double vertices_reused = 0.0;     ///< lists copied from its own cache
  double leaf_links = 0.0;          ///< pushed by it
  double vertex_shadow_rays = 0.0;  ///< traced by its vertex pass
  double seconds = 0.0;             ///< wall seconds of its share: push, lists, vertex pass, classification
  double exchange_seconds = 0.0;    ///< wall seconds in the lists' exchange (waiting for the slowest part included)
  double exchange_bytes = 0.0;      ///< bytes it contributed to both exchanges
};

/// What the preparation of a final gather counted and timed (their keys: docs/gather.md, decision 9). When the
/// processes of a job share it, the counts are the job's (the same as one process's) and the seconds this
/// process's; `parts` holds each process's share.
struct PreparationFigures {
  bool thrifty = false;               ///< false for brute: the vertex pass and classification figures stay 0
  double vertices = 0.0;              ///< of the leaf mesh
  double vertices_listed = 0.0;       ///< with a sender list
  double vertices_prepared = 0.0;     ///< with the vertex pass
  double vertices_resampled = 0.0;    ///< corners left to full resampling
  double vertices_reused = 0.0;       ///< listed vertices whose list an earlier render of the solution made
  double leaf_links = 0.0;            ///< pushed, summed over the chunks
  double senders_per_vertex = 0.0;    ///< mean over the listed vertices
  double vertex_shadow_rays = 0.0;    ///< traced by the vertex pass (thrifty)
  double dropped_invisible_senders = 0.0;  ///< (thrifty)
  double fraction_vis_sampled = 0.0, fraction_ff_sampled = 0.0;  ///< sample-weighted shares resampled (thrifty)
  double pairs_vis_sampled = 0.0, pairs_ff_sampled = 0.0;        ///< unweighted shares (thrifty)
  double push_seconds = 0.0;          ///< wall seconds of the push
  double lists_seconds = 0.0;         ///< wall seconds of the sender lists without the push
  double vertex_pass_seconds = 0.0;   ///< wall seconds of the vertex pass (thrifty)
  double vertex_seconds = 0.0;        ///< lists, vertex pass and drop, without the push
  double classify_seconds = 0.0;      ///< wall seconds of the classification
  GatherTimers vertex_pass_threads;   ///< thread-seconds of sampling inside the vertex pass (thrifty)
  std::vector<PartFigures> parts;     ///< per process of a shared preparation, part 0 first; empty: one process
  double exchange_bytes = 0.0;        ///< shared: the bytes every part contributed to both exchanges
  double exchange_seconds = 0.0;      ///< shared: this process's wall seconds in both exchanges
};

/// What the processes of a job share a final gather's preparation through (preparation_split.h); one object per
/// process. all_gather is collective: every part calls it the same number of times, in the same order, from one
/// thread.
class PreparationExchange {
 public:
  virtual ~PreparationExchange() = default;
  virtual int part() const = 0;   ///< this process, 0 ... parts() - 1
  virtual int parts() const = 0;  ///< the processes that share the preparation
  /// Every part's `mine`, part 0 first.
  virtual std::vector<std::vector<std::uint8_t>> all_gather(std::vector<std::uint8_t> mine) = 0;
};

/// Thread-seconds spent in FinalGather::radiance so far, summed over the threads.
struct PointTimes {
  double visibility = 0.0;   ///< building and tracing the shadow-ray batches
  double form_factor = 0.0;  ///< the F^S estimates
  double rest = 0.0;         ///< merging the vertex lists and blending
};

}  // namespace thrifty::gather
