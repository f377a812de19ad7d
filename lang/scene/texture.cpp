// The patterns of a texture (lang/scene/texture.h). Everything here is thrifty's own: the cell rules follow POV-Ray's
// documented layouts, the noise is a plain lattice gradient noise with its own hash, so the noise patterns look
// like POV-Ray's but their values are not POV-Ray's (docs/povray.md).
#include "lang/scene/texture.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <glm/geometric.hpp>
#include <glm/vec4.hpp>

namespace thrifty::scene {
namespace {

// A small integer hash of a lattice point (multiply by large odd constants, then xor-shift mixing); the gradient
// at a lattice point is one of the 12 cube-edge directions it picks.
std::uint32_t lattice_hash(std::int32_t x, std::int32_t y, std::int32_t z) {
  std::uint32_t h = static_cast<std::uint32_t>(x) * 0x8da6b343u ^ static_cast<std::uint32_t>(y) * 0xd8163841u ^
                    static_cast<std::uint32_t>(z) * 0xcb1ab31fu;
  h ^= h >> 16;
  h *= 0x7feb352du;
  h ^= h >> 15;
  h *= 0x846ca68bu;
  h ^= h >> 16;
  return h;
}

float edge_gradient_dot(std::uint32_t h, float x, float y, float z) {
  switch (h % 12u) {
    case 0: return x + y;
    case 1: return -x + y;
    case 2: return x - y;
    case 3: return -x - y;
    case 4: return x + z;
    case 5: return -x + z;
    case 6: return x - z;
    case 7: return -x - z;
    case 8: return y + z;
    case 9: return -y + z;
    case 10: return y - z;
    default: return -y - z;
  }
}

float fade(float t) { return t * t * t * (t * (t * 6.0f - 15.0f) + 10.0f); }

float frac(float v) { return v - std::floor(v); }

float triangle_wave(float v) {
  const float t = frac(v);
  return t < 0.5f ? 2.0f * t : 2.0f - 2.0f * t;
}

// Signed noise in about [-1, 1].
float signed_noise(glm::vec3 p) { return 2.0f * gradient_noise(p) - 1.0f; }

glm::vec3 vector_noise(glm::vec3 p) {
  return {signed_noise(p), signed_noise(p + glm::vec3(31.416f, -47.853f, 12.793f)),
          signed_noise(p + glm::vec3(-19.371f, 23.917f, -71.071f))};
}

glm::vec3 turbulence_displacement(const Texture& t, glm::vec3 p) {
  glm::vec3 sum(0.0f);
  float amplitude = 1.0f, frequency = 1.0f;
  for (int k = 0; k < std::max(1, t.octaves); ++k) {
    sum += amplitude * vector_noise(p * frequency);
    amplitude *= t.omega;
    frequency *= t.lambda;
  }
  return t.turbulence * sum;
}

glm::vec3 map_colour(const std::vector<ColourMapEntry>& map, float v) {
  if (map.empty()) return glm::vec3(std::clamp(v, 0.0f, 1.0f));
  if (v <= map.front().value) return map.front().colour;
  for (std::size_t i = 1; i < map.size(); ++i) {
    if (v > map[i].value) continue;
    const float width = map[i].value - map[i - 1].value;
    const float s = width > 0.0f ? (v - map[i - 1].value) / width : 1.0f;
    return map[i - 1].colour + s * (map[i].colour - map[i - 1].colour);
  }
  return map.back().colour;
}

glm::vec3 listed(const Texture& t, std::size_t i) {
  return i < t.colours.size() ? t.colours[i] : t.colours.empty() ? glm::vec3(0.5f) : t.colours.back();
}

// Hexagons of circumradius 1 in the x-z plane, a corner toward +z, one centred on the origin; neighbours differ,
// so the three colours tile without two alike side by side.
std::size_t hexagon_cell(float x, float z) {
  const float q = std::sqrt(3.0f) / 3.0f * x - z / 3.0f, r = 2.0f / 3.0f * z;
  float cx = std::round(q), cz = std::round(r), cy = std::round(-q - r);
  const float dx = std::abs(cx - q), dz = std::abs(cz - r), dy = std::abs(cy + q + r);
  if (dx > dy && dx > dz) cx = -cy - cz;
  else if (dz > dy) cz = -cx - cy;
  const long long k = static_cast<long long>(cx) - static_cast<long long>(cz);
  return static_cast<std::size_t>(((k % 3) + 3) % 3);
}

// Rows of bricks along y, each brick_size long in x, high in y, deep in z; every other row is offset by half a
// brick in x and z; mortar of width `mortar` between them.
bool in_mortar(const Texture& t, glm::vec3 p) {
  const glm::vec3 s = glm::max(t.brick_size, glm::vec3(1e-6f));
  const float row = std::floor(p.y / s.y);
  const float shift = std::fmod(std::abs(row), 2.0f) == 1.0f ? 0.5f : 0.0f;
  const float half = 0.5f * t.mortar;
  const glm::vec3 local{frac(p.x / s.x + shift) * s.x, frac(p.y / s.y) * s.y, frac(p.z / s.z + shift) * s.z};
  for (int a = 0; a < 3; ++a)
    if (local[a] < half || local[a] > s[a] - half) return true;
  return false;
}

// A hash of a lattice cell as a number in [0, 1), one per `salt`.
float cell_random(std::int32_t x, std::int32_t y, std::int32_t z, std::uint32_t salt) {
  return static_cast<float>(lattice_hash(x, y, z) ^ (salt * 0x9e3779b9u)) * 0x1p-32f;
}

// thrifty's own ten wave centres in the unit cube, and the spacing of each one's waves: fixed numbers spread
// by hand, so every scene's ripples look the same.
constexpr float kWaveCentres[10][4] = {
    {0.12f, 0.81f, 0.35f, 1.00f}, {0.77f, 0.23f, 0.64f, 0.83f}, {0.45f, 0.52f, 0.08f, 1.17f},
    {0.91f, 0.67f, 0.88f, 0.91f}, {0.31f, 0.14f, 0.72f, 1.09f}, {0.58f, 0.94f, 0.49f, 0.77f},
    {0.05f, 0.39f, 0.97f, 1.23f}, {0.69f, 0.05f, 0.19f, 0.95f}, {0.23f, 0.61f, 0.56f, 1.05f},
    {0.84f, 0.33f, 0.27f, 0.87f}};

// ripples: the mean of 0.5 + 0.5 sin(2 pi d) over the centres, d the distance to each; waves: each centre's
// rings spaced by its own factor and fading as 1 / (1 + d), renormalised to [0, 1].
float waves_value(glm::vec3 p, bool fading) {
  float sum = 0.0f, weight = 0.0f;
  for (const auto& c : kWaveCentres) {
    const float d = glm::length(p - glm::vec3(c[0], c[1], c[2]));
    const float w = fading ? 1.0f / (1.0f + d) : 1.0f;
    sum += w * std::sin(6.2831853f * d * (fading ? c[3] : 1.0f));
    weight += w;
  }
  return std::clamp(0.5f + 0.5f * sum / weight, 0.0f, 1.0f);
}

// crackle: one feature point per unit cube (at a hashed place inside it); F1 <= F2 <= F3 the distances from p to
// the nearest three of the 27 cubes round p's.
float crackle_value(const Texture& t, glm::vec3 p) {
  const glm::vec3 base = glm::floor(p);
  float f[3] = {1e30f, 1e30f, 1e30f};
  float nearest_value = 0.0f;
  for (int dx = -1; dx <= 1; ++dx)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dz = -1; dz <= 1; ++dz) {
        const auto x = static_cast<std::int32_t>(base.x) + dx, y = static_cast<std::int32_t>(base.y) + dy,
                   z = static_cast<std::int32_t>(base.z) + dz;
        const glm::vec3 point(float(x) + cell_random(x, y, z, 1), float(y) + cell_random(x, y, z, 2),
                              float(z) + cell_random(x, y, z, 3));
        float d = glm::length(p - point);
        if (d < f[0]) nearest_value = cell_random(x, y, z, 4);
        for (int k = 0; k < 3; ++k)
          if (d < f[k]) std::swap(d, f[k]);
      }
  if (t.solid) return nearest_value;
  return std::clamp(t.form.x * f[0] + t.form.y * f[1] + t.form.z * f[2], 0.0f, 1.0f);
}

float pattern_value(const Texture& t, glm::vec3 p) {
  switch (t.pattern) {
    case Pattern::radial: {
      const float turn = std::atan2(-p.z, p.x) / 6.2831853f;
      return turn < 0.0f ? turn + 1.0f : turn;
    }
    case Pattern::ripples: return waves_value(p, false);
    case Pattern::waves: return waves_value(p, true);
    case Pattern::crackle: return crackle_value(t, p);
    case Pattern::gradient: return frac(glm::dot(p, t.direction));
    case Pattern::bozo:
    case Pattern::spotted: return gradient_noise(p);
    case Pattern::wood: return triangle_wave(std::sqrt(p.x * p.x + p.y * p.y));
    case Pattern::onion: return frac(glm::length(p));
    case Pattern::marble: return triangle_wave(p.x);
    case Pattern::leopard: {
      const float s = (std::sin(p.x) + std::sin(p.y) + std::sin(p.z)) / 3.0f;
      return s * s;
    }
    case Pattern::granite: {
      float sum = 0.0f, frequency = 4.0f;
      for (int k = 0; k < 6; ++k, frequency *= 2.0f) sum += std::abs(signed_noise(p * frequency)) / frequency;
      return std::clamp(sum * 4.0f, 0.0f, 1.0f);
    }
    case Pattern::agate: {
      float bend = 0.0f, amplitude = 1.0f, frequency = 1.0f;
      for (int k = 0; k < 4; ++k, amplitude *= 0.5f, frequency *= 2.0f)
        bend += amplitude * signed_noise(p * frequency);
      return 0.5f + 0.5f * std::sin(6.2831853f * (0.5f * p.z + bend));
    }
    default: return 0.0f;
  }
}

// A map pattern's value with its frequency and phase.
float map_value(const Texture& t, glm::vec3 p) {
  const float v = pattern_value(t, p);
  if (t.frequency == 1.0f && t.phase == 0.0f) return v;
  return frac(t.frequency * v + t.phase);
}

// An image_map's place (u, v) of pattern point p, or false where the mapping has none (the axis, the origin).
bool image_place(const Texture& t, glm::vec3 p, float& u, float& v) {
  if (t.mapping == ImageMapping::planar) {
    u = p.x;
    v = p.y;
    return true;
  }
  const float round = std::sqrt(p.x * p.x + p.z * p.z);
  if (round == 0.0f) return false;
  // The angle round y, from +x toward +z, as a fraction of a turn in [0, 1).
  float turn = std::atan2(p.z, p.x) / 6.2831853f;
  if (turn < 0.0f) turn += 1.0f;
  u = turn;
  if (t.mapping == ImageMapping::spherical) {
    v = 0.5f + std::atan2(p.y, round) / 3.14159265f;
  } else {
    v = p.y;
  }
  return true;
}


// The cell patterns: a listed colour (or layer) per cell.
bool cell_pattern(Pattern p) { return p == Pattern::checker || p == Pattern::hexagon || p == Pattern::brick; }

// Which listed colour or layer a cell pattern takes at pattern point p.
std::size_t cell_of(const Texture& t, glm::vec3 p) {
  switch (t.pattern) {
    case Pattern::checker: {
      // A small offset before the floor, so that a surface lying on a cell boundary (a floor at y = 0) falls in
      // one cell whatever the rounding of its points.
      constexpr float kOffset = 1e-4f;
      const double sum = std::floor(p.x + kOffset) + std::floor(p.y + kOffset) + std::floor(p.z + kOffset);
      return std::fmod(std::abs(sum), 2.0) == 1.0 ? 1 : 0;
    }
    case Pattern::hexagon: return hexagon_cell(p.x, p.z);
    case Pattern::brick: return in_mortar(t, p) ? 0 : 1;
    default: return 0;
  }
}

// A texture's pattern point of point q of its parent's space (the world for a mesh's texture).
glm::vec3 pattern_point(const Texture& t, glm::vec3 q) {
  glm::vec3 p = glm::vec3(t.pattern_from_world * glm::vec4(q, 1.0f));
  if (t.turbulence != glm::vec3(0.0f)) p += turbulence_displacement(t, p);
  return p;
}

// The colour at pattern point p of a texture without layers.
glm::vec3 colour_at(const Texture& t, glm::vec3 p) {
  if (cell_pattern(t.pattern)) return listed(t, cell_of(t, p));
  switch (t.pattern) {
    case Pattern::plain: return listed(t, 0);
    case Pattern::image: {
      float u = 0.0f, v = 0.0f;
      if (!t.image || !image_place(t, p, u, v)) return glm::vec3(0.0f);
      return image_colour(*t.image, u, v, t.interpolate, t.once);
    }
    default: return map_colour(t.map, map_value(t, p));
  }
}

// A patterned texture's value at pattern point p: `f` of the layer the pattern takes there, or of the two its
// value lies between, blended linearly as a colour map's colours are.
template <class F>
glm::vec3 of_layers(const Texture& t, glm::vec3 p, F f) {
  const std::size_t n = t.layers.size();
  if (cell_pattern(t.pattern)) return f(t.layers[std::min(cell_of(t, p), n - 1)], p);
  const float v = t.pattern == Pattern::plain ? 0.0f : map_value(t, p);
  auto place = [&](std::size_t i) { return i < t.layer_values.size() ? t.layer_values[i] : float(i) / float(n); };
  if (v <= place(0)) return f(t.layers.front(), p);
  for (std::size_t i = 1; i < n; ++i) {
    if (v > place(i)) continue;
    const float width = place(i) - place(i - 1);
    const float s = width > 0.0f ? (v - place(i - 1)) / width : 1.0f;
    if (s <= 0.0f) return f(t.layers[i - 1], p);
    if (s >= 1.0f) return f(t.layers[i], p);
    return (1.0f - s) * f(t.layers[i - 1], p) + s * f(t.layers[i], p);
  }
  return f(t.layers.back(), p);
}

glm::vec3 colour_in(const Texture& t, glm::vec3 q) {
  const glm::vec3 p = pattern_point(t, q);
  if (t.layers.empty()) return colour_at(t, p);
  return of_layers(t, p, [](const Texture& l, glm::vec3 x) { return colour_in(l, x); });
}

glm::vec3 reflectance_in(const Texture& t, glm::vec3 q) {
  const glm::vec3 p = pattern_point(t, q);
  if (t.layers.empty()) return glm::clamp(colour_at(t, p) * t.diffuse, glm::vec3(0.0f), glm::vec3(0.999f));
  return of_layers(t, p, [](const Texture& l, glm::vec3 x) { return reflectance_in(l, x); });
}

glm::vec3 emission_in(const Texture& t, glm::vec3 q) {
  const glm::vec3 p = pattern_point(t, q);
  if (t.pattern == Pattern::plain) return glm::max(t.emission, glm::vec3(0.0f));
  if (t.layers.empty()) return glm::max(colour_at(t, p) * t.emission, glm::vec3(0.0f));
  return of_layers(t, p, [](const Texture& l, glm::vec3 x) { return emission_in(l, x); });
}

}  // namespace

