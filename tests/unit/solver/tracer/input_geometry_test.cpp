// Flattening: triangles keep material, exitance pi*L_e and normals; degenerate ones are dropped with a warning.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "solver/input_geometry.h"

namespace thrifty::solver {
namespace {

TEST(InputGeometry, FlattensWithExitanceAndDropsDegenerates) {
  scene::Scene s;
  s.materials.push_back({"lamp", glm::vec3(0.5f), glm::vec3(2.0f, 1.0f, 0.0f), {}});
  scene::Mesh m;
  m.name = "quad";
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {2, 2, 2}, {std::numeric_limits<float>::quiet_NaN(), 0, 0}};
  m.indices = {0, 1, 2, 0, 0, 3, 0, 1, 4};
  s.meshes.push_back(m);
  scene::Diagnostics diagnostics;
  InputGeometry g = build_input_geometry(s, diagnostics);
  ASSERT_EQ(g.triangles.size(), 1u);
  EXPECT_NEAR(g.triangles[0].area, 0.5f, 1e-6f);
  EXPECT_EQ(g.triangles[0].normal, glm::vec3(0, 0, 1));
  EXPECT_NEAR(g.triangles[0].Be.x, 2.0f * M_PI, 1e-5f);
  ASSERT_EQ(diagnostics.items.size(), 1u);
  EXPECT_EQ(diagnostics.items[0].severity, scene::Severity::warning);
  EXPECT_EQ(diagnostics.items[0].message, "object 'quad' has 2 degenerate or non-finite triangle(s); they are ignored");
  EXPECT_EQ(g.tracer.triangle_count(), 1u);
}

}  // namespace
}  // namespace thrifty::solver
