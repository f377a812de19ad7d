#pragma once
/// Ray queries against a triangle soup, for every stage after the language. Embree (3.13) stays inside
/// ray_tracer.cpp; nothing here names an Embree type. Built once, then queried from any number of threads.
#include <cstdint>
#include <limits>
#include <memory>
#include <span>

#include <glm/vec3.hpp>

namespace thrifty::solver {

/// A segment whose interior is tested for blockers.
struct Segment {
  glm::vec3 from;
  glm::vec3 to;
};

/// The nearest hit along a ray. Barycentrics: p = (1 - u - v) * corner0 + u * corner1 + v * corner2.
struct Hit {
  bool valid = false;
  float t = 0.0f;
  std::uint32_t triangle = 0;  ///< index into the soup the tracer was built from
  float u = 0.0f;
  float v = 0.0f;
};

class RayTracer {
 public:
  /// Builds a robust Embree scene over `corners` (three per triangle, world space). Triangle i with
  /// `front_only[i] != 0` (the span may be empty: none) is one side of a double-sided surface whose other side is a
  /// coincident triangle of opposite winding: intersect() and nearest_blocker_to_end() never report its back, so a
  /// ray meets the side that faces it; it blocks segments from either side. Triangle i with `no_shadow[i] != 0`
  /// (POV-Ray's `no_shadow`; the span may be empty: none) is met by intersect_seen() alone: every other query
  /// passes through it, so it blocks no light. Throws std::runtime_error naming the cause if the device or the
  /// scene cannot be made.
  explicit RayTracer(std::span<const glm::vec3> corners, std::span<const std::uint8_t> front_only = {},
                     std::span<const std::uint8_t> no_shadow = {});
  ~RayTracer();
  RayTracer(RayTracer&&) noexcept;
  RayTracer& operator=(RayTracer&&) noexcept;

  /// Nearest hit with t in (epsilon, t_max). `direction` need not be normalised; t is in its units.
  Hit intersect(glm::vec3 origin, glm::vec3 direction,
                float t_max = std::numeric_limits<float>::infinity()) const;
  /// As intersect(), but the no_shadow triangles are met too: what a camera ray sees.
  Hit intersect_seen(glm::vec3 origin, glm::vec3 direction,
                     float t_max = std::numeric_limits<float>::infinity()) const;
  /// True if the back of a triangle (never of a front-only one) faces the ray within `tolerance` of `t` along it,
  /// t and tolerance in `direction`'s units. Where two faces coincide, intersect() reports either; this tells
  /// whether one of them is a back (docs/solver.md S6, "leaves across a contact").
  bool back_at(glm::vec3 origin, glm::vec3 direction, float t, float tolerance) const;
  /// True if a triangle blocks the segment, excluding `epsilon()` at both ends.
  bool occluded(glm::vec3 from, glm::vec3 to) const;
  /// Batched: blocked[i] = occluded(segments[i]). Spans must have equal length.
  void occluded(std::span<const Segment> segments, std::span<std::uint8_t> blocked) const;
  /// The blocker nearest to `to` on the segment (from, to), both ends trimmed by `epsilon()`. If valid, the hit
  /// point is to + hit.t * (from - to): t is the fraction of the way back from `to` towards `from`.
  Hit nearest_blocker_to_end(glm::vec3 from, glm::vec3 to) const;

  /// Scene-relative offset used at ray ends: a small fraction of the bounding-box diagonal.
  float epsilon() const;
  std::uint32_t triangle_count() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace thrifty::solver
