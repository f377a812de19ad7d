#pragma once
/// The classification's colour test (paper 2.3 "Addition of sender variations"): the variations the oracles give
/// per (sender, term) pair, summed and reduced from the largest until the worst case is below one JND in CIELAB.
#include <cstdint>
#include <span>

#include <glm/vec3.hpp>

namespace thrifty::gather {

/// One variation of a (sender, term) pair at a vertex: the largest change in exitance it may cause (W/m^2 RGB).
struct VariationEntry {
  glm::vec3 dB{0.0f};         ///< rho * variation, RGB exitance
  std::uint32_t sender = 0;   ///< index into the vertex's sender list
  std::uint8_t term = 0;      ///< 0: form factor, 1: visibility
  bool sampled = false;       ///< output: true if the pair must be resampled
};

/// Paper 2.3 "Addition of sender variations": sorts `entries` by Y(dB) descending, then removes the largest from
/// the total T = sum dB until Delta E(Lab(k Bref), Lab(k (Bref -/+ T))) <= jnd; the removed entries are marked
/// sampled, the others interpolated. `display_scale` k maps exitance to display value (exposure / pi).
/// Reorders `entries`. Pure; deterministic (stable sort on Y, then sender, then term).
void mark_sampled_entries(std::span<VariationEntry> entries, glm::vec3 Bref, float display_scale, float jnd);

}  // namespace thrifty::gather