glm::vec3 image_colour(const TextureImage& image, float u, float v, bool interpolate, bool once) {
  if (image.width <= 0 || image.height <= 0 || image.texels.empty()) return glm::vec3(0.0f);
  if (!std::isfinite(u) || !std::isfinite(v)) return glm::vec3(0.0f);
  if (once && (u < 0.0f || u > 1.0f || v < 0.0f || v > 1.0f)) return glm::vec3(0.0f);
  if (!once) {  // repeated: one period is enough (and keeps the texel numbers small)
    u -= std::floor(u);
    v -= std::floor(v);
  }
  const int w = image.width, h = image.height;
  // Texel space: x from the left edge, y from the top edge, in texels.
  const double x = static_cast<double>(u) * w, y = (1.0 - static_cast<double>(v)) * h;
  auto texel = [&](long long i, long long j) {
    if (once) {
      i = std::clamp<long long>(i, 0, w - 1);
      j = std::clamp<long long>(j, 0, h - 1);
    } else {
      i = ((i % w) + w) % w;
      j = ((j % h) + h) % h;
    }
    return image.texels[static_cast<std::size_t>(j) * static_cast<std::size_t>(w) + static_cast<std::size_t>(i)];
  };
  if (!interpolate) return texel(static_cast<long long>(std::floor(x)), static_cast<long long>(std::floor(y)));
  // Bilinear between the four texel centres round the point (centres at i + 0.5).
  const double fx = x - 0.5, fy = y - 0.5;
  const double x0 = std::floor(fx), y0 = std::floor(fy);
  const float sx = static_cast<float>(fx - x0), sy = static_cast<float>(fy - y0);
  const auto i = static_cast<long long>(x0), j = static_cast<long long>(y0);
  const glm::vec3 top = texel(i, j) * (1.0f - sx) + texel(i + 1, j) * sx;
  const glm::vec3 bottom = texel(i, j + 1) * (1.0f - sx) + texel(i + 1, j + 1) * sx;
  return top * (1.0f - sy) + bottom * sy;
}

