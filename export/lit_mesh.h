#pragma once
/// The conforming leaf mesh with its radiosity per vertex, written for viewers (thrifty export), through assimp's
/// exporters. The mesh has no T-vertices, so Gouraud shading of the vertex colours shows no cracks. Thread-safe.
#include <optional>
#include <string>

#include "solver/solution.h"

namespace thrifty::exporter {

enum class LitMeshFormat {
  ply,  ///< ASCII PLY (assimp "ply"): red green blue alpha per vertex, 8-bit display values
  glb,  ///< glTF 2.0 binary (assimp "glb2"): COLOR_0 per vertex, linear
};

/// The format a path's extension names (.ply, .glb; any case), or nullopt.
std::optional<LitMeshFormat> lit_mesh_format_for(const std::string& path);

/// Writes the leaf mesh's positions (world space), triangles (their winding) and per-vertex colours to `path`.
/// The radiance of a vertex is vertex_B / pi (linear, per channel). PLY gets the display value a PNG of the
/// image would show: sRGB(exposure * radiance), clamped, times 255. glb gets exposure * radiance clamped to
/// [0, 1] (glTF's COLOR_0 is a linear factor in [0, 1]). Returns an error message or nullopt.
std::optional<std::string> write_lit_mesh(const solver::LeafMesh& mesh, double exposure, LitMeshFormat format,
                                          const std::string& path);

}  // namespace thrifty::exporter
