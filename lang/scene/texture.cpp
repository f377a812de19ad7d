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

float pattern_value(const Texture& t, glm::vec3 p) {
  switch (t.pattern) {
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

glm::vec3 texture_colour(const Texture& t, glm::vec3 world) {
  glm::vec3 p = glm::vec3(t.pattern_from_world * glm::vec4(world, 1.0f));
  if (t.turbulence != glm::vec3(0.0f)) p += turbulence_displacement(t, p);
  switch (t.pattern) {
    case Pattern::checker: {
      // A small offset before the floor, so that a surface lying on a cell boundary (a floor at y = 0) falls in
      // one cell whatever the rounding of its points.
      constexpr float kOffset = 1e-4f;
      const double sum = std::floor(p.x + kOffset) + std::floor(p.y + kOffset) + std::floor(p.z + kOffset);
      return listed(t, std::fmod(std::abs(sum), 2.0) == 1.0 ? 1 : 0);
    }
    case Pattern::hexagon: return listed(t, hexagon_cell(p.x, p.z));
    case Pattern::brick: return listed(t, in_mortar(t, p) ? 0 : 1);
    case Pattern::image: {
      float u = 0.0f, v = 0.0f;
      if (!t.image || !image_place(t, p, u, v)) return glm::vec3(0.0f);
      return image_colour(*t.image, u, v, t.interpolate, t.once);
    }
    default: return map_colour(t.map, pattern_value(t, p));
  }
}

glm::vec3 texture_reflectance(const Texture& t, glm::vec3 p) {
  return glm::clamp(texture_colour(t, p) * t.diffuse, glm::vec3(0.0f), glm::vec3(0.999f));
}

}  // namespace thrifty::scene
