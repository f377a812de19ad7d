// thrifty solve, render --solution and --cache, run as the built binary: a loaded solution renders the same
// pixels as a solve in process; a solution of other input is refused, saying which part differs; the cache solves
// only when what the solution depends on changed.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>

#include "gather/image/image_io.h"
#include "tests/unit/cli/run_thrifty.h"

namespace thrifty::cli {
namespace {

// A lit box with a block in it; the base renders with thrifty, the variants with the other solution methods.
std::string box_scene(const std::string& camera = "<0, 1, -0.9>", const std::string& block = "0.7, 0.3, 0.2",
                      const std::string& lamp_y = "1.99") {
  return "camera { location " + camera +
         " look_at <0, 0.8, 0> fov 45 }\n"
         "settings { image { width 20 height 14 output \"box.exr\" } gather { samples 24 }"
         " radiosity { error 0.02 shadow_rays 4 } }\n"
         "variant \"radiosity\" { gather { method radiosity } }\n"
         "variant \"brute\" { gather { method brute } }\n"
         "box { <-1, 0, -1>, <1, 2, 1> material { diffuse 0.7 } double_sided }\n"
         "box { <-0.4, 0, -0.2>, <0.2, 0.6, 0.4> material { diffuse rgb <" +
         block +
         "> } }\n"
         "polygon { <-0.3, " +
         lamp_y + ", -0.3>, <0.3, " + lamp_y + ", -0.3>, <0.3, " + lamp_y + ", 0.3>, <-0.3, " + lamp_y +
         ", 0.3> material { emission 5 } }\n";
}

std::vector<float> pixels_of(const std::string& path) {
  gather::ReadImageResult r = gather::read_image(path);
  EXPECT_TRUE(r.ok()) << path << ": " << r.error;
  std::vector<float> out;
  for (const auto& p : r.image.pixels) out.insert(out.end(), {p.x, p.y, p.z});
  return out;
}

bool stats_say(const test::TempDir& dir, const std::string& stats_file, const std::string& entry) {
  return read_all(dir.file(stats_file)).find(entry) != std::string::npos;
}

TEST(SolutionCli, LoadedSolutionRendersTheSamePixelsForEveryMethod) {
  // thrifty, brute and radiosity from a loaded solution give bit-identical images to a solve in the same process.
  test::TempDir dir("sol-identical");
  write(dir.file("s.scene"), box_scene());
  Outcome solved = run(dir, "render s.scene --variant all -o direct.exr -q");
  ASSERT_EQ(solved.status, 0) << solved.err;
  Outcome written = run(dir, "solve s.scene -o s.sol");
  ASSERT_EQ(written.status, 0) << written.err;
  EXPECT_NE(written.err.find("thrifty: wrote s.sol ("), std::string::npos) << written.err;
  Outcome loaded = run(dir, "render s.scene --variant all --solution s.sol -o loaded.exr");
  ASSERT_EQ(loaded.status, 0) << loaded.err;
  EXPECT_NE(loaded.err.find("solution loaded"), std::string::npos) << loaded.err;
  for (std::string name : {"", "-radiosity", "-brute"}) {
    std::vector<float> a = pixels_of(dir.file("direct" + name + ".exr")),
                       b = pixels_of(dir.file("loaded" + name + ".exr"));
    ASSERT_EQ(a.size(), 20u * 14u * 3u);
    ASSERT_EQ(a.size(), b.size());
    float sum = 0.0f;
    for (float v : a) sum += v;
    EXPECT_GT(sum / static_cast<float>(a.size()), 0.05f) << "the box is lit and seen from inside" << name;
    EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(float)), 0) << "method" << name;
  }
  EXPECT_TRUE(stats_say(dir, "loaded.stats.json", "\"radiosity.loaded\": 1"));
  EXPECT_FALSE(stats_say(dir, "loaded.stats.json", "\"time.radiosity\""));
  EXPECT_TRUE(stats_say(dir, "loaded.stats.json", "\"solution.file_bytes\""));
  EXPECT_TRUE(stats_say(dir, "direct.stats.json", "\"radiosity.solved\": 1"));
}

