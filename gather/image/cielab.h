#pragma once
/// Perceptual colour difference (colour science only): linear sRGB -> CIE XYZ -> CIELAB (D65 white) and
/// Delta E*ab. The classification's colour test (paper 2.3) builds on it in gather/final_gather/sender_variations.h.

#include <glm/vec3.hpp>

namespace thrifty::gather {

/// A CIELAB colour: L* in [0, 100] for display colours, a*, b* unbounded.
struct Lab {
  float L = 0.0f;
  float a = 0.0f;
  float b = 0.0f;
};

/// CIELAB of a linear sRGB display value (1 = display white). Negative channels are clamped to 0. Pure.
Lab to_lab(glm::vec3 linear_srgb);

/// Delta E*ab (1976): the Euclidean distance in CIELAB, in JNDs of about 1 (2.3 the classic JND). Pure.
float delta_e(Lab p, Lab q);

}  // namespace thrifty::gather
