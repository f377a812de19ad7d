// Hostile or careless use of the built thrifty binary (issue 15): each case exits with the documented status and
// message, before any work, and writes or replaces nothing.
#include <gtest/gtest.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>

#include "tests/unit/temp_dir.h"

extern char** environ;

namespace thrifty::cli {
namespace {

namespace fs = std::filesystem;
const std::string kThrifty = THRIFTY_BINARY_DIR "/thrifty";

const std::string kBox =
    "camera { location <0, 1, -3.5> look_at <0, 1, 0> fov 45 }\n"
    "settings { image { width 8 height 6 output \"out.png\" } gather { samples 16 } radiosity { error 0.05 } }\n"
    "box { <-1, -0.01, -1>, <1, 0, 1> material { diffuse 0.7 } }\n"
    "polygon { <-0.3, 1.99, -0.3>, <0.3, 1.99, -0.3>, <0.3, 1.99, 0.3>, <-0.3, 1.99, 0.3>"
    " material { emission 5 } }\n";

std::string read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void write(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

struct Outcome {
  int status = -1;
  std::string out, err;
};

// Runs `thrifty ARGS` through the shell in `dir` (so pipes and redirections work), capturing stdout and stderr.
Outcome run(const test::TempDir& dir, const std::string& args, const std::string& before = "") {
  std::string command = "cd '" + dir.path().string() + "' && " + before + "'" + kThrifty + "' " + args +
                        " > .stdout 2> .stderr";
  int raw = std::system(command.c_str());
  Outcome r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = read_all(dir.file(".stdout"));
  r.err = read_all(dir.file(".stderr"));
  fs::remove(dir.file(".stdout"));
  fs::remove(dir.file(".stderr"));
  return r;
}

// The names in `dir`, sorted, hidden ones included.
std::string listing(const test::TempDir& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir.path())) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  std::string out;
  for (const std::string& n : names) out += n + " ";
  return out;
}

TEST(HostileCli, DevZeroAndAnEndlessPipeAreRefused) {
  // Expect /dev/zero refused at once, and `yes | thrifty check /dev/stdin` stopped at 16 MiB (it grew to 24 GB).
  test::TempDir dir("hostile-devices");
  Outcome zero = run(dir, "check /dev/zero");
  EXPECT_EQ(zero.status, 2);
  EXPECT_EQ(zero.err,
            "/dev/zero: error: cannot read scene file: it is a character device, not a regular file or a pipe\n");
  Outcome pipe = run(dir, "check /dev/stdin", "yes | ");
  EXPECT_EQ(pipe.status, 2);
  EXPECT_EQ(pipe.err,
            "/dev/stdin: error: cannot read scene file: it is larger than 16777216 bytes, the most thrifty reads from "
            "one file\n");
  Outcome folder = run(dir, "check .");
  EXPECT_EQ(folder.status, 2);
  EXPECT_EQ(folder.err, ".: error: cannot read scene file: it is a folder\n");
}

TEST(HostileCli, DeepNestingIsAnErrorNotACrash) {
  // Expect the 5000 nested unions (SIGSEGV, exit 139 before) to give exit 2 and the nesting error.
  test::TempDir dir("hostile-deep");
  std::string text = "camera { location <0,1,-5> look_at 0 }\n";
  for (int i = 0; i < 5000; ++i) text += "union { ";
  text += "box{0,1}";
  for (int i = 0; i < 5000; ++i) text += " }";
  write(dir.file("deep.scene"), text + "\n");
  write(dir.file("out.png"), "previous");
  Outcome r = run(dir, "render deep.scene -o out.png --quiet");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err.substr(0, r.err.find('\n')),
            "deep.scene:2:2047: error: nested deeper than 256 levels (blocks, directives, parentheses, vectors and "
            "operators count)");
  EXPECT_EQ(read_all(dir.file("out.png")), "previous");
  EXPECT_EQ(listing(dir), "deep.scene out.png ");
}

TEST(HostileCli, DefineNamesAreCheckedLikeDeclare) {
  // Expect every -D name that #declare would refuse to stop the run naming the option (they were ignored).
  test::TempDir dir("hostile-define");
  write(dir.file("box.scene"), kBox);
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"pi=3", "'pi' is a reserved word and cannot be declared"},
      {"x=7", "'x' is a reserved word and cannot be declared"},
      {"box=1", "'box' is a reserved word and cannot be declared"},
      {"1abc=2", "'1abc' is not a name (a letter or '_', then letters, digits and '_')"},
      {"a-b=3", "'a-b' is not a name (a letter or '_', then letters, digits and '_')"},
      {"'A B=1'", "'A B' is not a name (a letter or '_', then letters, digits and '_')"},
      {"'Q =5'", "'Q ' is not a name (a letter or '_', then letters, digits and '_')"},
  };
  for (const auto& [arg, why] : cases) {
    Outcome r = run(dir, "check box.scene -D " + arg);
    EXPECT_EQ(r.status, 2) << arg;
    std::string shown = arg.front() == '\'' ? arg.substr(1, arg.size() - 2) : arg;
    EXPECT_EQ(r.err.substr(0, r.err.find('\n')), "thrifty: option '-D' " + shown + ": " + why);
  }
  EXPECT_EQ(run(dir, "check box.scene -D Width=3").status, 0);
}

