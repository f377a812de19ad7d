// POV-Ray patterns as textures (lang/scene/texture.h): what each pattern reads into the scene's texture, the
// mean colour the material keeps for the radiosity solution, the pattern's frame through its own and its
// object's transforms, and the one warning per pattern not drawn yet.
#include <gtest/gtest.h>

#include "lang/parse.h"
#include "lang/scene/texture.h"
#include "lang_test_util.h"

namespace thrifty::lang {
namespace {

using testing::parse_snippet;

void expect_near(glm::vec3 a, glm::vec3 b, float tolerance = 1e-5f) {
  EXPECT_NEAR(a.x, b.x, tolerance);
  EXPECT_NEAR(a.y, b.y, tolerance);
  EXPECT_NEAR(a.z, b.z, tolerance);
}

// The last mesh's texture of a snippet that parses without diagnostics.
scene::Texture last_texture(const std::string& text, const scene::Material** material = nullptr) {
  static ParseResult r;
  r = parse_snippet(text);
  EXPECT_TRUE(r.ok()) << r.diagnostics.format_all();
  EXPECT_TRUE(r.diagnostics.items.empty()) << r.diagnostics.format_all();
  if (r.scene.meshes.empty() || r.scene.meshes.back().texture == scene::kNoTexture) {
    ADD_FAILURE() << "no texture";
    return {};
  }
  if (material) *material = &r.scene.materials[r.scene.meshes.back().material];
  return r.scene.textures[r.scene.meshes.back().texture];
}

// checker: POV-Ray's cell rule (colour 1 where floor x + floor y + floor z is even), the finish's diffuse, the
// mean for the solution.
TEST(PovTextures, Checker) {
  const scene::Material* m = nullptr;
  scene::Texture t = last_texture("box { -2, 2 pigment { checker rgb 1, rgb <0.2, 0.4, 0> } finish { diffuse 0.5 } }\n",
                                  &m);
  EXPECT_EQ(t.pattern, scene::Pattern::checker);
  EXPECT_FLOAT_EQ(t.diffuse, 0.5f);
  expect_near(scene::texture_colour(t, {0.5f, 0.0f, 0.5f}), glm::vec3(1.0f));
  expect_near(scene::texture_colour(t, {1.5f, 0.0f, 0.5f}), {0.2f, 0.4f, 0.0f});
  expect_near(scene::texture_colour(t, {-0.5f, 0.0f, 0.5f}), {0.2f, 0.4f, 0.0f});
  expect_near(scene::texture_colour(t, {-0.5f, 0.0f, -0.5f}), glm::vec3(1.0f));
  // A floor at y = 0 (or a hair below it) is in the y = 0 layer of cells.
  expect_near(scene::texture_colour(t, {0.5f, -1e-6f, 0.5f}), glm::vec3(1.0f));
  expect_near(scene::texture_reflectance(t, {1.5f, 0.0f, 0.5f}), {0.1f, 0.2f, 0.0f});
  expect_near(m->diffuse, {0.3f, 0.35f, 0.25f});  // the mean of the two, times diffuse
}

// checker without colours: POV-Ray's blue and green.
TEST(PovTextures, CheckerDefaultColours) {
  const scene::Material* m = nullptr;
  scene::Texture t = last_texture("box { 0, 1 pigment { checker } finish { diffuse 1 } }\n", &m);
  expect_near(scene::texture_colour(t, {0.5f, 0.5f, 0.5f}), {0.0f, 0.0f, 1.0f});
  expect_near(scene::texture_colour(t, {1.5f, 0.5f, 0.5f}), {0.0f, 1.0f, 0.0f});
  expect_near(m->diffuse, {0.0f, 0.5f, 0.5f});
}

// The pattern's own scale, then the object's transforms written after the pigment move it; those before do not.
TEST(PovTextures, FrameFollowsTheObject) {
  scene::Texture t = last_texture("box { 0, 1 pigment { checker rgb 1, rgb 0 scale 0.5 } translate <0.5, 0, 0> }\n");
  expect_near(scene::texture_colour(t, {0.75f, 0.1f, 0.1f}), glm::vec3(1.0f));  // pattern point (0.5, .2, .2)
  expect_near(scene::texture_colour(t, {0.25f, 0.1f, 0.1f}), glm::vec3(0.0f));  // pattern point (-0.5, .2, .2)
  scene::Texture before = last_texture("box { 0, 1 translate <0.5, 0, 0> pigment { checker rgb 1, rgb 0 } }\n");
  expect_near(scene::texture_colour(before, {0.75f, 0.1f, 0.1f}), glm::vec3(1.0f));
  expect_near(scene::texture_colour(before, {1.25f, 0.1f, 0.1f}), glm::vec3(0.0f));
  // A declared object placed twice: each copy's pattern moves with it (a shared material cannot hold it).
  ParseResult r = parse_snippet("#declare B = box { 0, 1 pigment { checker rgb 1, rgb 0 } }\n"
                                "object { B } object { B translate x }\n");
  ASSERT_TRUE(r.ok()) << r.diagnostics.format_all();
  const std::size_t n = r.scene.meshes.size();
  const scene::Texture& a = r.scene.textures[r.scene.meshes[n - 2].texture];
  const scene::Texture& b = r.scene.textures[r.scene.meshes[n - 1].texture];
  expect_near(scene::texture_colour(a, {1.5f, 0.5f, 0.5f}), glm::vec3(0.0f));
  expect_near(scene::texture_colour(b, {1.5f, 0.5f, 0.5f}), glm::vec3(1.0f));
  EXPECT_EQ(r.scene.meshes[n - 2].material, r.scene.meshes[n - 1].material);
  // A texture's own transform moves its pigment's pattern.
  scene::Texture moved = last_texture("box { 0, 1 texture { pigment { checker rgb 1, rgb 0 } scale 2 } }\n");
  expect_near(scene::texture_colour(moved, {1.5f, 0.5f, 0.5f}), glm::vec3(1.0f));
}

// gradient: the map at frac(p . direction), interpolated linearly between entries, clamped at the ends.
TEST(PovTextures, GradientColourMap) {
  const scene::Material* m = nullptr;
  scene::Texture t = last_texture(
      "box { 0, 1 pigment { gradient y color_map { [0.2 rgb <1, 0, 0>] [0.6 rgb <0, 0, 1>] } } "
      "finish { diffuse 1 } }\n",
      &m);
  EXPECT_EQ(t.pattern, scene::Pattern::gradient);
  expect_near(scene::texture_colour(t, {0.0f, 0.1f, 0.0f}), {1.0f, 0.0f, 0.0f});
  expect_near(scene::texture_colour(t, {0.0f, 0.4f, 0.0f}), {0.5f, 0.0f, 0.5f});
  expect_near(scene::texture_colour(t, {0.0f, 0.9f, 0.0f}), {0.0f, 0.0f, 1.0f});
  expect_near(scene::texture_colour(t, {0.0f, 1.4f, 0.0f}), {0.5f, 0.0f, 0.5f});  // repeats every unit
  expect_near(m->diffuse, {0.5f, 0.0f, 0.5f});  // the mean of the listed colours, as before
  // The old two-place entries `[v1, v2 colour1 colour2]`.
  scene::Texture old = last_texture("box { 0, 1 pigment { gradient x color_map { [0, 1 rgb 0 rgb 1] } } }\n");
  expect_near(scene::texture_colour(old, {0.25f, 0.0f, 0.0f}), glm::vec3(0.25f));
}

// Objects one after the other each keep their own pattern (a freed pattern's address is not taken for another's).
TEST(PovTextures, EachObjectItsOwnPattern) {
  ParseResult r = parse_snippet("sphere { 0, 1 pigment { checker rgb 1, rgb 0 } }\n"
                                "sphere { 0, 1 pigment { onion } }\n"
                                "sphere { 0, 1 pigment { leopard } }\n");
  ASSERT_TRUE(r.ok()) << r.diagnostics.format_all();
  const std::size_t n = r.scene.meshes.size();
  EXPECT_EQ(r.scene.textures[r.scene.meshes[n - 3].texture].pattern, scene::Pattern::checker);
  EXPECT_EQ(r.scene.textures[r.scene.meshes[n - 2].texture].pattern, scene::Pattern::onion);
  EXPECT_EQ(r.scene.textures[r.scene.meshes[n - 1].texture].pattern, scene::Pattern::leopard);
}

// A colour map the scene declares is drawn entry by entry; its mean stays the material's.
TEST(PovTextures, DeclaredColourMap) {
  const scene::Material* m = nullptr;
  scene::Texture t = last_texture("#declare M = color_map { [0 rgb 0] [0.5 rgb <1, 0, 0>] [1 rgb 1] }\n"
                                  "box { 0, 1 pigment { gradient x color_map { M } } finish { diffuse 1 } }\n",
                                  &m);
  expect_near(scene::texture_colour(t, {0.25f, 0.0f, 0.0f}), {0.5f, 0.0f, 0.0f});
  expect_near(scene::texture_colour(t, {0.75f, 0.0f, 0.0f}), {1.0f, 0.5f, 0.5f});
  expect_near(m->diffuse, {2.0f / 3.0f, 1.0f / 3.0f, 1.0f / 3.0f});
}

// hexagon: three colours, no two alike side by side; brick: mortar and brick.
TEST(PovTextures, HexagonAndBrick) {
  scene::Texture h = last_texture("box { 0, 1 pigment { hexagon rgb <1, 0, 0>, rgb <0, 1, 0>, rgb <0, 0, 1> } }\n");
  EXPECT_EQ(h.pattern, scene::Pattern::hexagon);
  expect_near(scene::texture_colour(h, {0.0f, 0.0f, 0.0f}), {1.0f, 0.0f, 0.0f});
  const glm::vec3 east = scene::texture_colour(h, {1.732f, 0.0f, 0.0f});
  const glm::vec3 north = scene::texture_colour(h, {0.866f, 0.0f, 1.5f});
  EXPECT_NE(east, glm::vec3(1.0f, 0.0f, 0.0f));
  EXPECT_NE(north, glm::vec3(1.0f, 0.0f, 0.0f));
  EXPECT_NE(east, north);
  scene::Texture b = last_texture("box { 0, 1 pigment { brick rgb 1, rgb <0.5, 0, 0> brick_size <2, 1, 2> "
                                  "mortar 0.2 } }\n");
  expect_near(scene::texture_colour(b, {1.0f, 0.5f, 1.0f}), {0.5f, 0.0f, 0.0f});
  expect_near(scene::texture_colour(b, {0.05f, 0.5f, 1.0f}), glm::vec3(1.0f));
  expect_near(scene::texture_colour(b, {1.0f, 0.98f, 1.0f}), glm::vec3(1.0f));
}

// The noise patterns read their map and turbulence; their values stay within the map's colours and are smooth.
TEST(PovTextures, NoisePatterns) {
  for (const char* name : {"bozo", "spotted", "wood", "marble", "onion", "leopard", "granite", "agate", "ripples",
                           "waves", "crackle"}) {
    scene::Texture t = last_texture(std::string("box { 0, 1 pigment { ") + name +
                                    " color_map { [0 rgb 0] [1 rgb 1] } turbulence 0.3 octaves 4 scale 0.5 } }\n");
    EXPECT_EQ(t.turbulence, glm::vec3(0.3f)) << name;
    EXPECT_EQ(t.octaves, 4) << name;
    float lo = 1.0f, hi = 0.0f;
    for (int i = 0; i < 200; ++i) {
      const glm::vec3 p(0.037f * i, 0.011f * i, 0.023f * i);
      const float v = scene::texture_colour(t, p).x;
      EXPECT_GE(v, 0.0f) << name;
      EXPECT_LE(v, 1.0f) << name;
      lo = std::min(lo, v), hi = std::max(hi, v);
      const float near = scene::texture_colour(t, p + glm::vec3(1e-4f)).x;
      EXPECT_NEAR(v, near, 0.05f) << name << " at " << i;
    }
    EXPECT_GT(hi - lo, 0.1f) << name << " varies";
  }
  EXPECT_FLOAT_EQ(scene::gradient_noise({1.0f, 2.0f, -3.0f}), 0.5f);
}

// radial: the angle round y as a fraction of a turn, 0 at +x, 0.25 at -z, 0.5 at -x, 0.75 at +z (POV-Ray's
// documented layout); frequency and phase repeat and shift the map.
TEST(PovTextures, RadialFrequencyPhase) {
  scene::Texture t = last_texture("box { -1, 1 pigment { radial color_map { [0 rgb 0] [1 rgb 1] } } }\n");
  EXPECT_NEAR(scene::texture_colour(t, {1.0f, 0.3f, -1e-4f}).x, 0.0f, 1e-3f);
  EXPECT_NEAR(scene::texture_colour(t, {0.0f, 0.3f, -1.0f}).x, 0.25f, 1e-5f);
  EXPECT_NEAR(scene::texture_colour(t, {-1.0f, -0.2f, 0.0f}).x, 0.5f, 1e-5f);
  EXPECT_NEAR(scene::texture_colour(t, {0.0f, 0.0f, 1.0f}).x, 0.75f, 1e-5f);
  scene::Texture f = last_texture(
      "box { -1, 1 pigment { radial frequency 2 phase 0.1 color_map { [0 rgb 0] [1 rgb 1] } } }\n");
  EXPECT_FLOAT_EQ(f.frequency, 2.0f);
  EXPECT_NEAR(scene::texture_colour(f, {0.0f, 0.0f, -1.0f}).x, 0.6f, 1e-5f);   // frac(2 * 0.25 + 0.1)
  EXPECT_NEAR(scene::texture_colour(f, {0.0f, 0.0f, 1.0f}).x, 0.6f, 1e-5f);    // frac(2 * 0.75 + 0.1)
}

// crackle: F2 - F1 by default (0 on the cracks, so its darkest values are thin lines), `form` weighs F1, F2, F3,
// and `solid` gives each cell one value, so the value is constant over most small steps.
TEST(PovTextures, CrackleFormAndSolid) {
  scene::Texture cracks = last_texture("box { 0, 1 pigment { crackle color_map { [0 rgb 0] [1 rgb 1] } } }\n");
  scene::Texture near = last_texture(
      "box { 0, 1 pigment { crackle form <1, 0, 0> color_map { [0 rgb 0] [1 rgb 1] } } }\n");
  scene::Texture solid = last_texture("box { 0, 1 pigment { crackle solid color_map { [0 rgb 0] [1 rgb 1] } } }\n");
  EXPECT_EQ(near.form, glm::vec3(1.0f, 0.0f, 0.0f));
  EXPECT_TRUE(solid.solid);
  int same = 0, differ = 0;
  for (int i = 0; i < 400; ++i) {
    const glm::vec3 p(0.013f * i, 0.007f * i, 0.011f * i);
    const float a = scene::texture_colour(solid, p).x, b = scene::texture_colour(solid, p + glm::vec3(0.01f, 0, 0)).x;
    (a == b ? same : differ) += 1;
    // F2 - F1 and F1 differ: the cracks' value is not the distance to the nearest point.
    EXPECT_GE(scene::texture_colour(cracks, p).x, 0.0f);
  }
  EXPECT_GT(same, 350);
  EXPECT_GT(differ, 0);
  float gap = 0.0f;
  for (int i = 0; i < 100; ++i) {
    const glm::vec3 p(0.031f * i, 0.017f * i, 0.023f * i);
    gap = std::max(gap, std::abs(scene::texture_colour(cracks, p).x - scene::texture_colour(near, p).x));
  }
  EXPECT_GT(gap, 0.1f);
}

// Patterned textures: checker of whole textures chooses a texture per cell, with its own finish (reflectance and
// emission); the solution's material is the mean of the two.
TEST(PovTextures, CheckerOfTextures) {
  const scene::Material* m = nullptr;
  scene::Texture t = last_texture(
      "box { -2, 2 texture { checker texture { pigment { rgb <1, 0, 0> } finish { diffuse 0.5 } }\n"
      "  texture { pigment { rgb 1 } finish { diffuse 0.8 emission 0.25 } } scale 0.5 } }\n",
      &m);
  ASSERT_EQ(t.layers.size(), 2u);
  expect_near(m->diffuse, {0.65f, 0.4f, 0.4f});
  expect_near(m->emission, glm::vec3(0.125f));
  expect_near(scene::texture_reflectance(t, {0.25f, 0.25f, 0.25f}), {0.5f, 0.0f, 0.0f});  // pattern (.5, .5, .5)
  expect_near(scene::texture_reflectance(t, {0.75f, 0.25f, 0.25f}), glm::vec3(0.8f));     // pattern (1.5, .5, .5)
  expect_near(scene::texture_emission(t, {0.25f, 0.25f, 0.25f}), glm::vec3(0.0f));
  expect_near(scene::texture_emission(t, {0.75f, 0.25f, 0.25f}), glm::vec3(0.25f));
  EXPECT_TRUE(scene::texture_emits(t));
}

// texture_map: the textures at their places, blended between (here by gradient x); a declared texture, a texture
// body written bare in the entry, and a layer that is itself patterned (a checker pigment) all take part.
TEST(PovTextures, TextureMapBlendsTextures) {
  const scene::Material* m = nullptr;
  scene::Texture t = last_texture(
      "#declare White = texture { pigment { rgb 1 } finish { diffuse 0.5 } }\n"
      "box { 0, 1 texture { gradient x texture_map { [0.2 pigment { rgb <0, 0.9, 0> } finish { diffuse 1 }]\n"
      "  [0.6 White] [1 pigment { checker rgb 0, rgb 1 scale 0.25 } finish { diffuse 1 }] } } }\n",
      &m);
  ASSERT_EQ(t.layers.size(), 3u);
  expect_near(scene::texture_reflectance(t, {0.1f, 0.5f, 0.5f}), {0.0f, 0.9f, 0.0f});
  expect_near(scene::texture_reflectance(t, {0.4f, 0.5f, 0.5f}), {0.25f, 0.7f, 0.25f});  // halfway
  expect_near(scene::texture_reflectance(t, {0.6f, 0.5f, 0.5f}), glm::vec3(0.5f));
  // Between White and the checker: 0.75 of the checker's cell at x = 0.9.
  const glm::vec3 at(0.9f, 0.05f, 0.05f);  // checker cell floor(3.6) + 0 + 0 = 3: odd, white
  expect_near(scene::texture_reflectance(t, at), glm::vec3(0.25f * 0.5f + 0.75f * 0.999f));
  expect_near(m->diffuse, {1.0f / 3.0f, 1.9f / 3.0f, 1.0f / 3.0f});
}

// A patterned texture thrifty does not draw shows its first texture, with one warning (exact text).
TEST(PovTextures, UndrawnTexturePatternShowsItsFirstTexture) {
  ParseResult r = parse_snippet(
      "box { 0, 1 texture { cells texture_map { [0.2 pigment { rgb <0, 1, 0> }] [0.8 pigment { rgb 1 }] } } }\n"
      "box { 0, 1 texture { cells texture_map { [0.2 pigment { rgb <0, 1, 0> }] [0.8 pigment { rgb 1 }] } } }\n");
  ASSERT_TRUE(r.ok()) << r.diagnostics.format_all();
  EXPECT_EQ(r.diagnostics.format_all(),
            "t.scene:3:12: warning: patterned textures ('cells' here) show their first texture: thrifty does not "
            "draw this pattern of whole textures yet (reported once)\n"
            "  box { 0, 1 texture { cells texture_map { [0.2 pigment { rgb <0, 1, 0> }] [0.8 pigment { rgb 1 }] } "
            "} }\n"
            "             ^\n");
  EXPECT_EQ(r.scene.meshes.back().texture, scene::kNoTexture);
  expect_near(r.scene.materials[r.scene.meshes.back().material].diffuse, {0.0f, 0.6f, 0.0f});
}

// A texture_map entry that is not a texture is an error at its place (exact text).
TEST(PovTextures, TextureMapEntryMustBeATexture) {
  EXPECT_EQ(testing::errors_of("box { 0, 1 texture { gradient x texture_map { [0.2 rgb 1] [0.8 pigment { rgb 1 }] } } }\n"),
            "t.scene:1:52: error: expected a texture in a texture_map entry, found a vector\n"
            "  box { 0, 1 texture { gradient x texture_map { [0.2 rgb 1] [0.8 pigment { rgb 1 }] } } }\n"
            "                                                     ^\n");
}

// A pattern not drawn yet shows its mean colour with one warning per pattern kind, exact text.
TEST(PovTextures, UndrawnPatternsWarnOncePerKind) {
  ParseResult r = parse_snippet(
      "box { 0, 1 pigment { cells color_map { [0 rgb 1] [1 rgb 0] } } }\n"
      "box { 0, 1 pigment { cells color_map { [0 rgb 1] [1 rgb 0] } } }\n"
      "box { 0, 1 pigment { wrinkles color_map { [0 rgb <1, 0, 0>] [1 rgb 0] } } finish { diffuse 1 } }\n"
      "box { 0, 1 pigment { checker rgb 1, rgb 0 } }\n");
  ASSERT_TRUE(r.ok()) << r.diagnostics.format_all();
  EXPECT_EQ(r.diagnostics.format_all(),
            "t.scene:3:12: warning: pigment pattern 'cells' is not drawn yet: it shows the mean of the colours it "
            "lists (reported once per pattern)\n"
            "  box { 0, 1 pigment { cells color_map { [0 rgb 1] [1 rgb 0] } } }\n"
            "             ^\n"
            "t.scene:5:12: warning: pigment pattern 'wrinkles' is not drawn yet: it shows the mean of the colours it "
            "lists (reported once per pattern)\n"
            "  box { 0, 1 pigment { wrinkles color_map { [0 rgb <1, 0, 0>] [1 rgb 0] } } finish { diffuse 1 } }\n"
            "             ^\n");
  const std::size_t n = r.scene.meshes.size();
  EXPECT_EQ(r.scene.meshes[n - 2].texture, scene::kNoTexture);
  expect_near(r.scene.materials[r.scene.meshes[n - 2].material].diffuse, {0.5f, 0.0f, 0.0f});
  EXPECT_NE(r.scene.meshes[n - 1].texture, scene::kNoTexture);
}

// The example scene parses without a warning and draws every pattern it names.
TEST(PovTextures, ExampleScene) {
  ParseResult r = parse_file(std::string(THRIFTY_SOURCE_DIR) + "/scenes/povray/patterns.pov");
  ASSERT_TRUE(r.ok()) << r.diagnostics.format_all();
  EXPECT_TRUE(r.diagnostics.items.empty()) << r.diagnostics.format_all();
  std::size_t textured = 0;
  for (const scene::Mesh& m : r.scene.meshes) textured += m.texture != scene::kNoTexture;
  EXPECT_EQ(textured, 8u);
}

}  // namespace
}  // namespace thrifty::lang
