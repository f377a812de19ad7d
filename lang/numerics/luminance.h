#pragma once
/// Luminance of linear RGB (docs/notation.md): the one scalar every stage ranks colours by.
#include <glm/vec3.hpp>

namespace thrifty::numerics {

/// Luminance Y of a linear sRGB / Rec. 709 colour (weights 0.2126, 0.7152, 0.0722; white 1 gives 1). Pure.
inline float luminance(glm::vec3 c) { return 0.2126f * c.x + 0.7152f * c.y + 0.0722f * c.z; }

}  // namespace thrifty::numerics