TEST(SolutionCli, SolutionOfOtherInputIsRefusedSayingWhichPart) {
  // Moving the lamp, recolouring the block, or a finer radiosity error: exit 2, the part named, nothing written.
  test::TempDir dir("sol-refused");
  write(dir.file("s.scene"), box_scene());
  ASSERT_EQ(run(dir, "solve s.scene -o s.sol -q").status, 0);
  write(dir.file("moved.scene"), box_scene("<0, 1, -0.9>", "0.7, 0.3, 0.2", "1.98"));
  write(dir.file("recoloured.scene"), box_scene("<0, 1, -0.9>", "0.2, 0.3, 0.7"));
  const std::string advice = "; solve again (thrifty solve) or render without --solution\n";
  Outcome moved = run(dir, "render moved.scene --solution s.sol -q");
  EXPECT_EQ(moved.status, 2);
  EXPECT_EQ(moved.err, "thrifty: s.sol was solved from other geometry than moved.scene" + advice);
  Outcome recoloured = run(dir, "render recoloured.scene --solution s.sol -q");
  EXPECT_EQ(recoloured.status, 2);
  EXPECT_EQ(recoloured.err, "thrifty: s.sol was solved from other materials than recoloured.scene" + advice);
  Outcome finer = run(dir, "render s.scene --solution s.sol --set radiosity.error=0.01 -q");
  EXPECT_EQ(finer.status, 2);
  EXPECT_EQ(finer.err, "thrifty: s.sol was solved from other radiosity settings or seed than s.scene" + advice);
  EXPECT_FALSE(std::filesystem::exists(dir.file("box.exr")));
  EXPECT_FALSE(std::filesystem::exists(dir.file("box.stats.json")));
  EXPECT_FALSE(has_temporary(dir));
  // The camera and the gather settings are not part of the solution: a new view renders from it.
  write(dir.file("view.scene"), box_scene("<0.5, 1.2, -0.8>"));
  Outcome view = run(dir, "render view.scene --solution s.sol --set gather.jnd=3 -q");
  EXPECT_EQ(view.status, 0) << view.err;
}

TEST(SolutionCli, DamagedFilesAreRefused) {
  // A truncated, a bit-flipped and a foreign file: exit 2 with the reason; the previous image stays, nothing is
  // written.
  test::TempDir dir("sol-damaged");
  write(dir.file("s.scene"), box_scene());
  ASSERT_EQ(run(dir, "solve s.scene -o s.sol -q").status, 0);
  write(dir.file("box.exr"), "previous");
  std::string bytes = read_all(dir.file("s.sol"));
  write(dir.file("cut.sol"), bytes.substr(0, bytes.size() / 2));
  bytes[bytes.size() / 3] ^= 0x04;
  write(dir.file("flipped.sol"), bytes);
  write(dir.file("foreign.sol"), "P6\n1 1\n255\nabc");
  for (std::string name : {"cut.sol", "flipped.sol"}) {
    Outcome r = run(dir, "render s.scene --solution " + name + " -q");
    EXPECT_EQ(r.status, 2) << name;
    EXPECT_EQ(r.err, "thrifty: " + name + " is corrupt or truncated (its checksum does not match)\n");
  }
  Outcome foreign = run(dir, "render s.scene --solution foreign.sol -q");
  EXPECT_EQ(foreign.status, 2);
  EXPECT_EQ(foreign.err, "thrifty: foreign.sol is not a thrifty solution file\n");
  Outcome missing = run(dir, "render s.scene --solution none.sol -q");
  EXPECT_EQ(missing.status, 2);
  EXPECT_EQ(missing.err, "thrifty: cannot read none.sol: no such file\n");
  EXPECT_EQ(read_all(dir.file("box.exr")), "previous");
  EXPECT_FALSE(std::filesystem::exists(dir.file("box.stats.json")));  // nothing written
  EXPECT_FALSE(has_temporary(dir));
}

