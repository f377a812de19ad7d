// The exported lit mesh reads back with assimp: the leaf mesh's vertex and triangle counts, its triangles, and the
// colours PLY (8-bit display values, as the PNG shows them) and glb (linear) promise; the PLY's float radiance,
// read by the test itself (assimp drops unknown properties), is the leaf mesh's vertex radiosity / pi.
#include "export/lit_mesh.h"

#include <assimp/scene.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <bit>
#include <assimp/Importer.hpp>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <numbers>

#include "export/ply_file.h"
#include "gather/image/image_io.h"
#include "solver/input_geometry.h"
#include "tests/unit/solver/test_scenes.h"
#include "tests/unit/temp_dir.h"

namespace thrifty::exporter {
namespace {

using namespace solver::testing;

const solver::Solution& lit_room() {
  static const solver::Solution s = [] {
    scene::Scene room;
    add_box(add_mesh(room, add_material(room, glm::vec3(0.6f, 0.5f, 0.4f))), glm::vec3(0), glm::vec3(2), true);
    add_quad(add_mesh(room, add_material(room, glm::vec3(0), glm::vec3(3))), {0.7f, 1.99f, 0.7f}, {0.6f, 0, 0},
             {0, 0, 0.6f}, glm::vec3(0, -1, 0));
    solver::InputGeometry g = geometry_of(room);
    scene::RadiositySettings r;
    r.min_area = 0.1;
    r.shadow_rays = 4;
    return solve_quietly(g, r);
  }();
  return s;
}

const aiMesh* read_back(Assimp::Importer& importer, const std::string& path) {
  const aiScene* scene = importer.ReadFile(path, 0);
  EXPECT_TRUE(scene && scene->mNumMeshes == 1) << path << ": " << importer.GetErrorString();
  return scene && scene->mNumMeshes == 1 ? scene->mMeshes[0] : nullptr;
}

glm::vec3 radiance(const solver::LeafMesh& m, std::size_t v, double exposure) {
  return m.vertex_B[v] * static_cast<float>(exposure / std::numbers::pi);
}

TEST(LitMesh, FormatFromTheExtension) {
  EXPECT_EQ(lit_mesh_format_for("a/lit.PLY"), LitMeshFormat::ply);
  EXPECT_EQ(lit_mesh_format_for("lit.glb"), LitMeshFormat::glb);
  EXPECT_FALSE(lit_mesh_format_for("lit.obj"));
  EXPECT_FALSE(lit_mesh_format_for("lit"));
}

TEST(LitMesh, PlyReadsBackWithThePngDisplayValues) {
  // Every vertex and triangle comes back, each vertex with lround(255 sRGB(exposure B / pi)) per channel.
  const solver::LeafMesh& m = lit_room().leaf_mesh;
  test::TempDir dir("lit-ply");
  ASSERT_FALSE(write_lit_mesh(m, 2.0, LitMeshFormat::ply, dir.file("lit.ply")));
  Assimp::Importer importer;
  const aiMesh* back = read_back(importer, dir.file("lit.ply"));
  ASSERT_TRUE(back);
  ASSERT_EQ(back->mNumVertices, m.positions.size());
  ASSERT_EQ(back->mNumFaces, m.triangle_count());
  ASSERT_TRUE(back->HasVertexColors(0));
  for (unsigned int v = 0; v < back->mNumVertices; ++v) {
    glm::vec3 L = radiance(m, v, 2.0);
    for (int c = 0; c < 3; ++c) {
      float expected = std::lround(255.0f * gather::srgb_from_linear(std::min(L[c], 1.0f))) / 255.0f;
      ASSERT_NEAR((&back->mColors[0][v].r)[c], expected, 1e-6f) << "vertex " << v << " channel " << c;
    }
    ASSERT_EQ(back->mVertices[v].y, m.positions[v].y);
  }
  for (unsigned int t = 0; t < back->mNumFaces; ++t)
    for (int k = 0; k < 3; ++k) ASSERT_EQ(back->mFaces[t].mIndices[k], m.indices[3 * t + k]) << t;
}

TEST(LitMesh, PlyHoldsTheLinearRadianceAsFloats) {
  // The PLY's radiance_red/green/blue are vertex_B / pi bit for bit, without the exposure, beside positions and
  // 8-bit display values, in the binary little-endian layout its header declares.
  const solver::LeafMesh& m = lit_room().leaf_mesh;
  test::TempDir dir("lit-ply-float");
  ASSERT_FALSE(write_lit_mesh(m, 2.0, LitMeshFormat::ply, dir.file("lit.ply")));
  std::ifstream in(dir.file("lit.ply"), std::ios::binary);
  const std::string file((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t end = file.find("end_header\n");
  ASSERT_NE(end, std::string::npos);
  const std::string head = file.substr(0, end);
  EXPECT_NE(head.find("format binary_little_endian 1.0\n"), std::string::npos);
  EXPECT_NE(head.find("element vertex " + std::to_string(m.positions.size()) +
                      "\nproperty float x\nproperty float y\nproperty float z\n"
                      "property uchar red\nproperty uchar green\nproperty uchar blue\n"
                      "property float radiance_red\nproperty float radiance_green\nproperty float radiance_blue\n"
                      "element face " + std::to_string(m.triangle_count()) + "\n"),
            std::string::npos)
      << head;
  const std::size_t record = 3 * 4 + 3 + 3 * 4, body = end + std::strlen("end_header\n");
  ASSERT_EQ(file.size(), body + m.positions.size() * record + m.triangle_count() * 13);
  auto float_at = [&](std::size_t at) {
    std::uint32_t bits = 0;
    for (int i = 0; i < 4; ++i) bits |= std::uint32_t(static_cast<unsigned char>(file[at + i])) << (8 * i);
    return std::bit_cast<float>(bits);
  };
  int bright = 0;
  for (std::size_t v = 0; v < m.positions.size(); ++v) {
    const std::size_t at = body + v * record;
    for (int c = 0; c < 3; ++c) {
      ASSERT_EQ(float_at(at + 4 * c), m.positions[v][c]) << "vertex " << v;
      const float L = float_at(at + 15 + 4 * c);
      ASSERT_EQ(L, vertex_radiance(m, v)[c]) << "vertex " << v << " channel " << c;
      ASSERT_NEAR(L, m.vertex_B[v][c] / std::numbers::pi, 1e-6 * (1.0 + m.vertex_B[v][c]));
    }
    bright += float_at(at + 15) > 1.0f;
  }
  EXPECT_GT(bright, 0);  // the light's vertices (radiance 3) keep values above 1, where the 8-bit ones saturate
}

TEST(LitMesh, GlbReadsBackWithLinearColours) {
  // glb: every vertex and triangle, each corner at its leaf-mesh position with COLOR_0 = exposure B / pi, linear,
  // clamped to [0, 1]. The leaf mesh arrives in several meshes (assimp's glTF exporter would otherwise join the
  // vertices at one position, whatever their colours), so the corners are compared as sorted lists.
  const solver::LeafMesh& m = lit_room().leaf_mesh;
  test::TempDir dir("lit-glb");
  ASSERT_FALSE(write_lit_mesh(m, 1.0, LitMeshFormat::glb, dir.file("lit.glb")));
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(dir.file("lit.glb"), 0);
  ASSERT_TRUE(scene) << importer.GetErrorString();
  using Corner = std::array<float, 6>;
  std::vector<Corner> read, expected;
  std::size_t vertices = 0;
  for (unsigned int i = 0; i < scene->mNumMeshes; ++i) {
    const aiMesh* back = scene->mMeshes[i];
    ASSERT_TRUE(back->HasVertexColors(0));
    vertices += back->mNumVertices;
    for (unsigned int t = 0; t < back->mNumFaces; ++t)
      for (unsigned int k = 0; k < 3; ++k) {
        unsigned int v = back->mFaces[t].mIndices[k];
        const aiVector3D& p = back->mVertices[v];
        const aiColor4D& c = back->mColors[0][v];
        read.push_back({p.x, p.y, p.z, c.r, c.g, c.b});
      }
  }
  int bright = 0;
  for (std::size_t i = 0; i < m.indices.size(); ++i) {
    const std::uint32_t v = m.indices[i];
    glm::vec3 L = glm::clamp(radiance(m, v, 1.0), 0.0f, 1.0f);
    expected.push_back({m.positions[v].x, m.positions[v].y, m.positions[v].z, L.x, L.y, L.z});
    bright += L.x > 0.05f;
  }
  EXPECT_EQ(vertices, m.positions.size());
  std::sort(read.begin(), read.end());
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(read, expected);
  EXPECT_GT(bright, 10);  // the room is lit: the test compares colours, not zeros
}

}  // namespace
}  // namespace thrifty::exporter
