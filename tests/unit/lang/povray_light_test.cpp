// POV-Ray's light_source becomes emitting geometry whose intensity matches POV-Ray's at the camera's look_at point;
// POV-Ray's plane becomes a square well beyond the scene.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include "lang_test_util.h"

namespace thrifty::lang {
namespace {

using testing::errors_of;
using testing::parse_snippet;

const std::string kCamera = "camera { location <0, 0, -10> look_at <0, 0, 0> }\n";

ParseResult parse(const std::string& text) { return parse_string(kCamera + text, "t.scene"); }

glm::vec3 centre_of(const scene::Mesh& m) {
  glm::vec3 sum(0.0f);
  for (const glm::vec3& p : m.positions) sum += p;
  return sum / float(m.positions.size());
}

// A point light is a sphere of radius d0 / 100 (d0: its distance to look_at) of radiance C d0^2 / r^2 = 10^4 C, so
// its intensity pi r^2 L is pi C d0^2: the irradiance pi C at look_at that POV-Ray's pixel value C asks for.
TEST(PovLights, PointLightMatchesAtLookAt) {
  ParseResult r = parse("light_source { <0, 5, 0> color rgb <1, 0.5, 0.25> }\n");
  ASSERT_TRUE(r.ok()) << r.diagnostics.format_all();
  ASSERT_EQ(r.scene.meshes.size(), 1u);
  const scene::Mesh& m = r.scene.meshes[0];
  const glm::vec3 c = centre_of(m);
  EXPECT_NEAR(glm::length(c - glm::vec3(0, 5, 0)), 0.0f, 1e-4f);
  float radius = 0;
  for (const glm::vec3& p : m.positions) radius = std::max(radius, glm::length(p - c));
  EXPECT_NEAR(radius, 0.05f, 1e-4f);
  const glm::vec3 e = r.scene.materials[m.material].emission;
  EXPECT_NEAR(e.x, 1e4f, 1.0f);
  EXPECT_NEAR(e.y, 5e3f, 1.0f);
  EXPECT_NEAR(e.z, 2.5e3f, 1.0f);
  EXPECT_EQ(r.scene.materials[m.material].diffuse, glm::vec3(0.0f));
}

// fade_distance / fade_power scale the intensity by POV-Ray's 2 / (1 + (d0 / fade_distance)^fade_power); the
// light's transforms move it.
TEST(PovLights, FadeAndTransform) {
  ParseResult r = parse("light_source { <0, 1, 0>, rgb 1 fade_distance 5 fade_power 2 translate <0, 9, 0> }\n");
  ASSERT_TRUE(r.ok()) << r.diagnostics.format_all();
  const scene::Mesh& m = r.scene.meshes[0];
  EXPECT_NEAR(centre_of(m).y, 10.0f, 1e-3f);
  EXPECT_NEAR(r.scene.materials[m.material].emission.x, 1e4f * 2.0f / (1.0f + 4.0f), 1.0f);
}

// An area light is a rectangle of its axes shining both ways (two back-to-back quads), L = pi C d0^2 / A.
TEST(PovLights, AreaLight) {
  ParseResult r = parse("light_source { <0, 10, 0> rgb 1 area_light <2, 0, 0>, <0, 0, 1>, 4, 4 adaptive 1 jitter }\n");
  ASSERT_TRUE(r.ok()) << r.diagnostics.format_all();
  const scene::Mesh& m = r.scene.meshes[0];
  EXPECT_EQ(m.triangle_count(), 4u);
  EXPECT_NEAR(r.scene.materials[m.material].emission.x, std::numbers::pi * 100.0 / 2.0, 1e-3);
}

// A spotlight is a disc facing point_at, with one warning about its cone.
TEST(PovLights, Spotlight) {
  ParseResult r = parse("light_source { <0, 10, 0> rgb 1 spotlight point_at <0, 0, 0> radius 15 falloff 20 }\n");
  ASSERT_TRUE(r.ok()) << r.diagnostics.format_all();
  const scene::Mesh& m = r.scene.meshes[0];
  const glm::vec3 a = m.positions[m.indices[0]], b = m.positions[m.indices[1]], c = m.positions[m.indices[2]];
  EXPECT_LT(glm::normalize(glm::cross(b - a, c - a)).y, -0.99f);
  ASSERT_EQ(r.diagnostics.items.size(), 1u);
  EXPECT_EQ(r.diagnostics.items[0].message,
            "a spotlight is an emitting disc facing point_at: its cone (radius, falloff, tightness) becomes the "
            "disc's cosine falloff (reported once)");
}

// photons { } in a light is ignored with the one warning every photons block gives.
TEST(PovLights, PhotonsBlockIsIgnored) {
  ParseResult r = parse("light_source { <0, 10, 0> rgb 1 photons { reflection on } }\n");
  ASSERT_TRUE(r.ok()) << r.diagnostics.format_all();
  ASSERT_EQ(r.diagnostics.items.size(), 1u);
  EXPECT_EQ(r.diagnostics.items[0].message,
            "'photons' is ignored: thrifty shows diffuse reflection and emission only (reported once)");
}

// A light inside a union moves with the union's transforms, and a declared light placed with object { L ... }
// with the object's, as in POV-Ray: the emitters sit where the transformed light positions are.
TEST(PovLights, LightsInUnionsAndObjectsMoveWithThem) {
  ParseResult r = parse(
      "union { light_source { <1, 0, 0> rgb 1 } sphere { 0, 1 } translate <0, 5, 0> }\n"
      "#declare L = light_source { <0, 0, 1> rgb 1 }\n"
      "object { L rotate <0, 90, 0> translate <0, 3, 0> }\n");
  ASSERT_TRUE(r.ok()) << r.diagnostics.format_all();
  std::vector<glm::vec3> lights;
  for (const scene::Mesh& m : r.scene.meshes)
    if (r.scene.materials[m.material].emission.x > 0.0f) lights.push_back(centre_of(m));
  ASSERT_EQ(lights.size(), 2u);
  EXPECT_NEAR(glm::length(lights[0] - glm::vec3(1, 5, 0)), 0.0f, 1e-4f);
  EXPECT_NEAR(glm::length(lights[1] - glm::vec3(1, 3, 0)), 0.0f, 1e-4f);  // POV-Ray's rotate: +z to +x about y
}

// object { } of a declared camera is still refused, with the kind it found.
TEST(PovLights, ObjectOfADeclaredCameraIsAnError) {
  EXPECT_EQ(errors_of(kCamera + "#declare C = camera { location 0 }\nobject { C }\n"),
            R"txt(t.scene:3:10: error: expected a declared object in 'object { ... }', found a declared camera
  object { C }
           ^
)txt");
}

// A light keyword thrifty does not know: one exact diagnostic.
TEST(PovLights, UnknownKeyword) {
  EXPECT_EQ(errors_of(kCamera + "light_source { <0, 10, 0> rgb 1 glow 2 }\n"),
            R"txt(t.scene:2:33: error: unknown light_source keyword 'glow'
  light_source { <0, 10, 0> rgb 1 glow 2 }
                                  ^
)txt");
}

// A plane is a square facing along its normal, through normalize(n) * d, centred under the scene and 20 scene
// radii across each way; its appearance and transforms apply. It reflects on both sides, as POV-Ray's surfaces do.
TEST(PovPlanes, SquareWellBeyondTheScene) {
  ParseResult r = parse("light_source { <0, 5, 0> rgb 1 }\nbox { <-1, 0, -1> <1, 2, 1> }\n"
                        "plane { <0, 2, 0>, -1 pigment { rgb 0.5 } translate <0, 0.5, 0> }\n");
  ASSERT_TRUE(r.ok()) << r.diagnostics.format_all();
  const scene::Mesh& plane = r.scene.meshes[1];
  ASSERT_EQ(plane.triangle_count(), 2u);
  for (const glm::vec3& p : plane.positions) EXPECT_NEAR(p.y, -0.5f, 1e-4f);
  const glm::vec3 a = plane.positions[plane.indices[0]], b = plane.positions[plane.indices[1]],
                  c = plane.positions[plane.indices[2]];
  EXPECT_GT(glm::normalize(glm::cross(b - a, c - a)).y, 0.99f);
  float extent = 0;
  for (const glm::vec3& p : plane.positions) extent = std::max(extent, std::abs(p.x));
  EXPECT_GT(extent, 100.0f);  // the box, camera and light span about 11 units
  EXPECT_NEAR(r.scene.materials[plane.material].diffuse.x, 0.3f, 1e-6f);
  EXPECT_TRUE(plane.double_sided);
}

}  // namespace
}  // namespace thrifty::lang