TEST(SolutionCli, CacheSolvesOnlyWhenTheSolutionChanges) {
  // First run solves and stores; a new camera or gather setting loads; a new material solves again.
  test::TempDir dir("sol-cache");
  write(dir.file("s.scene"), box_scene());
  Outcome first = run(dir, "render s.scene --cache cache");
  ASSERT_EQ(first.status, 0) << first.err;
  EXPECT_NE(first.err.find("radiosity solved"), std::string::npos) << first.err;
  EXPECT_TRUE(stats_say(dir, "box.stats.json", "\"time.solution.save\""));
  write(dir.file("s.scene"), box_scene("<0.4, 1.1, -0.8>"));
  Outcome view = run(dir, "render s.scene --set radiosity.cache=cache --set gather.samples=16");
  ASSERT_EQ(view.status, 0) << view.err;
  EXPECT_NE(view.err.find("solution loaded"), std::string::npos) << view.err;
  EXPECT_TRUE(stats_say(dir, "box.stats.json", "\"radiosity.loaded\": 1"));
  write(dir.file("s.scene"), box_scene("<0.4, 1.1, -0.8>", "0.1, 0.8, 0.1"));
  Outcome recoloured = run(dir, "render s.scene --cache cache");
  ASSERT_EQ(recoloured.status, 0) << recoloured.err;
  EXPECT_NE(recoloured.err.find("radiosity solved"), std::string::npos) << recoloured.err;
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir.file("cache"))) files += e.path().extension() == ".sol";
  EXPECT_EQ(files, 2);
  // thrifty solve finds the cached solution too.
  Outcome solve = run(dir, "solve s.scene --cache cache -o again.sol");
  ASSERT_EQ(solve.status, 0) << solve.err;
  EXPECT_NE(solve.err.find("solution loaded from the cache"), std::string::npos) << solve.err;
}

TEST(SolutionCli, EveryCameraRendersFromOneSolve) {
  // --camera all renders the unnamed camera and each named one, OUT-NAME.ext, after a single solve; the views
  // differ; --camera NAME with --variant NAME names the variant first; check lists the cameras.
  test::TempDir dir("sol-cameras");
  write(dir.file("s.scene"), box_scene() + "camera \"side\" { location <0.9, 1.2, -0.9> look_at <0, 0.5, 0.3> }\n" +
                                 "camera \"top\" { location <0, 1.9, 0> look_at 0 up z fov 80 }\n");
  Outcome all = run(dir, "render s.scene --camera all -o v.exr");
  ASSERT_EQ(all.status, 0) << all.err;
  for (std::string name : {"v.exr", "v-side.exr", "v-top.exr"}) EXPECT_TRUE(std::filesystem::exists(dir.file(name)));
  for (std::string stats : {"v.stats.json", "v-side.stats.json", "v-top.stats.json"})
    EXPECT_TRUE(stats_say(dir, stats, "\"run.solves\": 1,")) << stats;  // one solve, before the first camera
  EXPECT_TRUE(stats_say(dir, "v-top.stats.json", "\"radiosity.reused\": 1"));
  EXPECT_NE(all.err.find("base / top"), std::string::npos) << all.err;
  EXPECT_NE(pixels_of(dir.file("v.exr")), pixels_of(dir.file("v-side.exr")));
  Outcome one = run(dir, "render s.scene --camera side --variant brute -q");
  ASSERT_EQ(one.status, 0) << one.err;
  EXPECT_TRUE(std::filesystem::exists(dir.file("box-brute-side.exr")));
  Outcome unknown = run(dir, "render s.scene --camera front -q");
  EXPECT_EQ(unknown.status, 2);
  EXPECT_EQ(unknown.err, "thrifty: unknown camera 'front'; the scene has: side, top\n");
  Outcome check = run(dir, "check s.scene");
  EXPECT_NE(check.out.find("  camera \"top\"       location <0, 1.9, 0>, look_at <0, 0, 0>, up <0, 0, 1>, fov 80\n"),
            std::string::npos)
      << check.out;
}

