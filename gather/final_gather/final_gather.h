#pragma once
/// The final gather over the HR solution: `thrifty` (paper section 2) and `brute` (every sender resampled at its
/// full share of N). Built once per render (push, vertex pass, classification), then asked for the radiance at
/// points of the leaf mesh from any number of threads.
#include <cstdint>
#include <memory>
#include <span>

#include <glm/vec3.hpp>

#include "gather/final_gather/costs.h"
#include "gather/final_gather/sender_list_cache.h"
#include "gather/final_gather/surface_textures.h"
#include "lang/scene/progress.h"
#include "lang/scene/settings.h"
#include "lang/scene/statistics.h"
#include "solver/input_geometry.h"
#include "solver/solution.h"

namespace thrifty::gather {

class FinalGather {
 public:
  /// Prepares the gather: pushes links to the leaves (paper 2.2), builds per-vertex sender lists, sample numbers
  /// (2.4) and, for method thrifty, the classification (2.3); preparation() tells what that counted and took.
  /// `settings.gather.method` must be thrifty or brute.
  /// `samples` (per leaf-mesh triangle, the number of pixel samples that shade it; empty: every triangle, each
  /// as if seen by many) says what radiance() will be asked about: only the corners of triangles with samples get
  /// sender lists, and the vertex pass and classification only where enough samples share a corner to repay
  /// them (plus the 1-ring the vertex oracle compares with); other corners resample every sender, as brute does.
  /// `lists` (optional, of this solution, used by one gather at a time) gives the sender lists earlier renders
  /// made and keeps this one's (sender_list_cache.h); the gather is the same bit for bit with or without it.
  /// `textures` (optional, outliving the gather): radiance() reflects the irradiance with the texture's
  /// reflectance at the point instead of the element's mean (docs/rendering.md, "Textures").
  /// `exchange` (optional, with more than one part): the processes of one job share the preparation
  /// (preparation_split.h); every part must construct its gather with the same arguments but the cache, and
  /// each ends with the same gather as one process. The cache then holds this process's share of the lists.
  FinalGather(const solver::InputGeometry& geometry, const solver::Solution& solution,
              const scene::Settings& settings, scene::Progress& progress,
              std::span<const std::uint32_t> samples = {}, SenderListCache* lists = nullptr,
              const SurfaceTextures* textures = nullptr, PreparationExchange* exchange = nullptr);
  ~FinalGather();
  FinalGather(const FinalGather&) = delete;
  FinalGather& operator=(const FinalGather&) = delete;

  /// Outgoing radiance (B / pi) at the point of leaf-mesh triangle `triangle` with barycentrics (u, v)
  /// (p = (1-u-v) v0 + u v1 + v v2). `triangle` must be one with samples; any other
  /// gets its HR radiosity (B / pi of its leaf). Thread-safe; deterministic for the same arguments.
  glm::vec3 radiance(std::uint32_t triangle, float u, float v, SampleCounts& counts) const;

  /// The counts and timings of the preparation.
  const PreparationFigures& preparation() const;

  /// The per-point timings accumulated by radiance() so far. Not to be called while radiance() runs.
  PointTimes point_times() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Puts the preparation's figures into `stats` under "gather.*" and "time.gather.*" (docs/gather.md, decision
/// 9); the figures of the vertex pass and the classification only for method thrifty.
void add_to_statistics(const PreparationFigures& figures, scene::Statistics& stats);

/// Puts the per-point timings into `stats` as "time.gather.vis", ".ff" and ".rest".
void add_to_statistics(const PointTimes& times, scene::Statistics& stats);

}  // namespace thrifty::gather
