#pragma once
/// Perceptual colour difference for the classification (paper 2.3; algorithm.md 2.4 "Colour test"):
/// linear sRGB -> CIE XYZ -> CIELAB (D65 white), Delta E*ab, and the sorted worst-case subtraction.
#include <cstdint>
#include <span>

#include <glm/vec3.hpp>

namespace thrifty::gather {

/// A CIELAB colour: L* in [0, 100] for display colours, a*, b* unbounded.
struct Lab {
  float L = 0.0f;
  float a = 0.0f;
  float b = 0.0f;
};

/// Luminance Y of a linear sRGB colour (Rec. 709 weights). Pure.
float luminance(glm::vec3 rgb);

/// CIELAB of a linear sRGB display value (1 = display white). Negative channels are clamped to 0. Pure.
Lab to_lab(glm::vec3 linear_srgb);

/// Delta E*ab (1976): the Euclidean distance in CIELAB, in JNDs of about 1 (2.3 the classic JND). Pure.
float delta_e(Lab p, Lab q);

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