namespace thrifty::lang {
namespace {

using testing::parse_snippet;

// A sky_sphere is a dome facing in, of radiance = its pigment colour, beyond the scene (and its planes).
TEST(PovScenes, SkySphereIsAnEmittingDome) {
  ParseResult r = parse_snippet("plane { y, -1 }\nsky_sphere { pigment { rgb <0.3, 0.5, 0.9> } }\n");
  ASSERT_TRUE(r.ok()) << r.diagnostics.format_all();
  const scene::Mesh& dome = r.scene.meshes.back();
  EXPECT_EQ(r.scene.materials[dome.material].emission, glm::vec3(0.3f, 0.5f, 0.9f));
  const glm::vec3 a = dome.positions[dome.indices[0]], b = dome.positions[dome.indices[1]],
                  c = dome.positions[dome.indices[2]];
  glm::vec3 centre(0.0f);
  for (const glm::vec3& p : dome.positions) centre += p / float(dome.positions.size());
  EXPECT_LT(glm::dot(glm::cross(b - a, c - a), a - centre), 0.0f);  // faces in
  float plane_extent = 0, dome_radius = glm::length(a - centre);
  for (const glm::vec3& p : r.scene.meshes[1].positions)
    plane_extent = std::max(plane_extent, glm::length(p - centre));
  EXPECT_GT(dome_radius, plane_extent);
}

// no_shadow marks the meshes it is written on (a union's children, a CSG result's parts) as casting no shadow,
// silently; `no_shadow off` and objects without it cast shadows.
TEST(PovScenes, NoShadowMarksItsMeshes) {
  ParseResult r = parse_snippet(
      "box { 0, 1 no_shadow }\n"
      "sphere { 0, 1 no_shadow off }\n"
      "union { box { 0, 1 } box { 2, 3 } no_shadow }\n"
      "difference { box { 0, 2 } box { 1, 3 } no_shadow }\n"
      "box { 5, 6 }\n",
      ParseOptions{});
  ASSERT_TRUE(r.ok()) << r.diagnostics.format_all();
  EXPECT_EQ(r.diagnostics.format_all(), "");
  const std::vector<scene::Mesh>& m = r.scene.meshes;
  ASSERT_GE(m.size(), 7u);  // the snippet's light, box, sphere, the union's two, the difference's parts, box
  EXPECT_TRUE(m[0].casts_shadow);
  EXPECT_FALSE(m[1].casts_shadow);
  EXPECT_TRUE(m[2].casts_shadow);
  for (std::size_t i = 3; i + 1 < m.size(); ++i) EXPECT_FALSE(m[i].casts_shadow) << i;
  EXPECT_TRUE(m.back().casts_shadow);
}

// The example POV-Ray scene parses with no error or warning: camera, a light_source and an emitting panel.
TEST(PovScenes, ExampleRoomParsesCleanly) {
  ParseResult r = parse_file(std::string(THRIFTY_SOURCE_DIR) + "/scenes/povray/room.pov");
  EXPECT_EQ(r.diagnostics.format_all(), "");
  EXPECT_TRUE(r.scene.camera);
  EXPECT_EQ(r.scene.emitters().size(), 2u);
}

// #include "colors.inc" finds thrifty's own standard include without -I.
TEST(PovScenes, StandardIncludesNeedNoFolder) {
  ParseResult r = parse_snippet("#include \"colors.inc\"\n#include \"finish.inc\"\n#include \"rad_def.inc\"\n"
                                "#debug Firebrick\nbox { 0, 1 pigment { Gray50 } finish { Dull } }\n");
  ASSERT_TRUE(r.ok()) << r.diagnostics.format_all();
  EXPECT_EQ(r.diagnostics.items.at(0).message, "<0.556863, 0.137255, 0.137255>");
  EXPECT_NEAR(r.scene.materials[r.scene.meshes.back().material].diffuse.x, 0.3f, 1e-6f);
}

}  // namespace
}  // namespace thrifty::lang
