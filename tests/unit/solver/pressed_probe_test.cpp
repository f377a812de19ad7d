// Which probes of a leaf are pressed against another surface (docs/solver.md S6, "Leaves across a contact" and
// "The closure for the final gather"): a point inside a closed object is pressed, one a small gap from another
// face is not, and coincident faces at the far end of the object must not fool the test.
#include <gtest/gtest.h>

#include <string>

#include "lang/parse.h"
#include "solver/seen_parts.h"
#include "test_scenes.h"

namespace thrifty::solver {
namespace {

using namespace testing;

// Two side panels 0.9 apart (x in [-0.47, -0.45] and [0.45, 0.47]) and a board flush between them (x in
// [-0.45, 0.45], y in [1.0, 1.02]): both ends of the board meet a panel's inner face.
InputGeometry shelf() {
  scene::Scene s;
  scene::Mesh& m = add_mesh(s, add_material(s, glm::vec3(0.5f)));
  add_box(m, glm::vec3(-0.47f, 0.0f, -0.2f), glm::vec3(-0.45f, 2.0f, 0.2f), false);
  add_box(m, glm::vec3(0.45f, 0.0f, -0.2f), glm::vec3(0.47f, 2.0f, 0.2f), false);
  add_box(m, glm::vec3(-0.45f, 1.0f, -0.2f), glm::vec3(0.45f, 1.02f, 0.2f), false);
  return geometry_of(s);
}

TEST(PressedProbe, APanelFaceUnderABoardFlushBetweenTwoPanelsIsPressed) {
  // The left panel's inner face (normal +x) where the board's end meets it. One ray along +x runs the board's
  // length inside it and ends where the board's far end (a back) and the right panel's inner face (a front)
  // coincide. With faces meeting exactly, as here, one ray happened to get it right; the next test has the same
  // contact where it did not. Every probe of a 9 x 9 grid over the strip, from both panels.
  const InputGeometry g = shelf();
  int open = 0;
  for (int i = 0; i < 9; ++i)
    for (int k = 0; k < 9; ++k) {
      const float y = 1.001f + 0.00225f * static_cast<float>(i), z = -0.19f + 0.0475f * static_cast<float>(k);
      open += pressed(g, glm::vec3(-0.45f, y, z), glm::vec3(1.0f, 0.0f, 0.0f)) ? 0 : 1;
      open += pressed(g, glm::vec3(0.45f, y, z), glm::vec3(-1.0f, 0.0f, 0.0f)) ? 0 : 1;
    }
  EXPECT_EQ(open, 0);
}

TEST(PressedProbe, TheBookcaseFurnacesPanelStripsAtTheBoardsArePressed) {
  // The same contact as it stands in tests/unit/gather/data/furnace-bookcase.scene (a bookcase turned and moved,
  // so the faces meet to float rounding): the first bookcase's side panel face at z = 0.08 (normal -z) where the
  // board at y in [1.20, 1.22] meets it. One ray along the normal took every such probe as open (found through
  // the closure's rays, which started inside the board and met its backs).
  lang::ParseResult parsed =
      lang::parse_file(std::string(THRIFTY_SOURCE_DIR) + "/tests/unit/gather/data/furnace-bookcase.scene");
  ASSERT_TRUE(parsed.ok()) << parsed.diagnostics.format_all();
  scene::Diagnostics diagnostics;
  const InputGeometry g = build_input_geometry(parsed.scene, diagnostics);
  int open = 0, tested = 0;
  for (int i = 0; i < 5; ++i)
    for (int k = 0; k < 9; ++k, ++tested) {
      const float y = 1.203f + 0.0035f * static_cast<float>(i), x = -1.95f + 0.03f * static_cast<float>(k);
      open += pressed(g, glm::vec3(x, y, 0.08f), glm::vec3(0.0f, 0.0f, -1.0f)) ? 0 : 1;
    }
  EXPECT_EQ(open, 0) << "of " << tested;
}

TEST(PressedProbe, APanelFaceAboveTheBoardIsOpen) {
  // 5 cm above the board the panel faces the other panel across the room between them: open.
  const InputGeometry g = shelf();
  EXPECT_FALSE(pressed(g, glm::vec3(-0.45f, 1.07f, 0.0f), glm::vec3(1.0f, 0.0f, 0.0f)));
  EXPECT_FALSE(pressed(g, glm::vec3(-0.45f, 0.5f, 0.0f), glm::vec3(1.0f, 0.0f, 0.0f)));
}

TEST(PressedProbe, AFaceASmallGapFromAnotherIsOpen) {
  // A face 2 mm from another's front (two books on a shelf) has links across the gap: not pressed.
  scene::Scene s;
  scene::Mesh& m = add_mesh(s, add_material(s, glm::vec3(0.5f)));
  add_box(m, glm::vec3(0.0f, 0.0f, 0.0f), glm::vec3(0.03f, 0.25f, 0.2f), false);
  add_box(m, glm::vec3(0.032f, 0.0f, 0.0f), glm::vec3(0.06f, 0.25f, 0.2f), false);
  const InputGeometry g = geometry_of(s);
  EXPECT_FALSE(pressed(g, glm::vec3(0.03f, 0.1f, 0.1f), glm::vec3(1.0f, 0.0f, 0.0f)));
  EXPECT_FALSE(pressed(g, glm::vec3(0.032f, 0.1f, 0.1f), glm::vec3(-1.0f, 0.0f, 0.0f)));
}

TEST(PressedProbe, AnOverhangingStripOfAPressedFaceIsFoundAndMeasured) {
  // A book (x in [0.1, 0.13]) stands on a plinth whose front is z = 0 and overhangs it by 5 mm (z from -0.005).
  // Its bottom is pressed but for that strip, narrower than any cell of both probe grids: the edge tier finds it
  // (docs/solver.md S6). Before it, the leaf had no open probe, kept B = Be, and the plinth's face below, which
  // sees the strip with 29% of its view in tests/unit/gather/data/furnace-bookcase.scene, was priced 11% dark.
  scene::Scene s;
  scene::Mesh& m = add_mesh(s, add_material(s, glm::vec3(0.5f)));
  add_box(m, glm::vec3(0.0f, 0.0f, 0.0f), glm::vec3(1.0f, 0.08f, 0.3f), false);
  add_box(m, glm::vec3(0.1f, 0.08f, -0.005f), glm::vec3(0.13f, 0.33f, 0.285f), false);
  const InputGeometry g = geometry_of(s);
  Node leaf;
  leaf.kind = NodeKind::surface;
  leaf.corner[0] = glm::vec3(0.1f, 0.08f, -0.005f);
  leaf.corner[1] = glm::vec3(0.13f, 0.08f, -0.005f);
  leaf.corner[2] = glm::vec3(0.13f, 0.08f, 0.285f);
  leaf.normal = glm::vec3(0.0f, -1.0f, 0.0f);
  leaf.area = 0.5f * 0.03f * 0.29f;
  const OpenProbes probes = open_probes(g, leaf);
  ASSERT_FALSE(probes.points.empty());
  for (const glm::vec3& p : probes.points) EXPECT_LT(p.z, 0.0f);  // every origin in the strip
  // The strip's exact share of the triangle: the part with z < 0, (1 - (0.285 / 0.29)^2) of it.
  const float exact = 1.0f - (0.285f / 0.29f) * (0.285f / 0.29f);
  EXPECT_NEAR(probes.share, exact, 0.25f * exact);
  // Without the overhang, nothing is open.
  scene::Scene flush;
  scene::Mesh& f = add_mesh(flush, add_material(flush, glm::vec3(0.5f)));
  add_box(f, glm::vec3(0.0f, 0.0f, -0.01f), glm::vec3(1.0f, 0.08f, 0.3f), false);
  add_box(f, glm::vec3(0.1f, 0.08f, -0.005f), glm::vec3(0.13f, 0.33f, 0.285f), false);
  EXPECT_EQ(open_probes(geometry_of(flush), leaf).share, 0.0f);
}

}  // namespace
}  // namespace thrifty::solver
