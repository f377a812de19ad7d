#pragma once
/// Fixed, reproducible sample positions per sender (paper 2.5; docs/gather.md G7): a 2D Sobol' (0,2)-sequence
/// with hashed nested (Owen-style) scrambling seeded per sender, mapped to triangles with Heitz's low-distortion
/// map, and member selection inside a cluster by a fixed power CDF. All functions are pure and thread-safe.
#include <cstdint>
#include <span>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace thrifty::gather {

/// Point `index` of the 2D Sobol' sequence in [0, 1)^2, unscrambled (dimension 0: van der Corput).
glm::vec2 sobol_2d(std::uint32_t index);

/// Point `index` of the Sobol' sequence scrambled by a nested uniform hash scramble seeded by `seed`. Every
/// prefix of 2^k points keeps one point per elementary interval of area 2^-k. Fixed for a given seed.
glm::vec2 scrambled_sobol_2d(std::uint32_t index, std::uint64_t seed);

/// The same sequence with its seed's hashes taken once: point(k) == scrambled_sobol_2d(k, seed), for loops over
/// the samples of one sender. Plain value; thread-safe.
class ScrambledSobol {
 public:
  explicit ScrambledSobol(std::uint64_t seed);
  glm::vec2 point(std::uint32_t index) const;

 private:
  std::uint32_t shuffle_, scramble0_, scramble1_;
};

/// Picks an entry of an inclusive CDF (cdf[i] = sum of weights 0..i, last entry the total > 0) with `u` in
/// [0, 1); returns the index and rescales `u` to [0, 1) inside the chosen bin, so the rest of the sample can be
/// reused for the position.
std::uint32_t select_from_cdf(std::span<const float> cdf, float& u);

}  // namespace thrifty::gather
