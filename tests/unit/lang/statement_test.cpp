#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>

#include "lang_test_util.h"

namespace thrifty::lang {
namespace {

using testing::kCameraAndLight;
using testing::parse_snippet;

// The last mesh of a parse that must succeed.
const scene::Mesh& last_mesh(const ParseResult& r) { return r.scene.meshes.back(); }

// The camera keeps its vectors; fov is vertical; angle is horizontal and converted with the image aspect.
TEST(Statements, Camera) {
  ParseResult r = parse_string("camera { location <1, 2, -3> look_at <1, 2, 0> up <0, 1, 0> fov 30 }",
                               "t.scene");
  ASSERT_TRUE(r.scene.camera);
  EXPECT_EQ(r.scene.camera->location, glm::vec3(1, 2, -3));
  EXPECT_EQ(r.scene.camera->look_at, glm::vec3(1, 2, 0));
  EXPECT_DOUBLE_EQ(r.scene.camera->fov, 30);
  EXPECT_EQ(r.scene.camera->where.position.line, 1u);
  ParseResult a = parse_string("camera { location -5*z look_at 0 angle 90 }\n"
                               "settings { image { width 400 height 300 } }",
                               "t.scene");
  ASSERT_TRUE(a.scene.camera);
  EXPECT_NEAR(a.scene.camera->fov, 2 * std::atan(0.75) * 180 / M_PI, 1e-9);
  ParseResult d = parse_string("camera { location -5*z look_at 0 }", "t.scene");
  EXPECT_DOUBLE_EQ(d.scene.camera->fov, 45);
}

// Named cameras: kept in file order beside the unnamed default, each with its own angle; without an unnamed
// camera the first named one is the default.
TEST(Statements, NamedCameras) {
  ParseResult r = parse_string("camera \"side\" { location 5*x look_at 0 angle 90 }\n"
                               "camera { location -5*z look_at 0 angle 60 }\n"
                               "#declare Top = \"top\";\n"
                               "camera Top { location 5*y look_at 0 up z fov 20 }\n"
                               "settings { image { width 400 height 300 } }",
                               "t.scene");
  ASSERT_TRUE(r.scene.camera);
  EXPECT_EQ(r.scene.camera->name, "");
  EXPECT_EQ(r.scene.camera->location, glm::vec3(0, 0, -5));
  EXPECT_NEAR(r.scene.camera->fov, 2 * std::atan(0.75 * std::tan(M_PI / 6)) * 180 / M_PI, 1e-9);
  ASSERT_EQ(r.scene.named_cameras.size(), 2u);
  EXPECT_EQ(r.scene.named_cameras[0].name, "side");
  EXPECT_NEAR(r.scene.named_cameras[0].fov, 2 * std::atan(0.75) * 180 / M_PI, 1e-9);
  EXPECT_EQ(r.scene.named_cameras[1].name, "top");
  EXPECT_DOUBLE_EQ(r.scene.named_cameras[1].fov, 20);
  ASSERT_TRUE(r.scene.find_camera("top"));
  EXPECT_EQ(r.scene.find_camera("top")->location, glm::vec3(0, 5, 0));
  EXPECT_FALSE(r.scene.find_camera("front"));
  ParseResult named_only = parse_string("camera \"a\" { location -5*z look_at 0 }\n"
                                        "camera \"b\" { location 5*x look_at 0 }",
                                        "t.scene");
  ASSERT_TRUE(named_only.scene.camera);
  EXPECT_EQ(named_only.scene.camera->name, "a");
}

// Materials: inline, declared by name in both forms, and the default grey for objects with none.
TEST(Statements, Materials) {
  ParseResult r = parse_snippet(
      "#declare Red = material { diffuse rgb <0.6, 0.1, 0.1> }\n"
      "box { 0, 1 material Red }\nbox { 0, 1 material { Red emission rgb <1, 2, 3> } }\nbox { 0, 1 }\n");
  ASSERT_TRUE(r.ok()) << r.diagnostics.format_all();
  ASSERT_EQ(r.scene.meshes.size(), 4u);
  const scene::Material& red = r.scene.materials[r.scene.meshes[1].material];
  EXPECT_EQ(red.name, "Red");
  EXPECT_EQ(red.diffuse, glm::vec3(0.6f, 0.1f, 0.1f));
  const scene::Material& glowing = r.scene.materials[r.scene.meshes[2].material];
  EXPECT_EQ(glowing.diffuse, red.diffuse);
  EXPECT_EQ(glowing.emission, glm::vec3(1, 2, 3));
  const scene::Material& grey = r.scene.materials[r.scene.meshes[3].material];
  EXPECT_EQ(grey.diffuse, glm::vec3(0.5f));
  EXPECT_FALSE(grey.emits());
}

// Each shape becomes one mesh with the documented default tessellation.
TEST(Statements, ShapesTessellate) {
  auto count = [](const std::string& object) {
    ParseResult r = parse_snippet(object);
    EXPECT_TRUE(r.ok()) << r.diagnostics.format_all();
    return r.ok() ? last_mesh(r).triangle_count() : 0;
  };
  EXPECT_EQ(count("triangle { <0,0,0>, <1,0,0>, <0,1,0> }"), 1u);
  EXPECT_EQ(count("polygon { <0,0,0>, <1,0,0>, <1,1,0>, <0,1,0> }"), 2u);
  EXPECT_EQ(count("polygon { 5, <0,0,0>, <1,0,0>, <1,1,0>, <0,1,0>, <0,0,0> }"), 2u);
  EXPECT_EQ(count("box { <0,0,0>, <1,1,1> }"), 12u);
  EXPECT_EQ(count("sphere { <0,0,0>, 1 }"), 1280u);
  EXPECT_EQ(count("sphere { <0,0,0>, 1 subdivisions 0 }"), 20u);
  EXPECT_EQ(count("cylinder { <0,0,0>, <0,1,0>, 1 open }"), 64u);
  EXPECT_EQ(count("cylinder { <0,0,0>, <0,1,0>, 1 segments 8 open }"), 16u);
  EXPECT_EQ(count("cone { <0,0,0>, 1, <0,1,0>, 0.5 segments 8 open }"), 16u);
  EXPECT_EQ(count("disc { <0,0,0>, y, 1 segments 8 }"), 8u);
  EXPECT_EQ(count("mesh { vertex_vectors { 4, <0,0,0>, <1,0,0>, <1,1,0>, <0,1,0> }\n"
                  "       face_indices { 2, <0,1,2>, <0,2,3> } }"),
            2u);
}

// Modifiers act in written order: translate then scale differs from scale then translate.
TEST(Statements, ModifiersInOrder) {
  ParseResult a = parse_snippet("triangle { <0,0,0>, <1,0,0>, <0,1,0> translate x scale 2 }");
  ParseResult b = parse_snippet("triangle { <0,0,0>, <1,0,0>, <0,1,0> scale 2 translate x }");
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(last_mesh(a).positions[0], glm::vec3(2, 0, 0));
  EXPECT_EQ(last_mesh(b).positions[0], glm::vec3(1, 0, 0));
  ParseResult r = parse_snippet("triangle { <1,0,0>, <1,1,0>, <1,0,1> rotate <0, 0, 90> }");
  ASSERT_TRUE(r.ok());
  EXPECT_NEAR(glm::distance(last_mesh(r).positions[0], glm::vec3(0, 1, 0)), 0, 1e-6);
}

// A mirror keeps fronts facing the same world side: the winding flips with the positions.
TEST(Statements, MirrorKeepsFronts) {
  ParseResult r = parse_snippet("triangle { <1,0,0>, <2,0,0>, <1,1,0> scale <-1, 1, 1> }");
  ASSERT_TRUE(r.ok());
  const scene::Mesh& m = last_mesh(r);
  glm::vec3 a = m.positions[m.indices[0]], b = m.positions[m.indices[1]], c = m.positions[m.indices[2]];
  EXPECT_GT(glm::cross(b - a, c - a).z, 0);  // the original faced +z
}

// A union's transforms apply to all children; its material only to children without one; names and sides too.
TEST(Statements, Unions) {
  ParseResult r = parse_snippet(
      "union { box { 0, 1 material { diffuse 0.1 } } sphere { 0, 1 name \"ball\" }\n"
      "        translate <10, 0, 0> material { diffuse 0.9 } double_sided name \"group\" }");
  ASSERT_TRUE(r.ok()) << r.diagnostics.format_all();
  ASSERT_EQ(r.scene.meshes.size(), 3u);
  const scene::Mesh& box = r.scene.meshes[1];
  const scene::Mesh& ball = r.scene.meshes[2];
  EXPECT_FLOAT_EQ(r.scene.materials[box.material].diffuse.x, 0.1f);
  EXPECT_FLOAT_EQ(r.scene.materials[ball.material].diffuse.x, 0.9f);
  EXPECT_TRUE(box.double_sided && ball.double_sided);
  EXPECT_EQ(box.name, "group");
  EXPECT_EQ(ball.name, "ball");
  for (const glm::vec3& p : box.positions) EXPECT_GE(p.x, 10.0f);
  EXPECT_EQ(box.where.position.line, 3u);
}

// Declared objects are placed by name or through object { } with more modifiers.
TEST(Statements, DeclaredObjects) {
  ParseResult r = parse_snippet("#declare T = triangle { <0,0,0>, <1,0,0>, <0,1,0> }\nT\n"
                                "object { T translate y }\n#declare U = union { T object { T } };\nU\n");
  ASSERT_TRUE(r.ok()) << r.diagnostics.format_all();
  ASSERT_EQ(r.scene.meshes.size(), 5u);
  EXPECT_EQ(r.scene.meshes[2].positions[0], glm::vec3(0, 1, 0));
}

// Settings reach the scene; variants keep their assignments, checked when parsed.
TEST(Statements, SettingsAndVariants) {
  ParseResult r = parse_snippet(
      "settings {\n image { width 256 height 192 output \"o.exr\" exposure 2 }\n"
      " radiosity { error 1e-2 min_area 1e-3 shadow_rays 4 iterations 3 clustering off }\n"
      " gather { method brute samples 50 jnd 2 oracle link antialias 2 path_samples 8 path_depth 3 }\n"
      " threads 1 seed 7 reference \"exact\"\n}\n"
      "variant \"fast\" { gather { jnd 3 samples 100 method radiosity } }\n"
      "variant \"exact\" { gather { method path } }\n");
  ASSERT_TRUE(r.ok()) << r.diagnostics.format_all();
  const scene::Settings& s = r.scene.settings;
  EXPECT_EQ(s.image.width, 256);
  EXPECT_EQ(s.image.height, 192);
  EXPECT_EQ(s.image.output, "o.exr");
  EXPECT_EQ(s.radiosity.shadow_rays, 4);
  EXPECT_FALSE(s.radiosity.clustering);
  EXPECT_EQ(s.gather.method, scene::GatherMethod::brute);
  EXPECT_EQ(s.gather.oracle, scene::Oracle::link);
  EXPECT_EQ(s.seed, 7u);
  EXPECT_EQ(s.reference, "exact");
  ASSERT_EQ(r.scene.variants.size(), 2u);
  const scene::Variant& fast = r.scene.variants[0];
  EXPECT_EQ(fast.name, "fast");
  ASSERT_EQ(fast.assignments.size(), 3u);
  EXPECT_EQ(fast.assignments[0].key, "gather.jnd");
  EXPECT_EQ(fast.assignments[2].value, scene::SettingValue(std::string("radiosity")));
  EXPECT_EQ(fast.assignments[0].where.position.line, 9u);  // two lines of camera and light come first
  EXPECT_EQ(scene::resolve(s, fast).gather.samples, 100);
}

}  // namespace
}  // namespace thrifty::lang