TEST(HostileCli, EveryOutputOfAVariantRunIsCheckedForCollisionsUpFront) {
  // Expect a variant whose image is the base's mesh or samples image, and two renders sharing a stats file, to be
  // refused before any render, writing nothing.
  test::TempDir dir("hostile-collide");
  write(dir.file("mesh.scene"), kBox + "variant \"mesh\" { }\n");
  Outcome mesh = run(dir, "render mesh.scene --variant all --mesh --quiet");
  EXPECT_EQ(mesh.status, 2);
  EXPECT_EQ(mesh.err, "thrifty: variant 'mesh': writes 'out-mesh.png' like an earlier render\n");
  write(dir.file("samples.scene"), kBox + "variant \"samples\" { image { output \"out-samples.exr\" } }\n");
  Outcome samples = run(dir, "render samples.scene --variant all --samples-image --quiet");
  EXPECT_EQ(samples.status, 2);
  EXPECT_EQ(samples.err, "thrifty: variant 'samples': writes 'out-samples.exr' like an earlier render\n");
  write(dir.file("stats.scene"), kBox + "variant \"exr\" { image { output \"out.exr\" } }\n");
  Outcome stats = run(dir, "render stats.scene --variant all --quiet");
  EXPECT_EQ(stats.status, 2);
  EXPECT_EQ(stats.err, "thrifty: variant 'exr': writes 'out.stats.json' like an earlier render\n");
  EXPECT_EQ(listing(dir), "mesh.scene samples.scene stats.scene ");
}

TEST(HostileCli, EveryOutputPathIsCheckedBeforeAnyWork) {
  // Expect a folder in the place of the statistics or the mesh image, and `-o .png`, to stop the run with exit 2
  // before it renders, leaving the previous image.
  test::TempDir dir("hostile-paths");
  write(dir.file("box.scene"), kBox);
  write(dir.file("out.png"), "previous");
  fs::create_directory(dir.file("out.stats.json"));
  Outcome stats = run(dir, "render box.scene --quiet");
  EXPECT_EQ(stats.status, 2);
  EXPECT_EQ(stats.err, "thrifty: cannot write 'out.stats.json': it is a folder\n");
  fs::remove(dir.file("out.stats.json"));
  fs::create_directory(dir.file("out-mesh.png"));
  Outcome mesh = run(dir, "render box.scene --mesh --quiet");
  EXPECT_EQ(mesh.status, 2);
  EXPECT_EQ(mesh.err, "thrifty: cannot write 'out-mesh.png': it is a folder\n");
  Outcome hidden = run(dir, "render box.scene -o .png --quiet");
  EXPECT_EQ(hidden.status, 2);
  EXPECT_EQ(hidden.err, "thrifty: cannot write '.png': the name has nothing before its extension\n");
  EXPECT_EQ(read_all(dir.file("out.png")), "previous");
  EXPECT_EQ(listing(dir), "box.scene out-mesh.png out.png ");
}

TEST(HostileCli, StaleTemporariesOfDeadRunsAreRemoved) {
  // Expect a hidden temporary left by a killed run (its process gone) to be removed when the image is written.
  test::TempDir dir("hostile-stale");
  write(dir.file("box.scene"), kBox);
  pid_t dead = 4000000;
  while (::kill(dead, 0) == 0 || errno != ESRCH) ++dead;
  write(dir.file(".out.tmp-" + std::to_string(dead) + ".png"), "left by a killed run");
  Outcome r = run(dir, "render box.scene --threads 2 --quiet");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(listing(dir), "box.scene out.png out.stats.json ");
}

TEST(HostileCli, SmallerMistakesSayWhatIsWrong) {
  test::TempDir dir("hostile-small");
  write(dir.file("box.scene"), kBox);
  Outcome help = run(dir, "help frob");
  EXPECT_EQ(help.status, 2);
  EXPECT_EQ(help.err.substr(0, help.err.find('\n')), "thrifty: unknown command 'frob'");
  Outcome include = run(dir, "check box.scene -I /nonexistent");
  EXPECT_EQ(include.status, 0);
  EXPECT_EQ(include.err, "thrifty: warning: -I /nonexistent: no such folder; ignored\n");
  int raw = std::system(("cd '" + dir.path().string() + "' && '" + kThrifty + "' check box.scene > /dev/full 2> .full")
                             .c_str());
  EXPECT_EQ(WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, 1);
  EXPECT_EQ(read_all(dir.file(".full")), "thrifty: cannot write the summary to stdout: No space left on device\n");
  Outcome seed = run(dir, "render box.scene --seed 9007199254740993");
  EXPECT_EQ(seed.status, 2);
  EXPECT_EQ(seed.err.substr(0, seed.err.find('\n')),
            "thrifty: option '--seed' expects an integer in [0, 2^53], got '9007199254740993'");
}

