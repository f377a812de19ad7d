#include "export/lit_mesh.h"

#include <assimp/scene.h>

#include <algorithm>
#include <array>
#include <assimp/Exporter.hpp>
#include <bit>
#include <cctype>
#include <memory>
#include <numbers>
#include <set>
#include <vector>

#include <glm/common.hpp>

#include "export/ply_file.h"

namespace thrifty::exporter {
namespace {

// glTF 2.0 (3.7.2.1): COLOR_0 is linear and every component must lie in [0, 1].
aiColor4D vertex_colour(glm::vec3 B, double exposure) {
  const glm::vec3 L = glm::clamp(B * static_cast<float>(exposure / std::numbers::pi), 0.0f, 1.0f);
  return {L.x, L.y, L.z, 1.0f};
}

// assimp's glTF exporter joins vertices at one position even when their colours differ (a box corner would take one
// wall's colour onto the others). So the glb gets several meshes: the triangles that share vertices stay together,
// and each such group goes into the first mesh that has none of its positions yet.
std::vector<std::uint32_t> mesh_of_triangles(const solver::LeafMesh& mesh) {
  const std::size_t n = mesh.triangle_count();
  std::vector<std::uint32_t> out(n, 0);
  std::vector<std::uint32_t> root(mesh.positions.size());
  for (std::uint32_t v = 0; v < root.size(); ++v) root[v] = v;
  auto find = [&](std::uint32_t v) {
    while (root[v] != v) v = root[v] = root[root[v]];
    return v;
  };
  for (std::size_t t = 0; t < n; ++t)
    for (int k = 1; k < 3; ++k) root[find(mesh.indices[3 * t + k])] = find(mesh.indices[3 * t]);
  std::vector<std::vector<std::uint32_t>> group_vertices(root.size());
  for (std::uint32_t v = 0; v < root.size(); ++v) group_vertices[find(v)].push_back(v);
  auto key = [&](std::uint32_t v) {
    const glm::vec3& p = mesh.positions[v];
    return std::array<std::uint32_t, 3>{std::bit_cast<std::uint32_t>(p.x), std::bit_cast<std::uint32_t>(p.y),
                                        std::bit_cast<std::uint32_t>(p.z)};
  };
  std::vector<std::set<std::array<std::uint32_t, 3>>> taken;
  std::vector<std::uint32_t> mesh_of_group(root.size(), 0);
  for (std::uint32_t g = 0; g < root.size(); ++g) {
    if (group_vertices[g].empty()) continue;
    std::uint32_t m = 0;
    auto fits = [&](std::uint32_t i) {
      for (std::uint32_t v : group_vertices[g])
        if (taken[i].count(key(v))) return false;
      return true;
    };
    while (m < taken.size() && !fits(m)) ++m;
    if (m == taken.size()) taken.emplace_back();
    for (std::uint32_t v : group_vertices[g]) taken[m].insert(key(v));
    mesh_of_group[g] = m;
  }
  for (std::size_t t = 0; t < n; ++t) out[t] = mesh_of_group[find(mesh.indices[3 * t])];
  return out;
}

// The triangles of one output mesh, with their vertices renumbered from 0 in order of first use.
aiMesh* part_of(const solver::LeafMesh& mesh, const std::vector<std::uint32_t>& mesh_of, std::uint32_t part,
                double exposure) {
  std::vector<std::uint32_t> local(mesh.positions.size(), ~0u), vertices, triangles;
  for (std::uint32_t t = 0; t < mesh_of.size(); ++t) {
    if (mesh_of[t] != part) continue;
    triangles.push_back(t);
    for (int k = 0; k < 3; ++k) {
      std::uint32_t v = mesh.indices[3 * t + k];
      if (local[v] == ~0u) local[v] = static_cast<std::uint32_t>(vertices.size()), vertices.push_back(v);
    }
  }
  auto* m = new aiMesh();
  m->mMaterialIndex = 0;
  m->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
  m->mNumVertices = static_cast<unsigned int>(vertices.size());
  m->mVertices = new aiVector3D[m->mNumVertices];
  m->mColors[0] = new aiColor4D[m->mNumVertices];
  for (unsigned int i = 0; i < m->mNumVertices; ++i) {
    const glm::vec3& p = mesh.positions[vertices[i]];
    m->mVertices[i] = aiVector3D(p.x, p.y, p.z);
    m->mColors[0][i] = vertex_colour(mesh.vertex_B[vertices[i]], exposure);
  }
  m->mNumFaces = static_cast<unsigned int>(triangles.size());
  m->mFaces = new aiFace[m->mNumFaces];
  for (unsigned int f = 0; f < m->mNumFaces; ++f) {
    const std::uint32_t* c = &mesh.indices[3 * triangles[f]];
    m->mFaces[f].mNumIndices = 3;
    m->mFaces[f].mIndices = new unsigned int[3]{local[c[0]], local[c[1]], local[c[2]]};
  }
  return m;
}

// One default material and one node over every mesh: the smallest scene assimp's exporters accept. aiScene's
// destructor frees every array made here.
std::unique_ptr<aiScene> scene_of(const solver::LeafMesh& mesh, double exposure) {
  const std::vector<std::uint32_t> mesh_of = mesh_of_triangles(mesh);
  std::uint32_t parts = 0;
  for (std::uint32_t m : mesh_of) parts = std::max(parts, m + 1);
  auto scene = std::make_unique<aiScene>();
  scene->mNumMaterials = 1;
  scene->mMaterials = new aiMaterial* [1] { new aiMaterial() };
  scene->mNumMeshes = parts;
  scene->mMeshes = new aiMesh*[parts];
  scene->mRootNode = new aiNode();
  scene->mRootNode->mNumMeshes = parts;
  scene->mRootNode->mMeshes = new unsigned int[parts];
  for (std::uint32_t p = 0; p < parts; ++p) {
    scene->mMeshes[p] = part_of(mesh, mesh_of, p, exposure);
    scene->mRootNode->mMeshes[p] = p;
  }
  return scene;
}

}  // namespace

std::optional<LitMeshFormat> lit_mesh_format_for(const std::string& path) {
  std::size_t dot = path.find_last_of('.');
  if (dot == std::string::npos) return std::nullopt;
  std::string ext = path.substr(dot + 1);
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext == "ply") return LitMeshFormat::ply;
  if (ext == "glb") return LitMeshFormat::glb;
  return std::nullopt;
}

std::optional<std::string> write_lit_mesh(const solver::LeafMesh& mesh, double exposure, LitMeshFormat format,
                                          const std::string& path) {
  if (mesh.positions.empty() || mesh.vertex_B.size() != mesh.positions.size())
    return "cannot export " + path + ": the leaf mesh is empty";
  if (format == LitMeshFormat::ply) return write_lit_ply(mesh, exposure, path);
  std::unique_ptr<aiScene> scene = scene_of(mesh, exposure);
  Assimp::Exporter exporter;
  if (exporter.Export(scene.get(), "glb2", path) != aiReturn_SUCCESS)
    return "cannot export " + path + ": " + std::string(exporter.GetErrorString());
  return std::nullopt;
}

}  // namespace thrifty::exporter
