#pragma once
/// The random numbers of a pixel sample: the numerics kernel's counter-based stream keyed by (seed, pixel,
/// sample), so a pixel's result depends only on its own index and the seed, never on thread scheduling.
#include <cstdint>

#include "lang/numerics/counter_stream.h"
#include "lang/numerics/hash.h"

namespace thrifty::gather {

/// The stream of one (seed, pixel, sample): draw k (from 1) is splitmix64_finalise(key + k * golden gamma) with
/// key = stream_key(stream_key(seed, pixel), sample). Cheap to copy, one per sample; not shared between threads.
class SampleRng : public numerics::CounterStream {
 public:
  SampleRng(std::uint64_t seed, std::uint64_t pixel, std::uint64_t sample)
      : CounterStream(numerics::stream_key(numerics::stream_key(seed, pixel), sample), numerics::kGoldenGamma, 1) {}
};

}  // namespace thrifty::gather
