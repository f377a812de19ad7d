#pragma once
/// The one 64-bit hash of the project: the splitmix64 finaliser, and the two ways the stages combine keys with
/// it. Every random decision of the solver and the gather derives from these, so that results depend on indices
/// and seeds, never on thread scheduling. Pure; thread-safe.
#include <cstdint>

namespace thrifty::numerics {

/// The golden-ratio increment of splitmix64 (2^64 / phi, odd).
inline constexpr std::uint64_t kGoldenGamma = 0x9e3779b97f4a7c15ull;

/// The splitmix64 finaliser (Stafford's "Mix13" constants): a bijection of 64-bit words with full avalanche.
constexpr std::uint64_t splitmix64_finalise(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

/// The key of an ordered pair (a, b), boost::hash_combine-style around the finaliser; derives the stream keys
/// of pixels and samples.
constexpr std::uint64_t stream_key(std::uint64_t a, std::uint64_t b) {
  return splitmix64_finalise(a ^ (splitmix64_finalise(b) + kGoldenGamma + (a << 6) + (a >> 2)));
}

/// A mix of an ordered pair (a, b) by one finaliser on a * gamma + b + a fixed offset; derives per-sender seeds.
constexpr std::uint64_t hash_combine(std::uint64_t a, std::uint64_t b) {
  return splitmix64_finalise(a * kGoldenGamma + b + 0x632be59bd9b4e019ull);
}

}  // namespace thrifty::numerics