// A 2 x 1 PFM (little-endian floats, as the scale -1 says) with the given six channel values.
std::string pfm(const std::vector<float>& values, const std::string& size = "2 1") {
  std::string out = "PF\n" + size + "\n-1\n";
  out.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(float));
  return out;
}

TEST(HostileCli, CompareRefusesWhatItCannotMeasure) {
  // Expect a PFM claiming more pixels than it holds, non-finite pixels, --diff onto an input and a scale past
  // float to be refused with exit 2 (they gave std::bad_alloc with exit 1, nan figures, an overwritten input,
  // an infinite image).
  test::TempDir dir("hostile-compare");
  write(dir.file("a.pfm"), pfm({0, 0, 0, 1, 1, 1}));
  write(dir.file("huge.pfm"), pfm({0, 0, 0, 1, 1, 1}, "100000 100000"));
  write(dir.file("nan.pfm"), pfm({0, 0, 0, NAN, 1, INFINITY}));
  Outcome huge = run(dir, "compare a.pfm huge.pfm");
  EXPECT_EQ(huge.status, 2);
  EXPECT_EQ(huge.err,
            "thrifty: cannot read 'huge.pfm': its PFM header says 100000 x 100000 pixels, more than the file's 24 "
            "bytes of pixels hold\n");
  Outcome nan = run(dir, "compare a.pfm nan.pfm");
  EXPECT_EQ(nan.status, 2);
  EXPECT_EQ(nan.err,
            "thrifty: nan.pfm: 1 of 2 pixels are not finite (NaN or infinite); the figures would be meaningless\n");
  const std::string before = read_all(dir.file("a.pfm"));
  Outcome onto = run(dir, "compare a.pfm a.pfm --diff ./a.pfm");
  EXPECT_EQ(onto.status, 2);
  EXPECT_EQ(onto.err, "thrifty: --diff ./a.pfm would overwrite the input image a.pfm\n");
  EXPECT_EQ(read_all(dir.file("a.pfm")), before);
  Outcome scale = run(dir, "compare a.pfm a.pfm --diff d.pfm --scale 1e39");
  EXPECT_EQ(scale.status, 2);
  EXPECT_EQ(scale.err.substr(0, scale.err.find('\n')),
            "thrifty: option '--scale' expects a number in (0, 1e30], got '1e39'");
  EXPECT_EQ(listing(dir), "a.pfm huge.pfm nan.pfm ");
}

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

TEST(HostileCli, CtrlCDuringTheParseStopsWithinASecond) {
  // Expect the first SIGINT during a long parse (within the budgets: 9 * 10^5 macro calls of 15 loop rounds each,
  // each round a dozen operations, so that the parse outlasts the 2 s before "parse ..." even on a fast, idle
  // machine: it takes about 9 s here) to end the run within a second with exit 130, writing nothing.
  test::TempDir dir("hostile-parse-interrupt");
  write(dir.file("slow.scene"), kBox +
                                    "#macro M(I) #local J = 0; #while (J < 15) #local J = J + 1;"
                                    " #local K = sin(J) * cos(J) + sqrt(J * J + 1) - pow(J, 0.5) * (J + 1) / (J + 2);"
                                    " #end #end\n"
                                    "#for (I, 1, 900000) M(I) #end\n");
  write(dir.file("out.png"), "previous");
  pid_t pid = spawn(dir, {"render", dir.file("slow.scene"), "-o", dir.file("out.png")});
  ASSERT_GT(pid, 0);
  // Off a terminal, "parse ..." is printed once the parse has run for 2 s: the handler is installed by then.
  auto start = std::chrono::steady_clock::now();
  while (read_all(dir.file(".stderr")).find("parse ...") == std::string::npos &&
         std::chrono::steady_clock::now() - start < std::chrono::seconds(30))
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_NE(read_all(dir.file(".stderr")).find("parse ..."), std::string::npos) << read_all(dir.file(".stderr"));
  kill(pid, SIGINT);
  auto sent = std::chrono::steady_clock::now();
  int raw = 0;
  while (waitpid(pid, &raw, WNOHANG) == 0) {
    if (std::chrono::steady_clock::now() - sent > std::chrono::seconds(20)) {
      kill(pid, SIGKILL);
      waitpid(pid, &raw, 0);
      FAIL() << "the parse did not stop within 20 s of SIGINT";
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - sent).count();
  EXPECT_LT(seconds, 1.0);
  std::printf("stopped %.3f s after SIGINT\n", seconds);
  ASSERT_TRUE(WIFEXITED(raw)) << "ended by signal " << (WIFSIGNALED(raw) ? WTERMSIG(raw) : 0);
  EXPECT_EQ(WEXITSTATUS(raw), 130);
  EXPECT_NE(read_all(dir.file(".stderr")).find("thrifty: interrupted\n"), std::string::npos);
  EXPECT_EQ(read_all(dir.file("out.png")), "previous");
  EXPECT_FALSE(fs::exists(dir.file("out.stats.json")));
}

}  // namespace
}  // namespace thrifty::cli