TEST(SolutionCli, CameraPathSolvesOnceMovingObjectSolvesEveryFrame) {
  // --frames 4: OUT-0000 ... OUT-0003 with clock 0 .. 1; a camera path keeps the solution (one solve), a lamp that
  // moves changes the geometry hash and solves at every frame.
  test::TempDir dir("sol-frames");
  write(dir.file("path.scene"), box_scene("<-0.3 + 0.6 * clock, 1, -0.9>"));
  Outcome path = run(dir, "render path.scene --frames 4 -o p.exr -q");
  ASSERT_EQ(path.status, 0) << path.err;
  for (std::string n : {"0000", "0001", "0002", "0003"})
    EXPECT_TRUE(std::filesystem::exists(dir.file("p-" + n + ".exr")));
  EXPECT_TRUE(stats_say(dir, "p-0003.stats.json", "\"run.solves\": 1,"));
  EXPECT_TRUE(stats_say(dir, "p-0003.stats.json", "\"clock\": 1,"));
  EXPECT_NE(pixels_of(dir.file("p-0000.exr")), pixels_of(dir.file("p-0003.exr")));
  write(dir.file("lamp.scene"), box_scene("<0, 1, -0.9>", "0.7, 0.3, 0.2", "1.99 - 0.2 * clock"));
  Outcome lamp = run(dir, "render lamp.scene --frames 4 --clock 0:0.5 -o l.exr -q");
  ASSERT_EQ(lamp.status, 0) << lamp.err;
  EXPECT_TRUE(stats_say(dir, "l-0003.stats.json", "\"run.solves\": 4,"));
  EXPECT_TRUE(stats_say(dir, "l-0001.stats.json", "\"clock\": 0.1666"));
}

TEST(SolutionCli, FramesOfOneRunEqualTheFramesRenderedAlone) {
  // --frames 2 reuses frame 0's sender lists in frame 1 (gather.vertices_reused); each frame is bit-identical to
  // the same frame rendered alone (--frame-range), for thrifty and brute.
  test::TempDir dir("sol-frames-alone");
  write(dir.file("path.scene"), box_scene("<-0.3 + 0.6 * clock, 1, -0.9>"));
  for (std::string variant : {"", " --variant brute"}) {
    const std::string suffix = variant.empty() ? "" : "-brute";
    ASSERT_EQ(run(dir, "render path.scene --frames 2 -o run.exr -q" + variant).status, 0) << variant;
    ASSERT_EQ(run(dir, "render path.scene --frames 2 --frame-range 0:0 -o a.exr -q" + variant).status, 0);
    ASSERT_EQ(run(dir, "render path.scene --frames 2 --frame-range 1:1 -o b.exr -q" + variant).status, 0);
    const std::string run0 = "run" + suffix + "-0000", run1 = "run" + suffix + "-0001";
    for (auto [together, alone] : {std::pair{run0, "a" + suffix + "-0000"}, std::pair{run1, "b" + suffix + "-0001"}}) {
      std::vector<float> x = pixels_of(dir.file(together + ".exr")), y = pixels_of(dir.file(alone + ".exr"));
      ASSERT_EQ(x.size(), 20u * 14u * 3u) << together;
      ASSERT_EQ(x.size(), y.size());
      EXPECT_EQ(std::memcmp(x.data(), y.data(), x.size() * sizeof(float)), 0) << together << " vs " << alone;
    }
    EXPECT_NE(pixels_of(dir.file(run0 + ".exr")), pixels_of(dir.file(run1 + ".exr"))) << "the camera moved";
    EXPECT_TRUE(stats_say(dir, run0 + ".stats.json", "\"gather.vertices_reused\": 0,")) << variant;
    EXPECT_FALSE(stats_say(dir, run1 + ".stats.json", "\"gather.vertices_reused\": 0,")) << variant;
    EXPECT_TRUE(stats_say(dir, "b" + suffix + "-0001.stats.json", "\"gather.vertices_reused\": 0,")) << variant;
  }
}

