// Triangle meshes given by the scene (mesh2) or read from OBJ / PLY files through assimp. Both end in
// make_mesh, so a file is checked exactly like a mesh2 written in the scene.
#include "lang/shapes.h"

#include <cmath>

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

namespace thrifty::lang {
namespace {

ShapeResult failure(std::string message) {
  ShapeResult result;
  result.error = std::move(message);
  return result;
}

bool finite(glm::vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

std::string vertex_count(std::size_t n) { return std::to_string(n) + (n == 1 ? " vertex" : " vertices"); }

/// The first face index outside [0, vertex_count), as a message.
std::optional<std::string> index_error(const std::vector<glm::ivec3>& faces, std::size_t count) {
  for (std::size_t f = 0; f < faces.size(); ++f) {
    for (int k = 0; k < 3; ++k) {
      const int index = faces[f][k];
      if (index < 0 || std::size_t(index) >= count) {
        return "face " + std::to_string(f) + " index " + std::to_string(index) + " is out of range (" +
               vertex_count(count) + ")";
      }
    }
  }
  return std::nullopt;
}

/// All triangle faces of the scene's meshes, with node transforms already applied by assimp.
void gather_triangles(const aiScene& scene, std::vector<glm::vec3>& vertices, std::vector<glm::ivec3>& faces) {
  for (unsigned m = 0; m < scene.mNumMeshes; ++m) {
    const aiMesh& mesh = *scene.mMeshes[m];
    const int base = static_cast<int>(vertices.size());
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      vertices.emplace_back(mesh.mVertices[v].x, mesh.mVertices[v].y, mesh.mVertices[v].z);
    }
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      // Points and lines survive triangulation; they have no area to light.
      if (face.mNumIndices != 3) continue;
      faces.emplace_back(base + int(face.mIndices[0]), base + int(face.mIndices[1]), base + int(face.mIndices[2]));
    }
  }
}

}  // namespace

ShapeResult make_mesh(const std::vector<glm::vec3>& vertices, const std::vector<glm::ivec3>& faces) {
  for (std::size_t v = 0; v < vertices.size(); ++v) {
    if (!finite(vertices[v])) return failure("vertex " + std::to_string(v) + " has a non-finite coordinate");
  }
  if (faces.empty()) return failure("mesh has no faces");
  if (auto error = index_error(faces, vertices.size())) return failure(*error);
  ShapeResult result;
  result.triangles.positions = vertices;
  std::size_t dropped = 0, first_dropped = 0;
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const glm::ivec3 t = faces[f];
    if (is_degenerate_triangle(vertices[t.x], vertices[t.y], vertices[t.z])) {
      if (dropped++ == 0) first_dropped = f;
      continue;
    }
    result.triangles.indices.insert(result.triangles.indices.end(),
                                    {std::uint32_t(t.x), std::uint32_t(t.y), std::uint32_t(t.z)});
  }
  if (result.triangles.indices.empty()) return failure("mesh has no faces with non-zero area");
  if (dropped > 0) {
    result.warnings.push_back("dropped " + std::to_string(dropped) + " zero-area face" + (dropped == 1 ? "" : "s") +
                              " (first: face " + std::to_string(first_dropped) + ")");
  }
  return result;
}

ShapeResult load_mesh_file(const std::string& path) {
  Assimp::Importer importer;
  const unsigned flags = aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_PreTransformVertices;
  const aiScene* scene = importer.ReadFile(path, flags);
  if (scene == nullptr) return failure("cannot read mesh file '" + path + "': " + importer.GetErrorString());
  std::vector<glm::vec3> vertices;
  std::vector<glm::ivec3> faces;
  gather_triangles(*scene, vertices, faces);
  if (faces.empty()) return failure("mesh file '" + path + "' has no triangles");
  ShapeResult result = make_mesh(vertices, faces);
  if (result.error) result.error = "mesh file '" + path + "': " + *result.error;
  for (std::string& warning : result.warnings) warning = "mesh file '" + path + "': " + warning;
  return result;
}

}  // namespace thrifty::lang
