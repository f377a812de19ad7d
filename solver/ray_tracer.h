#pragma once
/// Ray queries against a triangle soup, for every stage after the language. Embree (3.13) stays inside
/// ray_tracer.cpp; nothing here names an Embree type. Built once, then queried from any number of threads.
#include <cstdint>
#include <limits>
#include <memory>
#include <span>

#include <glm/vec3.hpp>

namespace thrifty::solver {

/// No triangle: a point in space (a camera), or on a surface the caller does not know.
inline constexpr std::uint32_t kNoTriangle = 0xFFFFFFFFu;

/// A segment whose interior is tested for blockers. Each end may name the triangle it lies on, which can only
/// widen the trim there (RayTracer::epsilon_at).
struct Segment {
  glm::vec3 from;
  glm::vec3 to;
  std::uint32_t from_triangle = kNoTriangle;
  std::uint32_t to_triangle = kNoTriangle;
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

  /// Nearest hit with t in (epsilon_at(origin, origin_triangle), t_max), both along `direction`, which need not be
  /// normalised; t is in its units.
  Hit intersect(glm::vec3 origin, glm::vec3 direction, float t_max = std::numeric_limits<float>::infinity(),
                std::uint32_t origin_triangle = kNoTriangle) const;
  /// As intersect(), but the no_shadow triangles are met too: what a camera ray sees.
  Hit intersect_seen(glm::vec3 origin, glm::vec3 direction, float t_max = std::numeric_limits<float>::infinity(),
                     std::uint32_t origin_triangle = kNoTriangle) const;
  /// True if the back of a triangle (never of a front-only one) faces the ray within `tolerance` of `t` along it,
  /// t and tolerance in `direction`'s units. Where two faces coincide, intersect() reports either; this tells
  /// whether one of them is a back (docs/solver.md S6, "leaves across a contact").
  bool back_at(glm::vec3 origin, glm::vec3 direction, float t, float tolerance) const;
  /// True if a triangle blocks the segment, excluding epsilon_at() of each end (and of its triangle) there.
  bool occluded(glm::vec3 from, glm::vec3 to, std::uint32_t from_triangle = kNoTriangle,
                std::uint32_t to_triangle = kNoTriangle) const;
  /// Batched: blocked[i] = occluded(segments[i]). Spans must have equal length.
  void occluded(std::span<const Segment> segments, std::span<std::uint8_t> blocked) const;
  /// The blocker nearest to `to` on the segment (from, to), each end trimmed by its epsilon_at(). If valid, the hit
  /// point is to + hit.t * (from - to): t is the fraction of the way back from `to` towards `from`.
  Hit nearest_blocker_to_end(glm::vec3 from, glm::vec3 to, std::uint32_t from_triangle = kNoTriangle,
                             std::uint32_t to_triangle = kNoTriangle) const;

  /// The offset at a ray's end at point p (docs/solver.md, "The tracer's epsilon"): a fixed share (1e-5, about 84
  /// float ulps) of the point's largest coordinate, and, when p lies on input triangle `triangle`, of that
  /// triangle's coordinates seen along its normal (what Embree's float arithmetic can err by across its plane:
  /// nothing for a plane along the axes, a huge tilted triangle's size near the origin). Local: a sky sphere of
  /// radius 30000 no longer widens the offsets of unit-size objects at the origin.
  float epsilon_at(glm::vec3 p, std::uint32_t triangle = kNoTriangle) const;
  /// The largest epsilon_at() over a triangle with these corners lying on input triangle `triangle` (a leaf, a
  /// node, or the input triangle itself): what insets inside it must exceed.
  float epsilon_on(const glm::vec3 (&corner)[3], std::uint32_t triangle = kNoTriangle) const;
  std::uint32_t triangle_count() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace thrifty::solver