TEST(SolutionCli, AMistakeInAnyFrameWritesNothing) {
  // A scene that fails only at its last frame is refused before the first frame is rendered.
  test::TempDir dir("sol-frame-error");
  write(dir.file("late.scene"), box_scene() + "#if (clock > 0.9) #error \"too late\" #end\n");
  Outcome r = run(dir, "render late.scene --frames 3 -o f.exr -q");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err.rfind("thrifty: frame 2 (clock 1): the scene has errors:\nlate.scene:", 0), 0u) << r.err;
  EXPECT_NE(r.err.find("error: too late"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir.file("f-0000.exr")));
  Outcome no_frames = run(dir, "render late.scene --clock 0:1");
  EXPECT_EQ(no_frames.status, 2);
  EXPECT_EQ(no_frames.err.rfind("thrifty: option '--clock' needs '--frames'\n", 0), 0u) << no_frames.err;
}

TEST(SolutionCli, ExportWritesTheLitMeshFromASolution) {
  // thrifty export from a solution file writes .ply and .glb atomically, each with OUT.stats.json (the solve's and
  // the export's times and file sizes, as thrifty solve's file has); another extension, or a solution of other
  // input, is refused with exit 2 and nothing written.
  test::TempDir dir("sol-export");
  write(dir.file("s.scene"), box_scene());
  ASSERT_EQ(run(dir, "solve s.scene -o s.sol -q").status, 0);
  Outcome ply = run(dir, "export s.scene --solution s.sol -o lit.ply");
  ASSERT_EQ(ply.status, 0) << ply.err;
  EXPECT_NE(ply.err.find("solution loaded"), std::string::npos) << ply.err;
  EXPECT_EQ(read_all(dir.file("lit.ply")).rfind("ply\nformat binary_little_endian 1.0\n", 0), 0u);
  const std::string ply_bytes = std::to_string(std::filesystem::file_size(dir.file("lit.ply")));
  for (const std::string& key : std::vector<std::string>{"\"time.solution.load\"", "\"solution.file_bytes\"",
                                                         "\"time.export\"", "\"export.file_bytes\": " + ply_bytes,
                                                         "\"export.vertices\"", "\"export.triangles\""})
    EXPECT_TRUE(stats_say(dir, "lit.ply.stats.json", key)) << key;
  for (std::string key : {"\"time.radiosity\"", "\"time.solution.save\"", "\"solution.file_bytes\"", "\"hr."})
    EXPECT_TRUE(stats_say(dir, "s.sol.stats.json", key)) << key;
  ASSERT_EQ(run(dir, "export s.scene -o lit.glb -q").status, 0);
  EXPECT_EQ(read_all(dir.file("lit.glb")).rfind("glTF", 0), 0u);
  Outcome obj = run(dir, "export s.scene -o lit.obj -q");
  EXPECT_EQ(obj.status, 2);
  EXPECT_EQ(obj.err, "thrifty: cannot export lit.obj: the extension must be .ply or .glb\n");
  write(dir.file("moved.scene"), box_scene("<0, 1, -0.9>", "0.7, 0.3, 0.2", "1.98"));
  Outcome moved = run(dir, "export moved.scene --solution s.sol -o moved.glb -q");
  EXPECT_EQ(moved.status, 2);
  EXPECT_FALSE(std::filesystem::exists(dir.file("moved.glb")));
  EXPECT_FALSE(std::filesystem::exists(dir.file("moved.glb.stats.json")));
  EXPECT_FALSE(has_temporary(dir));
}

}  // namespace
}  // namespace thrifty::cli
