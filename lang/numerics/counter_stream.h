#pragma once
/// The one counter-based random stream: draw k is splitmix64_finalise(base + k * stride), so a stream is a key
/// and a counter, cheap to make per pixel sample or per link and independent of which thread draws it.
#include <cstdint>

#include <glm/vec2.hpp>

#include "lang/numerics/hash.h"

namespace thrifty::numerics {

/// Uniform numbers from a counter. The solver's links count from 0 with stride 1 on a key already offset by
/// kGoldenGamma; the renderers' pixel samples count from 1 with stride kGoldenGamma. A plain value, one per
/// user; not shared between threads.
class CounterStream {
 public:
  /// The stream whose next draw is the hash of base + first * stride.
  constexpr CounterStream(std::uint64_t base, std::uint64_t stride, std::uint64_t first)
      : base_(base), stride_(stride), counter_(first) {}

  /// The next 64 hashed bits.
  std::uint64_t next_bits() { return splitmix64_finalise(base_ + (counter_++) * stride_); }
  /// The next uniform number in [0, 1), 24 bits of precision.
  float uniform() { return static_cast<float>(next_bits() >> 40) * 0x1.0p-24f; }
  /// Two next uniform numbers, in order.
  glm::vec2 uniform2() {
    float a = uniform();
    return {a, uniform()};
  }
  /// The next integer in [0, n), n > 0 (the top 32 bits modulo n).
  std::uint32_t below(std::uint32_t n) { return static_cast<std::uint32_t>((next_bits() >> 32) % n); }

 private:
  std::uint64_t base_;
  std::uint64_t stride_;
  std::uint64_t counter_;
};

}  // namespace thrifty::numerics
