#pragma once
/// The conforming leaf mesh with its radiosity per vertex, written for viewers (thrifty export): the glb by assimp's
/// glTF 2.0 exporter, the PLY by ply_file.h (assimp's PLY exporter has 8-bit colours only). The mesh has no
/// T-vertices, so Gouraud shading of the vertex colours shows no cracks. Thread-safe.
#include <optional>
#include <string>

#include "solver/solution.h"

namespace thrifty::exporter {

enum class LitMeshFormat {
  ply,  ///< binary little-endian PLY (ply_file.h): 8-bit display values and the float linear radiance per vertex
  glb,  ///< glTF 2.0 binary (assimp "glb2"): COLOR_0 per vertex, float, linear, in [0, 1]
};

/// The format a path's extension names (.ply, .glb; any case), or nullopt.
std::optional<LitMeshFormat> lit_mesh_format_for(const std::string& path);

/// Writes the leaf mesh's positions (world space), triangles (their winding) and per-vertex colours to `path`.
/// The radiance of a vertex is vertex_B / pi (linear, per channel). PLY gets the display value a PNG of the
/// image would show, lround(255 sRGB(exposure * radiance)), clamped, and the radiance itself as floats (write_lit_ply).
/// glb gets exposure * radiance clamped to [0, 1] as COLOR_0 (glTF 2.0 requires COLOR_0 linear and within [0, 1]).
/// Returns an error message or nullopt.
std::optional<std::string> write_lit_mesh(const solver::LeafMesh& mesh, double exposure, LitMeshFormat format,
                                          const std::string& path);

}  // namespace thrifty::exporter
