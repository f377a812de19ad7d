#pragma once
/// A surface's texture: a POV-Ray pigment pattern and its colours, placed in the world, times the finish's
/// diffuse. The radiosity solution uses the mesh's material (the pattern's mean colour); the final gather and the
/// path tracer multiply the irradiance at a point by the texture's reflectance there (docs/rendering.md,
/// "Textures"; docs/povray.md). The code is thrifty's own: checker and gradient follow POV-Ray's documented rules,
/// hexagon and brick its layouts (cell sizes and placement checked against no POV-Ray image), and the noise
/// patterns use thrifty's own gradient noise, not POV-Ray's numbers.
#include <cstdint>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace thrifty::scene {

enum class Pattern : std::uint8_t {
  checker,   ///< colours[0] where floor(x) + floor(y) + floor(z) is even, colours[1] where odd
  hexagon,   ///< three colours on hexagons in the x-z plane
  brick,     ///< colours[0] the mortar, colours[1] the brick
  gradient,  ///< the map at frac(dot(p, direction))
  bozo,      ///< the map at a smooth noise in [0, 1]
  spotted,   ///< as bozo
  wood,      ///< the map at frac(distance from the z axis)
  onion,     ///< the map at frac(distance from the origin)
  marble,    ///< the map at a triangle wave of x
  leopard,   ///< the map at ((sin x + sin y + sin z) / 3)^2
  granite,   ///< the map at a sum of noise octaves of rising frequency
  agate,     ///< the map at a noise-bent wave
};

/// One entry of a colour map: the colour at pattern value `value`; colours between entries are interpolated
/// linearly, below the first and above the last they are the end colours.
struct ColourMapEntry {
  float value = 0.0f;
  glm::vec3 colour{0.0f};
};

struct Texture {
  Pattern pattern = Pattern::checker;
  std::vector<glm::vec3> colours;     ///< checker: 2, hexagon: 3, brick: 2 (mortar, brick)
  std::vector<ColourMapEntry> map;    ///< the other patterns, sorted by value (empty: black to white)
  glm::vec3 direction{1.0f, 0.0f, 0.0f};  ///< gradient's vector
  glm::vec3 brick_size{8.0f, 3.0f, 4.5f};
  float mortar = 0.5f;
  glm::vec3 turbulence{0.0f};         ///< the point is displaced by this times a vector noise before the pattern
  int octaves = 6;
  float omega = 0.5f, lambda = 2.0f;
  glm::mat4 pattern_from_world{1.0f};  ///< the pattern's own transforms and its object's, inverted
  float diffuse = 0.6f;               ///< the finish's diffuse: reflectance = colour * diffuse
};

/// The pattern's colour at world point p (before the finish's diffuse).
glm::vec3 texture_colour(const Texture& texture, glm::vec3 p);

/// The diffuse reflectance at world point p: colour * diffuse, clamped to [0, 0.999] per channel like a
/// material's (lang/pov_appearance.cpp).
glm::vec3 texture_reflectance(const Texture& texture, glm::vec3 p);

/// thrifty's own gradient noise at p, in [0, 1], 0.5 on the integer lattice; smooth (C2) and deterministic.
float gradient_noise(glm::vec3 p);

}  // namespace thrifty::scene