float gradient_noise(glm::vec3 p) {
  const glm::vec3 f = glm::floor(p);
  const auto ix = static_cast<std::int32_t>(f.x), iy = static_cast<std::int32_t>(f.y),
             iz = static_cast<std::int32_t>(f.z);
  const glm::vec3 d = p - f;
  const float u = fade(d.x), v = fade(d.y), w = fade(d.z);
  float corner[8];
  for (int c = 0; c < 8; ++c) {
    const int a = c & 1, b = (c >> 1) & 1, e = (c >> 2) & 1;
    corner[c] = edge_gradient_dot(lattice_hash(ix + a, iy + b, iz + e), d.x - a, d.y - b, d.z - e);
  }
  auto lerp = [](float a, float b, float s) { return a + s * (b - a); };
  const float x00 = lerp(corner[0], corner[1], u), x10 = lerp(corner[2], corner[3], u);
  const float x01 = lerp(corner[4], corner[5], u), x11 = lerp(corner[6], corner[7], u);
  const float n = lerp(lerp(x00, x10, v), lerp(x01, x11, v), w);
  return std::clamp(0.5f + 0.5f * n, 0.0f, 1.0f);
}

glm::vec3 texture_colour(const Texture& t, glm::vec3 world) { return colour_in(t, world); }

glm::vec3 texture_reflectance(const Texture& t, glm::vec3 p) { return reflectance_in(t, p); }

glm::vec3 texture_emission(const Texture& t, glm::vec3 p) { return emission_in(t, p); }

bool texture_emits(const Texture& t) {
  if (t.layers.empty()) return t.emission.x > 0.0f || t.emission.y > 0.0f || t.emission.z > 0.0f;
  return std::any_of(t.layers.begin(), t.layers.end(), [](const Texture& l) { return texture_emits(l); });
}

}  // namespace thrifty::scene
