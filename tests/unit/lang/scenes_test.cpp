#include <gtest/gtest.h>

#include <filesystem>

#include <glm/geometric.hpp>

#include "lang/parse.h"

namespace thrifty::lang {
namespace {

namespace fs = std::filesystem;

// Every scene in scenes/ parses with no error and no warning, and has a camera and an emitter.
TEST(Scenes, EverySceneParsesCleanly) {
  int count = 0;
  for (const auto& entry : fs::recursive_directory_iterator(fs::path(THRIFTY_SOURCE_DIR) / "scenes")) {
    if (entry.path().extension() != ".scene") continue;
    ParseResult r = parse_file(entry.path().string());
    std::string errors;
    for (const auto& d : r.diagnostics.items)
      if (d.severity != scene::Severity::note) errors += scene::format(d);
    EXPECT_EQ(errors, "") << entry.path();
    EXPECT_TRUE(r.scene.camera) << entry.path();
    EXPECT_FALSE(r.scene.emitters().empty()) << entry.path();
    ++count;
  }
  EXPECT_GE(count, 7);
}

glm::vec3 face_normal(const scene::Mesh& m, std::size_t t) {
  glm::vec3 a = m.positions[m.indices[3 * t]], b = m.positions[m.indices[3 * t + 1]],
            c = m.positions[m.indices[3 * t + 2]];
  return glm::normalize(glm::cross(b - a, c - a));
}

const scene::Mesh& named(const scene::Scene& s, const std::string& name) {
  for (const scene::Mesh& m : s.meshes)
    if (m.name == name) return m;
  ADD_FAILURE() << "no mesh " << name;
  return s.meshes.front();
}

// The Cornell box after its mirror: red wall on the left (small x), every room face facing into the room, the
// light facing down, and every block face facing away from its block.
TEST(Scenes, CornellBoxFacesTheRightWay) {
  ParseResult r = parse_file(std::string(THRIFTY_SOURCE_DIR) + "/scenes/cornell-box.scene");
  ASSERT_TRUE(r.ok()) << r.diagnostics.format_all();
  const scene::Scene& s = r.scene;
  EXPECT_EQ(s.settings.image.width, 256);
  EXPECT_DOUBLE_EQ(s.camera->fov, 39.3);
  for (const glm::vec3& p : named(s, "left wall").positions) EXPECT_LT(p.x, 10.0f);
  for (const glm::vec3& p : named(s, "right wall").positions) EXPECT_GT(p.x, 550.0f);
  const glm::vec3 room_centre(278, 274, 280);
  for (const char* name : {"light", "floor", "ceiling", "back wall", "left wall", "right wall"}) {
    const scene::Mesh& m = named(s, name);
    for (std::size_t t = 0; t < m.triangle_count(); ++t)
      EXPECT_GT(glm::dot(face_normal(m, t), room_centre - m.positions[m.indices[3 * t]]), 0) << name;
  }
  EXPECT_NEAR(face_normal(named(s, "light"), 0).y, -1.0f, 1e-6);
  for (const char* name : {"short block", "tall block"}) {
    std::vector<const scene::Mesh*> faces;
    glm::vec3 centre(0);
    float n = 0;
    for (const scene::Mesh& m : s.meshes)
      if (m.name == name) {
        faces.push_back(&m);
        for (const glm::vec3& p : m.positions) centre += p, n += 1;
      }
    centre /= n;
    EXPECT_EQ(faces.size(), 5u) << name;  // each polygon of a union is its own mesh
    for (const scene::Mesh* m : faces)
      for (std::size_t t = 0; t < m->triangle_count(); ++t)
        EXPECT_LT(glm::dot(face_normal(*m, t), centre - m->positions[m->indices[3 * t]]), 0) << name;
  }
  EXPECT_EQ(s.emitters().size(), 1u);
  EXPECT_EQ(s.materials[named(s, "light").material].emission, glm::vec3(17, 12, 4));
}

}  // namespace
}  // namespace thrifty::lang
