// Farm tiles through the built binary (issue 12): `render --tile I/N` for N = 1, 3, 7, merged by `thrifty merge`,
// equals the whole image bit for bit for every method; merge refuses parts of another scene, other settings or
// another split, a damaged part, and names the missing tiles; a bad --tile is refused. Exit 2, nothing written.
#include <gtest/gtest.h>

#include <filesystem>

#include "tests/unit/cli/run_thrifty.h"

namespace thrifty::cli {
namespace {

// A lit box with a block in it, 20 x 14 pixels; variants for the other methods.
std::string box_scene(const std::string& block = "0.7, 0.3, 0.2") {
  return "camera { location <0, 1, -0.9> look_at <0, 0.8, 0> fov 45 }\n"
         "settings { image { width 20 height 14 output \"box.pfm\" } gather { samples 24 }"
         " radiosity { error 0.02 shadow_rays 4 } }\n"
         "variant \"radiosity\" { gather { method radiosity } }\n"
         "variant \"brute\" { gather { method brute } }\n"
         "variant \"path\" { gather { method path path_samples 4 } }\n"
         "box { <-1, 0, -1>, <1, 2, 1> material { diffuse 0.7 } double_sided }\n"
         "box { <-0.4, 0, -0.2>, <0.2, 0.6, 0.4> material { diffuse rgb <" + block + "> } }\n"
         "polygon { <-0.3, 1.99, -0.3>, <0.3, 1.99, -0.3>, <0.3, 1.99, 0.3>, <-0.3, 1.99, 0.3>"
         " material { emission 5 } }\n";
}

// Renders every tile of an N-split of `variant` and merges them into `merged`; returns merge's outcome.
Outcome render_and_merge(const test::TempDir& dir, const std::string& variant, int n, const std::string& merged) {
  std::string parts;
  for (int i = 0; i < n; ++i) {
    std::string tile = std::to_string(i) + "/" + std::to_string(n);
    Outcome r = run(dir, "render s.scene -o part.pfm --solution s.sol -q " + variant + " --tile " + tile);
    EXPECT_EQ(r.status, 0) << tile << ": " << r.err;
    parts += " part" + (variant.empty() ? "" : "-" + variant.substr(variant.find(' ') + 1)) + ".tile-" +
             std::to_string(i) + "-of-" + std::to_string(n) + ".part";
  }
  return run(dir, "merge " + merged + parts);
}

TEST(FarmTiles, MergedTilesEqualTheWholeImageForEveryMethod) {
  test::TempDir dir("farm-equal");
  write(dir.file("s.scene"), box_scene());
  ASSERT_EQ(run(dir, "solve s.scene -o s.sol -q").status, 0);
  ASSERT_EQ(run(dir, "render s.scene --variant all --solution s.sol -o whole.pfm -q").status, 0);
  for (int n : {1, 3, 7}) {
    Outcome merged = render_and_merge(dir, "", n, "m.pfm");
    ASSERT_EQ(merged.status, 0) << merged.err;
    EXPECT_EQ(merged.err, "thrifty: merged " + std::to_string(n) +
                              " tiles into m.pfm (20 x 14, thrifty); figures in m.stats.json\n");
    EXPECT_EQ(read_all(dir.file("m.pfm")), read_all(dir.file("whole.pfm"))) << "N = " << n;
  }
  for (std::string method : {"radiosity", "brute", "path"}) {
    Outcome merged = render_and_merge(dir, "--variant " + method, 2, "m-" + method + ".pfm");
    ASSERT_EQ(merged.status, 0) << merged.err;
    EXPECT_EQ(read_all(dir.file("m-" + method + ".pfm")), read_all(dir.file("whole-" + method + ".pfm"))) << method;
  }
  EXPECT_NE(read_all(dir.file("m.stats.json")).find("\"merge.tiles\": 7"), std::string::npos);
}

TEST(FarmTiles, MergeRefusesPartsThatDoNotBelongTogether) {
  test::TempDir dir("farm-foreign");
  write(dir.file("s.scene"), box_scene());
  write(dir.file("other.scene"), box_scene("0.2, 0.3, 0.7"));
  ASSERT_EQ(run(dir, "render s.scene --tile 0/2 -o a.pfm -q").status, 0);
  ASSERT_EQ(run(dir, "render other.scene --tile 1/2 -o b.pfm -q").status, 0);
  ASSERT_EQ(run(dir, "render s.scene --tile 1/2 --set gather.jnd=2 -o c.pfm -q").status, 0);
  ASSERT_EQ(run(dir, "render s.scene --tile 1/3 -o d.pfm -q").status, 0);
  write(dir.file("m.pfm"), "previous");
  Outcome foreign = run(dir, "merge m.pfm a.tile-0-of-2.part b.tile-1-of-2.part");
  EXPECT_EQ(foreign.status, 2);
  EXPECT_EQ(foreign.err, "thrifty: b.tile-1-of-2.part was rendered from another scene than a.tile-0-of-2.part "
                         "(its geometry, materials, radiosity settings or seed differ)\n");
  Outcome settings = run(dir, "merge m.pfm a.tile-0-of-2.part c.tile-1-of-2.part");
  EXPECT_EQ(settings.status, 2);
  EXPECT_EQ(settings.err, "thrifty: c.tile-1-of-2.part was rendered with other settings than a.tile-0-of-2.part "
                          "(image, gather or camera)\n");
  Outcome split = run(dir, "merge m.pfm a.tile-0-of-2.part d.tile-1-of-3.part");
  EXPECT_EQ(split.status, 2);
  EXPECT_EQ(split.err, "thrifty: d.tile-1-of-3.part is tile 1 of 3, a.tile-0-of-2.part tile 0 of 2: the parts come "
                       "from different splits\n");
  Outcome twice = run(dir, "merge m.pfm a.tile-0-of-2.part a.tile-0-of-2.part");
  EXPECT_EQ(twice.status, 2);
  EXPECT_EQ(twice.err, "thrifty: tile 0 of 2 is given twice: a.tile-0-of-2.part and a.tile-0-of-2.part\n");
  std::string bytes = read_all(dir.file("a.tile-0-of-2.part"));
  write(dir.file("cut.part"), bytes.substr(0, bytes.size() - 5));
  Outcome cut = run(dir, "merge m.pfm cut.part");
  EXPECT_EQ(cut.status, 2);
  EXPECT_EQ(cut.err, "thrifty: cut.part is corrupt or truncated (its checksum does not match)\n");
  Outcome image = run(dir, "merge m.pfm s.scene");
  EXPECT_EQ(image.status, 2);
  EXPECT_EQ(image.err, "thrifty: s.scene is not a thrifty part file (written by render --tile)\n");
  EXPECT_EQ(read_all(dir.file("m.pfm")), "previous");
  EXPECT_FALSE(std::filesystem::exists(dir.file("m.stats.json")));
  EXPECT_FALSE(has_temporary(dir));
}

TEST(FarmTiles, MergeNamesTheMissingTiles) {
  test::TempDir dir("farm-missing");
  write(dir.file("s.scene"), box_scene());
  ASSERT_EQ(run(dir, "render s.scene --tile 1/7 -q").status, 0);
  ASSERT_EQ(run(dir, "render s.scene --tile 4/7 -q").status, 0);
  Outcome r = run(dir, "merge m.pfm box.tile-1-of-7.part box.tile-4-of-7.part");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "thrifty: tiles 0, 2, 3, 5, 6 of 7 are missing; render them with --tile 0/7 --tile 2/7 "
                   "--tile 3/7 --tile 5/7 --tile 6/7\n");
  EXPECT_FALSE(std::filesystem::exists(dir.file("m.pfm")));
}

TEST(FarmTiles, BadTileIsRefusedBeforeAnyWork) {
  test::TempDir dir("farm-bad");
  write(dir.file("s.scene"), box_scene());
  for (std::string bad : {"3/3", "-1/3", "1/0", "x", "2", "1/3/4"}) {
    Outcome r = run(dir, "render s.scene --tile " + bad);
    EXPECT_EQ(r.status, 2) << bad;
    EXPECT_EQ(r.err.substr(0, r.err.find('\n')),
              "thrifty: option '--tile' expects I/N with 0 <= I < N <= 16384 (tile I of N, from 0), got '" + bad + "'");
  }
  Outcome rows = run(dir, "render s.scene --tile 3/15 -q");
  EXPECT_EQ(rows.status, 2);
  EXPECT_EQ(rows.err, "thrifty: --tile 3/15: the image has only 14 rows, and each tile is a band of rows; split it "
                      "into at most 14 tiles\n");
  Outcome coherent = run(dir, "render s.scene --tile 0/2 --set gather.coherence=2 -q");
  EXPECT_EQ(coherent.status, 2);
  EXPECT_NE(coherent.err.find("does not split into tiles yet"), std::string::npos) << coherent.err;
  Outcome sheet = run(dir, "render s.scene --tile 0/2 --variant all");
  EXPECT_EQ(sheet.status, 2);
  for (const auto& e : std::filesystem::directory_iterator(dir.path()))
    EXPECT_NE(e.path().extension(), ".part") << e.path();
}

TEST(FarmTiles, FrameRangeRendersOneChunkOfTheSequence) {
  // A job array's chunk: frames 1 and 2 of 3, with the clocks and names of the whole sequence, the same bytes.
  test::TempDir dir("farm-frames");
  std::string scene = box_scene();
  scene.replace(scene.find("location <0, 1, -0.9>"), 21, "location <0.2 * clock, 1, -0.9>");
  write(dir.file("s.scene"), scene);
  ASSERT_EQ(run(dir, "render s.scene --frames 3 -o all.pfm -q").status, 0);
  Outcome chunk = run(dir, "render s.scene --frames 3 --frame-range 1:2 -o chunk.pfm -q");
  ASSERT_EQ(chunk.status, 0) << chunk.err;
  EXPECT_FALSE(std::filesystem::exists(dir.file("chunk-0000.pfm")));
  for (std::string f : {"0001", "0002"})
    EXPECT_EQ(read_all(dir.file("chunk-" + f + ".pfm")), read_all(dir.file("all-" + f + ".pfm"))) << f;
  EXPECT_NE(read_all(dir.file("all-0001.pfm")), read_all(dir.file("all-0002.pfm")));
  Outcome past = run(dir, "render s.scene --frames 3 --frame-range 2:3");
  EXPECT_EQ(past.status, 2);
  EXPECT_EQ(past.err.substr(0, past.err.find('\n')),
            "thrifty: option '--frame-range' 2:3 reaches past the last frame, 2 (frames are numbered from 0)");
  Outcome alone = run(dir, "render s.scene --frame-range 0:1");
  EXPECT_EQ(alone.status, 2);
  EXPECT_EQ(alone.err.substr(0, alone.err.find('\n')), "thrifty: option '--frame-range' needs '--frames'");
}

}  // namespace
}  // namespace thrifty::cli
