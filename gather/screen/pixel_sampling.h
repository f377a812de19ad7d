#pragma once
/// Counter-based random numbers for the renderers: every value is a hash of (seed, pixel, sample, counter), so a
/// pixel's result depends only on its own index and the seed, never on thread scheduling.
#include <algorithm>
#include <cmath>
#include <cstdint>

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace thrifty::gather {

/// A 64-bit finaliser with full avalanche (the splitmix64 mixing constants). Pure; thread-safe.
inline std::uint64_t splitmix_finalise(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

/// Hashes an ordered pair; used to derive independent stream keys. Pure; thread-safe.
inline std::uint64_t stream_key(std::uint64_t a, std::uint64_t b) {
  return splitmix_finalise(a ^ (splitmix_finalise(b) + 0x9e3779b97f4a7c15ull + (a << 6) + (a >> 2)));
}

/// A stream of uniform numbers in [0, 1) for one (seed, pixel, sample). Value k is splitmix_finalise(key + k * golden):
/// a counter-based generator, cheap to copy, one per sample; not shared between threads.
class SampleRng {
 public:
  SampleRng(std::uint64_t seed, std::uint64_t pixel, std::uint64_t sample)
      : key_(stream_key(stream_key(seed, pixel), sample)) {}

  /// The next uniform number in [0, 1), 24 bits of precision.
  float next() {
    std::uint64_t bits = splitmix_finalise(key_ + (++counter_) * 0x9e3779b97f4a7c15ull);
    return static_cast<float>(bits >> 40) * (1.0f / 16777216.0f);
  }
  /// Two next uniform numbers, in order.
  glm::vec2 next2() {
    float a = next();
    return {a, next()};
  }

 private:
  std::uint64_t key_;
  std::uint64_t counter_ = 0;
};

/// Cosine-weighted direction about unit normal `n` from a uniform point `u` of the unit square; pdf = cos / pi.
inline glm::vec3 cosine_direction(glm::vec3 n, glm::vec2 u) {
  // Orthonormal frame from n without branches on the axis (Duff et al.'s construction).
  float sign = n.z >= 0.0f ? 1.0f : -1.0f;
  float a = -1.0f / (sign + n.z);
  float b = n.x * n.y * a;
  glm::vec3 t(1.0f + sign * n.x * n.x * a, sign * b, -sign * n.x);
  glm::vec3 s(b, sign + n.y * n.y * a, -n.y);
  float r = std::sqrt(u.x);
  float phi = 2.0f * glm::pi<float>() * u.y;
  float z = std::sqrt(std::max(0.0f, 1.0f - u.x));
  return glm::normalize(r * std::cos(phi) * t + r * std::sin(phi) * s + z * n);
}

/// A uniform point of triangle (p0, p1, p2) from a uniform point `u` of the unit square (square-root map).
inline glm::vec3 uniform_triangle_point(const glm::vec3 (&p)[3], glm::vec2 u) {
  float su = std::sqrt(u.x);
  return (1.0f - su) * p[0] + su * (1.0f - u.y) * p[1] + su * u.y * p[2];
}

}  // namespace thrifty::gather
