#pragma once
/// The lit leaf mesh as a binary little-endian PLY, written here rather than by assimp: assimp's PLY exporter
/// writes colours as 8-bit values only and has no other per-vertex property, and the file must also hold the
/// linear radiance (docs/cli.md, "The lit mesh"). Thread-safe.
#include <optional>
#include <string>

#include "solver/solution.h"

namespace thrifty::exporter {

/// Per vertex: `float x y z` (world space), `uchar red green blue` (the display value a PNG of the image shows,
/// lround(255 sRGB(clamp(exposure * radiance)))), `float radiance_red radiance_green radiance_blue` (vertex_B / pi,
/// linear, without the exposure); per triangle: `list uchar int vertex_indices`, the leaf triangles in order with
/// their winding. Returns an error message or nullopt.
std::optional<std::string> write_lit_ply(const solver::LeafMesh& mesh, double exposure, const std::string& path);

/// The radiance of leaf-mesh vertex v as the file holds it: vertex_B / pi, per channel, in float.
glm::vec3 vertex_radiance(const solver::LeafMesh& mesh, std::size_t v);

}  // namespace thrifty::exporter
