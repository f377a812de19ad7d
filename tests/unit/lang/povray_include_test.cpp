// thrifty's own textures.inc, metals.inc, golds.inc, glass.inc, woods.inc, stones.inc and shapes.inc: found without
// -I, every name of the kind POV-Ray gives it (pigment, texture, material, colour, finish, object, macro), with
// diffuse approximations of their colours.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include "lang_test_util.h"

namespace thrifty::lang {
namespace {

using testing::parse_snippet;

const std::string kIncludes =
    "#include \"textures.inc\"\n#include \"metals.inc\"\n#include \"glass.inc\"\n#include \"woods.inc\"\n"
    "#include \"stones.inc\"\n#include \"shapes.inc\"\n#include \"stones1.inc\"\n";

glm::vec3 diffuse_of(const ParseResult& r, std::size_t mesh) {
  return r.scene.materials[r.scene.meshes.at(mesh).material].diffuse;
}

TEST(PovIncludes, NamesHaveTheirKindsAndColours) {
  // T_Brass_3B is brass shade 3 <0.58, 0.42, 0.2> under the finish B (diffuse 0.75); Jade is a pigment under the
  // default finish (diffuse 0.6); glass reflects 0.1 of its tint; woods and stones are plain tones.
  ParseResult r = parse_snippet(kIncludes +
                                "sphere { 0, 1 texture { T_Brass_3B } }\n"
                                "sphere { 0, 1 pigment { Jade } }\n"
                                "sphere { 0, 1 material { M_Glass } }\n"
                                "sphere { 0, 1 texture { T_Wood20 } }\n"
                                "sphere { 0, 1 texture { T_Stone25 } }\n"
                                "sphere { 0, 1 texture { T_Gold_5E } finish { F_Glass6 } pigment { P_WoodGrain3A } }\n");
  ASSERT_TRUE(r.ok()) << r.diagnostics.format_all();
  EXPECT_TRUE(r.diagnostics.items.empty()) << r.diagnostics.format_all();
  EXPECT_NEAR(diffuse_of(r, 1).x, 0.58f * 0.75f, 1e-5f);
  EXPECT_NEAR(diffuse_of(r, 1).z, 0.2f * 0.75f, 1e-5f);
  EXPECT_NEAR(diffuse_of(r, 2).y, 0.55f * 0.6f, 1e-5f);
  EXPECT_NEAR(diffuse_of(r, 3).x, 0.09f, 1e-5f);
  for (std::size_t m : {4u, 5u}) EXPECT_GT(diffuse_of(r, m).x, 0.2f);
  EXPECT_LT(diffuse_of(r, 6).x, 0.1f);  // the later finish { F_Glass6 } changes the gold texture's finish
}

TEST(PovIncludes, ShapesMacrosMakeObjects) {
  // Round_Box gives three boxes, 8 spheres and 12 cylinders; Disk_Y is a capped cylinder from y = -1 to 1.
  ParseResult r = parse_snippet(kIncludes + "object { Round_Box(<0, 0, 0>, <2, 1, 1>, 0.1, 1) }\n"
                                            "object { Disk_Y }\nobject { Round_Cylinder(0, 2 * x, 0.5, 0.1, 0) }\n");
  ASSERT_TRUE(r.ok()) << r.diagnostics.format_all();
  EXPECT_EQ(r.scene.meshes.size(), 1u + 23u + 1u + 4u);
  for (const glm::vec3& p : r.scene.meshes[24].positions) EXPECT_LE(std::abs(p.y), 1.0f + 1e-6f);
  // The rounded cylinder's rims lie across its axis (x): every rim point is within 0.5 of the axis.
  for (std::size_t m = 27; m < 29; ++m)
    for (const glm::vec3& p : r.scene.meshes[m].positions) EXPECT_LE(std::hypot(p.y, p.z), 0.5f + 1e-4f);
}

TEST(PovIncludes, DeclaredColourMapsFromWoodmaps) {
  // woods.inc brings woodmaps.inc: color_map { M_Wood1A } takes a declared map, which is its mean colour; wood
  // is drawn, so no warning.
  ParseResult r = parse_snippet("#include \"woods.inc\"\n"
                                "sphere { 0, 1 pigment { wood color_map { M_Wood1A } } finish { diffuse 1 } }\n"
                                "sphere { 0, 1 pigment { P_WoodGrain18A color_map { M_Wood1B } } }\n");
  ASSERT_TRUE(r.ok()) << r.diagnostics.format_all();
  EXPECT_TRUE(r.diagnostics.items.empty()) << r.diagnostics.format_all();
  EXPECT_NEAR(diffuse_of(r, 1).x, 0.72f, 1e-5f);
}

TEST(PovIncludes, LayeredDeclaredTextureShowsItsBottomLayer) {
  // POV-Ray's woods demos declare two-layer textures; the bottom layer is shown, with one warning.
  ParseResult r = parse_snippet("#declare T = texture { pigment { rgb 0.5 } }\n    texture { pigment { rgb 0.2 } }\n"
                                "sphere { 0, 1 texture { T } }\n");
  ASSERT_TRUE(r.ok()) << r.diagnostics.format_all();
  EXPECT_NEAR(diffuse_of(r, 1).x, 0.3f, 1e-6f);
  EXPECT_EQ(r.diagnostics.format_all(),
            "t.scene:4:5: warning: a layered texture shows its first (bottom) layer only: thrifty draws no "
            "transparency (reported once)\n      texture { pigment { rgb 0.2 } }\n      ^\n");
}

TEST(PovIncludes, SkiesAndRegularSolids) {
  // sky_sphere { S_Cloud1 } takes skies.inc's declared sky; shapes2.inc's solids are closed polyhedra (the
  // octahedron |x| + |y| + |z| <= 1 holds 4 / 3).
  ParseResult r = parse_snippet("#include \"skies.inc\"\n#include \"shapes2.inc\"\nsky_sphere { S_Cloud1 }\n"
                                "object { Octahedron }\n");
  ASSERT_TRUE(r.ok()) << r.diagnostics.format_all();
  double volume = 0.0;
  std::size_t sky = 0;
  for (std::size_t i = 1; i < r.scene.meshes.size(); ++i) {  // mesh 0: the snippet's light
    const scene::Mesh& m = r.scene.meshes[i];
    if (r.scene.materials[m.material].name == "sky_sphere") {
      ++sky;
      EXPECT_NEAR(r.scene.materials[m.material].emission.x, 0.65f, 1e-5f);
      continue;
    }
    for (std::size_t t = 0; t < m.triangle_count(); ++t)
      volume += glm::dot(glm::dvec3(m.positions[m.indices[3 * t]]),
                         glm::cross(glm::dvec3(m.positions[m.indices[3 * t + 1]]),
                                    glm::dvec3(m.positions[m.indices[3 * t + 2]]))) / 6.0;
  }
  EXPECT_EQ(sky, 1u);
  EXPECT_NEAR(volume, 4.0 / 3.0, 1e-4);
}

TEST(PovIncludes, RhomboidAndVZero) {
  // shapes2.inc's Rhomboid: |y| <= 1, |z| <= 1 between planes 2 apart leaning 30 degrees, 8 / cos 30 in volume;
  // math.inc's VZero is true of the zero vector only (the sphere is placed only if both tests hold).
  ParseResult r = parse_snippet("#include \"shapes2.inc\"\n#include \"math.inc\"\nobject { Rhomboid }\n"
                                "#if (VZero(<0, 0, 0>) & !VZero(<0, 1e-3, 0>)) sphere { 5 * x, 1 } #end\n");
  ASSERT_TRUE(r.ok()) << r.diagnostics.format_all();
  ASSERT_EQ(r.scene.meshes.size(), 8u);  // the light, the rhomboid's six faces (one per plane), the sphere
  EXPECT_GT(r.scene.meshes[7].positions[0].x, 3.0f);
  double volume = 0.0;
  for (std::size_t i = 1; i < 7; ++i) {
    const scene::Mesh& m = r.scene.meshes[i];
    for (std::size_t t = 0; t < m.triangle_count(); ++t)
      volume += glm::dot(glm::dvec3(m.positions[m.indices[3 * t]]),
                         glm::cross(glm::dvec3(m.positions[m.indices[3 * t + 1]]),
                                    glm::dvec3(m.positions[m.indices[3 * t + 2]]))) / 6.0;
  }
  EXPECT_NEAR(volume, 8.0 / std::cos(std::numbers::pi / 6.0), 1e-4);
}

}  // namespace
}  // namespace thrifty::lang
