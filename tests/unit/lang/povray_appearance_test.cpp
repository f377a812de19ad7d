// POV-Ray's appearance: colours, pigment, finish, texture, #default, material { texture }; the Lambertian material
// each gives (diffuse = pigment * finish diffuse, emission = pigment * emission).
#include <gtest/gtest.h>

#include "lang_test_util.h"

namespace thrifty::lang {
namespace {

using testing::errors_of;
using testing::kCameraAndLight;
using testing::parse_snippet;
using testing::value_of;

// The material of the last mesh of a snippet that parses.
scene::Material last_material(const std::string& text) {
  ParseResult r = parse_snippet(text);
  EXPECT_TRUE(r.ok()) << r.diagnostics.format_all();
  if (r.scene.meshes.empty()) return {};
  return r.scene.materials[r.scene.meshes.back().material];
}

void expect_near(glm::vec3 a, glm::vec3 b) {
  EXPECT_NEAR(a.x, b.x, 1e-6f);
  EXPECT_NEAR(a.y, b.y, 1e-6f);
  EXPECT_NEAR(a.z, b.z, 1e-6f);
}

// color, colour, rgb and red / green / blue give the same vector; rgbf / rgbt keep filter and transmit.
TEST(PovColours, Forms) {
  EXPECT_EQ(value_of("color rgb <1, 0.5, 0>"), "<1, 0.5, 0>");
  EXPECT_EQ(value_of("colour red 1 green 0.5"), "<1, 0.5, 0>");
  EXPECT_EQ(value_of("color <0, 0, 1> red 1"), "<1, 0, 1>");
  EXPECT_EQ(value_of("rgbf <1, 1, 1, 0.5>"), "rgbft <1, 1, 1, 0.5, 0>");
  EXPECT_EQ(value_of("rgbt <1, 1, 1, 0.5>"), "rgbft <1, 1, 1, 0, 0.5>");
  EXPECT_EQ(value_of("rgbft <1, 1, 1, 0.2, 0.3>"), "rgbft <1, 1, 1, 0.2, 0.3>");
  EXPECT_EQ(value_of("rgbf 1"), "rgbft <1, 1, 1, 1, 0>");
  EXPECT_EQ(value_of("color rgb 1 filter 0.5"), "rgbft <1, 1, 1, 0.5, 0>");
  EXPECT_EQ(value_of("rgbf <1, 1, 1, 0.5> * 0.5"), "rgbft <0.5, 0.5, 0.5, 0.25, 0>");
  EXPECT_EQ(value_of("color 0.5"), "<0.5, 0.5, 0.5>");
}

// A colour of the wrong size: one exact diagnostic.
TEST(PovColours, WrongComponentCount) {
  EXPECT_EQ(errors_of(kCameraAndLight + "#declare C = rgbf <1, 1, 1>;\n"),
            R"txt(t.scene:3:19: error: 'rgbf' takes 4 components, found 3
  #declare C = rgbf <1, 1, 1>;
                    ^
)txt");
}

// Diffuse reflectance is the pigment colour times finish diffuse, POV-Ray's default 0.6.
TEST(PovAppearance, PigmentTimesDiffuse) {
  expect_near(last_material("sphere { 0, 1 pigment { color rgb <1, 0.5, 0> } }").diffuse, {0.6f, 0.3f, 0.0f});
  expect_near(last_material("sphere { 0, 1 pigment { rgb 1 } finish { diffuse 0.8 } }").diffuse, glm::vec3(0.8f));
  expect_near(last_material("sphere { 0, 1 texture { pigment { color red 1 } finish { diffuse albedo 0.5 } } }")
                  .diffuse,
              {0.5f, 0.0f, 0.0f});
}

// Declared pigments, finishes and textures are used by name; the texture's name names the material.
TEST(PovAppearance, Declarations) {
  scene::Material m = last_material(
      "#declare Brick = rgb <0.7, 0.3, 0.2>;\n#declare P = pigment { Brick }\n"
      "#declare F = finish { diffuse 0.9 ambient 0 }\n#declare T = texture { pigment { P } finish { F } }\n"
      "box { 0, 1 texture { T } }\n");
  expect_near(m.diffuse, {0.63f, 0.27f, 0.18f});
  EXPECT_EQ(m.name, "T");
  EXPECT_EQ(last_material("#declare Red = rgb x; box { 0, 1 pigment { Red } }").name, "Red");
}

// emission times the pigment is emitted radiance; the diffuse part still reflects.
TEST(PovAppearance, Emission) {
  scene::Material m = last_material("sphere { 0, 1 pigment { rgb <1, 0.5, 0.25> } finish { emission 4 diffuse 0 } }");
  expect_near(m.emission, {4.0f, 2.0f, 1.0f});
  expect_near(m.diffuse, glm::vec3(0.0f));
}

// ambient lights a POV-Ray 3.6 radiosity scene (times ambient_light); elsewhere it is ignored with one warning.
TEST(PovAppearance, AmbientAsLight) {
  scene::Material lit = last_material(
      "#version 3.6;\nglobal_settings { radiosity { } ambient_light 2 }\n"
      "sphere { 0, 1 pigment { rgb 1 } finish { ambient 0.5 } }\n");
  expect_near(lit.emission, glm::vec3(1.0f));
  ParseResult r = parse_snippet("sphere { 0, 1 pigment { rgb 1 } finish { ambient 0.5 } }\n"
                                "sphere { 0, 1 pigment { rgb 1 } finish { ambient 0.3 } }\n");
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.scene.materials[r.scene.meshes.back().material].emission, glm::vec3(0.0f));
  EXPECT_EQ(r.diagnostics.format_all(),
            R"txt(t.scene:3:15: warning: 'ambient' is ignored: thrifty computes the indirect light it imitates (it is a light only in a POV-Ray 3.6 radiosity scene; use 'emission') (reported once)
  sphere { 0, 1 pigment { rgb 1 } finish { ambient 0.5 } }
                ^
)txt");
}

// A reflectance of 1 or more is clamped below 1, with one warning.
TEST(PovAppearance, ClampedReflectance) {
  ParseResult r = parse_snippet("box { 0, 1 pigment { rgb 2 } finish { diffuse 1 } }\n");
  ASSERT_TRUE(r.ok());
  expect_near(r.scene.materials[r.scene.meshes.back().material].diffuse, glm::vec3(0.999f));
  EXPECT_EQ(r.diagnostics.format_all(),
            R"txt(t.scene:3:12: warning: pigment colour times finish diffuse is <2, 2, 2>, outside [0, 1); clamped to [0, 0.999] (a surface cannot reflect more than it receives; reported once)
  box { 0, 1 pigment { rgb 2 } finish { diffuse 1 } }
             ^
)txt");
}

// Highlights, mirrors, normals and interiors are accepted and ignored, one warning per kind.
TEST(PovAppearance, IgnoredFeatures) {
  ParseResult r = parse_snippet(
      "sphere { 0, 1 texture { pigment { rgbt <1, 1, 1, 0.5> } normal { bumps 0.3 scale 0.1 }\n"
      "  finish { phong 1 phong_size 40 reflection { 0.2 metallic } specular 0.3 roughness 0.01 } }\n"
      "  interior { ior 1.5 } }\n"
      "sphere { 0, 1 finish { phong 0.5 } }\n");
  ASSERT_TRUE(r.ok()) << r.diagnostics.format_all();
  std::string kinds;
  for (const auto& d : r.diagnostics.items) kinds += d.message.substr(0, d.message.find(' ')) + " ";
  EXPECT_EQ(kinds, "'normal' 'phong' 'phong_size' 'reflection' 'specular' 'roughness' 'interior' filter ");
}

// #default changes the texture that later pigments, finishes and bare objects start from; a later #default starts
// from the one in force.
TEST(PovAppearance, Default) {
  ParseResult r = parse_snippet("#default { finish { diffuse 0.5 ambient 0 } }\n"
                                "box { 0, 1 pigment { rgb 1 } }\n"
                                "#default { texture { pigment { rgb <1, 0, 0> } } }\n"
                                "box { 0, 1 }\n");
  ASSERT_TRUE(r.ok()) << r.diagnostics.format_all();
  expect_near(r.scene.materials[r.scene.meshes[1].material].diffuse, glm::vec3(0.5f));
  expect_near(r.scene.materials[r.scene.meshes[2].material].diffuse, {0.5f, 0.0f, 0.0f});  // keeps diffuse 0.5
}

// POV-Ray's material { texture { } interior { } } and the native material { diffuse } live side by side.
TEST(PovAppearance, PovMaterial) {
  expect_near(last_material("#declare M = material { texture { pigment { rgb 0.5 } } interior { ior 1.3 } }\n"
                            "box { 0, 1 material { M } }")
                  .diffuse,
              glm::vec3(0.3f));
  expect_near(last_material("box { 0, 1 material { diffuse 0.25 } }").diffuse, glm::vec3(0.25f));
}

// A union's pigment goes to the children without an appearance of their own.
TEST(PovAppearance, UnionPigment) {
  ParseResult r = parse_snippet("union { box { 0, 1 } box { 2, 3 pigment { rgb <0, 1, 0> } } pigment { rgb 1 } }\n");
  ASSERT_TRUE(r.ok()) << r.diagnostics.format_all();
  expect_near(r.scene.materials[r.scene.meshes[1].material].diffuse, glm::vec3(0.6f));
  expect_near(r.scene.materials[r.scene.meshes[2].material].diffuse, {0.0f, 0.6f, 0.0f});
}

// A drawn pattern's material is the mean of the colours it lists (colour maps included): what the radiosity
// solution reflects; the pattern itself is the mesh's texture (povray_texture_test.cpp), without a warning.
TEST(PovAppearance, PatternsAverage) {
  ParseResult ok = parse_snippet(
      "box { 0, 1 pigment { checker color rgb 1 color rgb 0 scale 0.5 } }\n"
      "box { 0, 1 pigment { gradient y color_map { [0 rgb <1, 0, 0>] [1 rgb <0, 0, 1>] } turbulence 0.5 } }\n");
  ASSERT_TRUE(ok.ok()) << ok.diagnostics.format_all();
  expect_near(ok.scene.materials[ok.scene.meshes[1].material].diffuse, glm::vec3(0.3f));
  expect_near(ok.scene.materials[ok.scene.meshes[2].material].diffuse, {0.3f, 0.0f, 0.3f});
  EXPECT_NE(ok.scene.meshes[1].texture, scene::kNoTexture);
  EXPECT_NE(ok.scene.meshes[2].texture, scene::kNoTexture);
  EXPECT_TRUE(ok.diagnostics.items.empty()) << ok.diagnostics.format_all();
}

// Mistakes in appearance: exact diagnostics.
TEST(PovAppearance, Errors) {
  EXPECT_EQ(errors_of(kCameraAndLight + "box { 0, 1 finish { shiny 1 } }\n"),
            R"txt(t.scene:3:21: error: unknown finish keyword 'shiny' (thrifty reads diffuse, ambient and emission, and ignores the highlight and mirror keywords)
  box { 0, 1 finish { shiny 1 } }
                      ^
)txt");
  EXPECT_EQ(errors_of(kCameraAndLight + "box { 0, 1 pigment { \"red\" } }\n"),
            R"txt(t.scene:3:22: error: expected a colour in a pigment, found a string
  box { 0, 1 pigment { "red" } }
                       ^
)txt");
  EXPECT_EQ(errors_of(kCameraAndLight + "#declare F = finish { diffuse 0.5 }\nbox { 0, 1 texture { F } }\n"),
            R"txt(t.scene:4:22: error: expected a declared texture, found a finish
  box { 0, 1 texture { F } }
                       ^
)txt");
}

}  // namespace
}  // namespace thrifty::lang
