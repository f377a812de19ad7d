#include "export/ply_file.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <numbers>

#include "gather/image/image_io.h"

namespace thrifty::exporter {
namespace {

// Little-endian whatever the machine: the header promises it.
void put_u32(std::string& out, std::uint32_t x) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<char>((x >> (8 * i)) & 0xffu));
}

void put_float(std::string& out, float f) { put_u32(out, std::bit_cast<std::uint32_t>(f)); }

// The PNG writer's 8-bit value of one linear channel (docs/cli.md, "Image files").
std::uint8_t display_byte(float linear) {
  const float v = gather::srgb_from_linear(std::clamp(linear, 0.0f, 1.0f));
  return static_cast<std::uint8_t>(std::lround(255.0f * std::clamp(v, 0.0f, 1.0f)));
}

std::string header(std::size_t vertices, std::size_t triangles, double exposure) {
  char exposure_text[32];
  std::snprintf(exposure_text, sizeof exposure_text, "%.9g", exposure);
  return "ply\n"
         "format binary_little_endian 1.0\n"
         "comment thrifty lit leaf mesh: red green blue are display values (sRGB, exposure " +
         std::string(exposure_text) +
         "), radiance_* the linear radiance B / pi\n"
         "element vertex " +
         std::to_string(vertices) +
         "\n"
         "property float x\nproperty float y\nproperty float z\n"
         "property uchar red\nproperty uchar green\nproperty uchar blue\n"
         "property float radiance_red\nproperty float radiance_green\nproperty float radiance_blue\n"
         "element face " +
         std::to_string(triangles) +
         "\n"
         "property list uchar int vertex_indices\n"
         "end_header\n";
}

}  // namespace

glm::vec3 vertex_radiance(const solver::LeafMesh& mesh, std::size_t v) {
  return mesh.vertex_B[v] * static_cast<float>(1.0 / std::numbers::pi);
}

std::optional<std::string> write_lit_ply(const solver::LeafMesh& mesh, double exposure, const std::string& path) {
  const std::size_t nv = mesh.positions.size(), nt = mesh.triangle_count();
  std::string out = header(nv, nt, exposure);
  out.reserve(out.size() + nv * 27 + nt * 13);
  for (std::size_t v = 0; v < nv; ++v) {
    const glm::vec3& p = mesh.positions[v];
    const glm::vec3 L = vertex_radiance(mesh, v);
    const glm::vec3 shown = L * static_cast<float>(exposure);
    for (int c = 0; c < 3; ++c) put_float(out, p[c]);
    for (int c = 0; c < 3; ++c) out.push_back(static_cast<char>(display_byte(shown[c])));
    for (int c = 0; c < 3; ++c) put_float(out, L[c]);
  }
  for (std::size_t t = 0; t < nt; ++t) {
    out.push_back(3);
    for (int k = 0; k < 3; ++k) put_u32(out, mesh.indices[3 * t + k]);
  }
  std::ofstream file(path, std::ios::binary | std::ios::trunc);
  file.write(out.data(), static_cast<std::streamsize>(out.size()));
  file.close();
  if (!file) return "cannot export " + path + ": writing failed";
  return std::nullopt;
}

}  // namespace thrifty::exporter
