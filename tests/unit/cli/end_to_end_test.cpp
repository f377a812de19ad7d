// Runs the built thrifty binary on small scenes written by the tests: exit statuses, files, messages.
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>

#include "gather/image/image_io.h"
#include "tests/unit/cli/run_thrifty.h"
#include "tests/unit/temp_dir.h"

extern char** environ;

namespace thrifty::cli {
namespace {

// A closed box lit from the ceiling, tiny and quick.
const std::string kBox =
    "camera { location <0, 1, -3.5> look_at <0, 1, 0> fov 45 }\n"
    "settings { image { width 16 height 12 output \"box.exr\" } gather { samples 16 } radiosity { error 0.05 } }\n"
    "variant \"fast\" { gather { jnd 4 } }\n"
    "box { <-1, -0.01, -1>, <1, 0, 1> material { diffuse 0.7 } }\n"
    "box { <-1, 2, -1>, <1, 2.01, 1> material { diffuse 0.7 } }\n"
    "box { <-1, 0, 1>, <1, 2, 1.01> material { diffuse 0.5 } }\n"
    "polygon { <-0.3, 1.99, -0.3>, <0.3, 1.99, -0.3>, <0.3, 1.99, 0.3>, <-0.3, 1.99, 0.3>"
    " material { emission 5 } }\n";

TEST(EndToEnd, RenderWritesImageAndStatistics) {
  // A good scene renders: exit 0, an image of the set size, statistics with the run's times, no temporaries.
  test::TempDir dir("e2e-render");
  write(dir.file("box.scene"), kBox);
  Outcome r = run(dir, "render box.scene --threads 2");
  ASSERT_EQ(r.status, 0) << r.err;
  gather::ReadImageResult image = gather::read_image(dir.file("box.exr"));
  ASSERT_TRUE(image.ok()) << image.error;
  EXPECT_EQ(image.image.width, 16);
  EXPECT_EQ(image.image.height, 12);
  std::string stats = read_all(dir.file("box.stats.json"));
  EXPECT_NE(stats.find("\"time.parse\""), std::string::npos);
  EXPECT_NE(stats.find("\"time.total\""), std::string::npos);
  EXPECT_NE(stats.find("\"scene.triangles\": 38"), std::string::npos) << stats;
  EXPECT_NE(r.err.find("thrifty: wrote box.exr (16 x 12, thrifty)"), std::string::npos) << r.err;
  EXPECT_FALSE(has_temporary(dir));
}

TEST(EndToEnd, SyntaxErrorLeavesThePreviousImage) {
  // A syntax error exits 2 with the diagnostic and its caret, and touches no output file.
  test::TempDir dir("e2e-syntax");
  write(dir.file("bad.scene"), "camera { location <0, 0, -5> look_at 0 }\nbox { 0, 1\n");
  write(dir.file("out.exr"), "previous");
  Outcome r = run(dir, "render bad.scene -o out.exr --quiet");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "bad.scene:2:5: error: missing '}' for this '{'\n  box { 0, 1\n      ^\n");
  EXPECT_EQ(read_all(dir.file("out.exr")), "previous");
  EXPECT_FALSE(std::filesystem::exists(dir.file("out.stats.json")));
}

TEST(EndToEnd, BadInputExitsTwo) {
  // Unknown variants, refused --set values and unknown options exit 2 with a message, writing nothing.
  test::TempDir dir("e2e-bad");
  write(dir.file("box.scene"), kBox);
  Outcome variant = run(dir, "render box.scene --variant slow --quiet");
  EXPECT_EQ(variant.status, 2);
  EXPECT_EQ(variant.err, "thrifty: unknown variant 'slow'; the scene has: fast\n");
  Outcome set = run(dir, "render box.scene --set gather.jnd=high --quiet");
  EXPECT_EQ(set.status, 2);
  EXPECT_EQ(set.err, "thrifty: --set gather.jnd=high: setting 'gather.jnd' expects a number in [0, 1000]\n");
  Outcome option = run(dir, "render box.scene --fast");
  EXPECT_EQ(option.status, 2);
  EXPECT_EQ(option.err.rfind("thrifty: unknown option '--fast' for 'thrifty render'\nusage: thrifty render", 0), 0u);
  Outcome format = run(dir, "render box.scene -o box.tif --quiet");
  EXPECT_EQ(format.status, 2);
  EXPECT_EQ(format.err, "thrifty: unknown image format for 'box.tif'; known: .exr .hdr .pfm .png .jpg\n");
  EXPECT_FALSE(std::filesystem::exists(dir.file("box.exr")));
}

TEST(EndToEnd, AllVariantsAndCompare) {
  // --variant all writes the base and each variant; compare of an image with itself reports zero.
  test::TempDir dir("e2e-variants");
  write(dir.file("box.scene"), kBox);
  Outcome r = run(dir, "render box.scene -o v.png --variant all --quiet");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(std::filesystem::exists(dir.file("v.png")));
  EXPECT_TRUE(std::filesystem::exists(dir.file("v-fast.png")));
  EXPECT_TRUE(std::filesystem::exists(dir.file("v-fast.stats.json")));
  Outcome same = run(dir, "compare v.png v.png --diff d.exr");
  ASSERT_EQ(same.status, 0) << same.err;
  EXPECT_NE(same.out.find("  RMSE              0\n"), std::string::npos) << same.out;
  EXPECT_TRUE(std::filesystem::exists(dir.file("d.exr")));
  Outcome missing = run(dir, "compare v.png none.exr");
  EXPECT_EQ(missing.status, 2);
}

// kBox at 32 x 24 with two variants and a reference.
std::string sheet_scene() {
  std::string scene = kBox;
  scene.replace(scene.find("width 16 height 12"), 18, "width 32 height 24");
  return scene + "variant \"exact\" { gather { method brute } }\nsettings { reference \"exact\" }\n";
}

TEST(EndToEnd, VariantAllWritesAComparisonSheet) {
  // --variant all with a reference writes the sheet, its JSON naming every render, and the difference images.
  test::TempDir dir("e2e-sheet");
  write(dir.file("box.scene"), sheet_scene());
  Outcome r = run(dir, "render box.scene -o v.png --variant all --threads 2");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("thrifty: wrote v-sheet.png ("), std::string::npos) << r.err;
  gather::ReadImageResult sheet = gather::read_image(dir.file("v-sheet.png"));
  ASSERT_TRUE(sheet.ok()) << sheet.error;
  EXPECT_GT(sheet.image.width, 3 * 128);
  EXPECT_GT(sheet.image.height, 2 * 96);
  std::string json = read_all(dir.file("v-sheet.json"));
  EXPECT_EQ(json.rfind("{\n  \"scene\": \"box.scene\",\n  \"reference\": \"exact\",\n", 0), 0u) << json;
  for (const char* name : {"base", "fast", "exact"})
    EXPECT_NE(json.find("{\"name\": \"" + std::string(name) + "\", \"image\": \"v"), std::string::npos) << name;
  EXPECT_NE(json.find("\"method\": \"brute\", \"delta_e_mean\": null"), std::string::npos) << json;
  EXPECT_NE(json.find("\"diff_image\": \"v-fast-diff.png\""), std::string::npos) << json;
  EXPECT_TRUE(std::filesystem::exists(dir.file("v-base-diff.png")));
  EXPECT_TRUE(std::filesystem::exists(dir.file("v-fast-diff.png")));
  EXPECT_FALSE(std::filesystem::exists(dir.file("v-exact-diff.png")));
  EXPECT_FALSE(has_temporary(dir));
}

