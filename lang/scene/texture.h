#pragma once
/// A surface's texture: a POV-Ray pigment pattern and its colours, placed in the world, times the finish's
/// diffuse. The radiosity solution uses the mesh's material (the pattern's mean colour); the final gather and the
/// path tracer multiply the irradiance at a point by the texture's reflectance there (docs/rendering.md,
/// "Textures"; docs/povray.md). The code is thrifty's own: checker and gradient follow POV-Ray's documented rules,
/// hexagon and brick its layouts (cell sizes and placement checked against no POV-Ray image), and the noise
/// patterns use thrifty's own gradient noise, not POV-Ray's numbers.
#include <cstdint>
#include <memory>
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
  radial,    ///< the map at the angle round y as a fraction of a turn: 0 at +x, 0.25 at -z, 0.5 at -x, 0.75 at +z
  ripples,   ///< the map at the mean of sine rings round ten fixed centres in the unit cube (thrifty's own centres)
  waves,     ///< as ripples, each centre's rings with their own spacing and fading with distance
  crackle,   ///< cells round one feature point per unit lattice cube: the map at form . (F1, F2, F3), the
             ///< distances to the nearest three points (POV-Ray's default form <-1, 1, 0>: F2 - F1, the cracks)
  image,     ///< an image_map: the image's colour at the point's place in the image (TextureImage)
  plain,     ///< a whole texture without a pattern, as a layer of another: reflectance colours[0] * diffuse, and
             ///< `emission` as it is (the layer's own radiance, not times a colour)
};

/// The pixels of an image_map, decoded to linear RGB (lang/image_file.cpp reads them).
struct TextureImage {
  int width = 0, height = 0;
  std::vector<glm::vec3> texels;  ///< row by row from the top row, width * height
  glm::vec3 mean{0.0f};           ///< the mean of the texels: what the radiosity solution reflects
};

/// How an image_map is laid on the surface (POV-Ray's map_type numbers).
enum class ImageMapping : std::uint8_t {
  planar = 0,       ///< the image spans 0..1 in x and y of pattern space, seen along z
  spherical = 1,    ///< u the angle round y from +x toward +z, v the latitude (0 at -y, 1 at +y)
  cylindrical = 2,  ///< u as spherical, v the height y (0..1)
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
  /// A map pattern's value v is frac(frequency * v + phase) before the map when either differs from 1 and 0.
  float frequency = 1.0f, phase = 0.0f;
  glm::vec3 form{-1.0f, 1.0f, 0.0f};  ///< crackle's weights of F1, F2, F3
  bool solid = false;                 ///< crackle: each cell one value (its point's), instead of the cracks
  glm::mat4 pattern_from_world{1.0f};  ///< the pattern's own transforms and its object's, inverted
  float diffuse = 0.6f;               ///< the finish's diffuse: reflectance = colour * diffuse
  glm::vec3 emission{0.0f};           ///< the finish's emission: emitted radiance = colour * emission
  /// A patterned texture (POV-Ray's `checker texture { A } texture { B }`, `gradient x texture_map { ... }`):
  /// whole textures, each with its own reflectance and emission, chosen or blended by the pattern at the point
  /// instead of colours (then `colours`, `map`, `diffuse` and `emission` are unused). A cell pattern takes layer
  /// i where it would take colour i; the others blend the two layers whose `layer_values` bracket the pattern's
  /// value, as a colour map does. A layer's pattern_from_world maps this texture's pattern space to its own.
  std::vector<Texture> layers;
  std::vector<float> layer_values;    ///< with a map pattern: per layer, its place in the map, ascending
  /// image: its pixels, how they are laid, whether they are interpolated (bilinear) and repeated; where `once`
  /// leaves the image the colour is black (POV-Ray's clear there; thrifty draws opaque surfaces).
  std::shared_ptr<const TextureImage> image = nullptr;
  ImageMapping mapping = ImageMapping::planar;
  bool interpolate = false;
  bool once = false;
};

/// The pattern's colour at world point p (before the finish's diffuse).
glm::vec3 texture_colour(const Texture& texture, glm::vec3 p);

/// The diffuse reflectance at world point p: colour * diffuse, clamped to [0, 0.999] per channel like a
/// material's (lang/pov_appearance.cpp); a patterned texture's is its layers' there, chosen or blended.
glm::vec3 texture_reflectance(const Texture& texture, glm::vec3 p);

/// The emitted radiance at world point p: colour * emission (at least 0), or the layers' there.
glm::vec3 texture_emission(const Texture& texture, glm::vec3 p);

/// True if the texture emits anywhere (its emission or a layer's is not zero).
bool texture_emits(const Texture& texture);

/// The image's colour at image place (u, v): u = 0 the left edge, v = 0 the bottom edge, 1 the right and top;
/// repeated outside [0, 1) unless `once` (black there). Nearest texel, or bilinear between texel centres.
glm::vec3 image_colour(const TextureImage& image, float u, float v, bool interpolate, bool once);

/// thrifty's own gradient noise at p, in [0, 1], 0.5 on the integer lattice; smooth (C2) and deterministic.
float gradient_noise(glm::vec3 p);

}  // namespace thrifty::scene