TEST(EndToEnd, ReferenceOptionOverridesAndChecks) {
  // --reference picks another render; an unknown one exits 2 before rendering, listing the names.
  test::TempDir dir("e2e-reference");
  write(dir.file("box.scene"), sheet_scene());
  Outcome bad = run(dir, "render box.scene -o v.png --variant all --reference slow --quiet");
  EXPECT_EQ(bad.status, 2);
  EXPECT_EQ(bad.err, "thrifty: unknown reference 'slow' (from --reference); the renders are: base, fast, exact\n");
  EXPECT_FALSE(std::filesystem::exists(dir.file("v.png")));
  Outcome base = run(dir, "render box.scene -o v.png --variant all --reference base --quiet --threads 2");
  ASSERT_EQ(base.status, 0) << base.err;
  std::string json = read_all(dir.file("v-sheet.json"));
  EXPECT_NE(json.find("\"reference\": \"base\""), std::string::npos) << json;
  EXPECT_TRUE(std::filesystem::exists(dir.file("v-exact-diff.png")));
  EXPECT_FALSE(std::filesystem::exists(dir.file("v-base-diff.png")));
}

TEST(EndToEnd, CheckPrintsSummaryAndSettings) {
  // check lists the counts and every setting, starring the changed ones.
  test::TempDir dir("e2e-check");
  write(dir.file("box.scene"), kBox);
  Outcome r = run(dir, "check box.scene");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("  triangles  38\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("  variants   1: fast\n"), std::string::npos);
  EXPECT_NE(r.out.find("* image.width            16"), std::string::npos);
  EXPECT_NE(r.out.find("  gather.jnd             1 "), std::string::npos);
  Outcome fast = run(dir, "check box.scene --variant fast");
  EXPECT_NE(fast.out.find("* gather.jnd             4"), std::string::npos) << fast.out;
}

TEST(EndToEnd, HelpAndVersion) {
  // --help and --version print to stdout and exit 0; no command exits 2 with the usage.
  test::TempDir dir("e2e-help");
  Outcome help = run(dir, "--help");
  EXPECT_EQ(help.status, 0);
  EXPECT_EQ(help.out.rfind("usage: thrifty render", 0), 0u);
  Outcome version = run(dir, "--version");
  EXPECT_EQ(version.status, 0);
  EXPECT_EQ(version.out.rfind("thrifty ", 0), 0u);
  Outcome none = run(dir, "");
  EXPECT_EQ(none.status, 2);
  EXPECT_EQ(none.err.rfind("thrifty: no command given\nusage:", 0), 0u);
}

TEST(EndToEnd, EveryExampleSceneChecks) {
  // Each scene in scenes/ parses and validates.
  std::filesystem::path scenes = THRIFTY_SOURCE_DIR "/scenes";
  test::TempDir dir("e2e-scenes");
  int checked = 0;
  for (const auto& e : std::filesystem::directory_iterator(scenes)) {
    if (e.path().extension() != ".scene") continue;
    Outcome r = run(dir, "check '" + e.path().string() + "' -I '" + scenes.string() + "'");
    EXPECT_EQ(r.status, 0) << e.path() << "\n" << r.err;
    ++checked;
  }
  if (checked == 0) GTEST_SKIP() << "no scenes yet";
}

// Starts thrifty in the background with its output in files; returns its pid.
pid_t spawn(const test::TempDir& dir, const std::vector<std::string>& args) {
  std::vector<char*> argv{const_cast<char*>(kThrifty.c_str())};
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addopen(&files, 1, dir.file(".stdout").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&files, 2, dir.file(".stderr").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  sigset_t defaults;
  sigemptyset(&defaults);
  sigaddset(&defaults, SIGINT);
  posix_spawnattr_setsigdefault(&attributes, &defaults);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGDEF);
  pid_t pid = -1;
  if (posix_spawn(&pid, kThrifty.c_str(), &files, &attributes, argv.data(), environ) != 0) pid = -1;
  posix_spawn_file_actions_destroy(&files);
  posix_spawnattr_destroy(&attributes);
  return pid;
}

TEST(EndToEnd, CtrlCStopsWithoutWriting) {
  // SIGINT during a long render exits 130 with "interrupted", leaving the previous image and no temporaries.
  test::TempDir dir("e2e-interrupt");
  write(dir.file("box.scene"), kBox);
  write(dir.file("slow.exr"), "previous");
  pid_t pid = spawn(dir, {"render", dir.file("box.scene"), "-o", dir.file("slow.exr"), "--set", "gather.method=path", "--set",
                          "gather.path_samples=2048", "--set", "image.width=256", "--set", "image.height=192"});
  ASSERT_GT(pid, 0);
  // Wait until the parse is over, so the handler is installed, then interrupt.
  auto start = std::chrono::steady_clock::now();
  while (read_all(dir.file(".stderr")).find("parse:") == std::string::npos &&
         std::chrono::steady_clock::now() - start < std::chrono::seconds(20))
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  kill(pid, SIGINT);
  int raw = 0;
  start = std::chrono::steady_clock::now();
  while (waitpid(pid, &raw, WNOHANG) == 0) {
    if (std::chrono::steady_clock::now() - start > std::chrono::seconds(20)) {
      kill(pid, SIGKILL);
      waitpid(pid, &raw, 0);
      FAIL() << "the render did not stop within 20 s of SIGINT";
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ASSERT_TRUE(WIFEXITED(raw)) << "ended by signal " << (WIFSIGNALED(raw) ? WTERMSIG(raw) : 0);
  EXPECT_EQ(WEXITSTATUS(raw), 130);
  EXPECT_NE(read_all(dir.file(".stderr")).find("thrifty: interrupted\n"), std::string::npos);
  EXPECT_EQ(read_all(dir.file("slow.exr")), "previous");
  EXPECT_FALSE(std::filesystem::exists(dir.file("slow.stats.json")));
  EXPECT_FALSE(has_temporary(dir));
}

}  // namespace
}  // namespace thrifty::cli
