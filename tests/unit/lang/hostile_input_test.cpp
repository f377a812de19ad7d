// Hostile input (issue 15): nesting, sizes, budgets and emitted power end in one exact error, never in a crash,
// a hang or a runaway.
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <thread>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "lang/parse.h"
#include "lang_test_util.h"

namespace thrifty::lang {
namespace {

using testing::errors_of;
using testing::kCameraAndLight;

std::string repeat(const std::string& s, int n) {
  std::string out;
  for (int i = 0; i < n; ++i) out += s;
  return out;
}

// The first error of parsing `text` (after a camera and a light) and how long the parse took.
std::string first_error(const std::string& text, double* seconds = nullptr) {
  auto start = std::chrono::steady_clock::now();
  ParseResult r = parse_string(kCameraAndLight + text, "t.scene");
  if (seconds) *seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  for (const auto& d : r.diagnostics.items)
    if (d.severity == scene::Severity::error) return d.message;
  return "(no error)";
}

const std::string kTooDeep =
    "nested deeper than 256 levels (blocks, directives, parentheses, vectors and operators count)";

// One construct per line, 300 deep. A file's top level is level 1; the error stands where level 257 begins (for a
// block or directive body, at its opener), the innermost point the limit reaches.
TEST(Hostile, NestedUnionsStopAtTheInnermostLevel) {
  std::string text = repeat("union {\n", 300) + "box { 0, 1 }\n" + repeat("}\n", 300);
  EXPECT_EQ(errors_of(text), "t.scene:256:7: error: " + kTooDeep + "\n  union {\n        ^\n");
}

TEST(Hostile, NestedParenthesesStopAtTheInnermostLevel) {
  std::string text = "#declare A =\n" + repeat("(\n", 300) + "1\n" + repeat(")\n", 300) + ";\n";
  EXPECT_EQ(errors_of(text), "t.scene:258:1: error: " + kTooDeep + "\n  (\n  ^\n");
}

TEST(Hostile, NestedIfsStopAtTheInnermostLevel) {
  std::string text = repeat("#if (1)\n", 300) + repeat("#end\n", 300);
  EXPECT_EQ(errors_of(text), "t.scene:256:6: error: " + kTooDeep + "\n  #if (1)\n       ^\n");
}

TEST(Hostile, NestedOperatorsStopAtTheInnermostLevel) {
  // Expect unary '-', '!', vectors '<', '?:', 'rgb', materials and objects to be counted as levels too.
  EXPECT_EQ(errors_of("#declare A =\n" + repeat("-\n", 300) + "1;\n"),
            "t.scene:258:1: error: " + kTooDeep + "\n  -\n  ^\n");
  EXPECT_EQ(errors_of("#declare A =\n" + repeat("!\n", 300) + "1;\n"),
            "t.scene:258:1: error: " + kTooDeep + "\n  !\n  ^\n");
  EXPECT_EQ(errors_of("#declare A =\n" + repeat("<\n", 300) + "1" + repeat(",1,1>", 300) + ";\n"),
            "t.scene:258:1: error: " + kTooDeep + "\n  <\n  ^\n");
  EXPECT_EQ(errors_of("#declare A =\n" + repeat("1 ?\n", 300) + "1" + repeat(" : 1", 300) + ";\n"),
            "t.scene:258:1: error: " + kTooDeep + "\n  1 ?\n  ^\n");
  EXPECT_EQ(errors_of("#declare A =\n" + repeat("rgb\n", 300) + "1;\n"),
            "t.scene:258:1: error: " + kTooDeep + "\n  rgb\n  ^\n");
  EXPECT_EQ(errors_of("#declare M =\n" + repeat("material {\n", 300) + repeat("}\n", 300)),
            "t.scene:257:10: error: " + kTooDeep + "\n  material {\n           ^\n");
  EXPECT_EQ(errors_of(repeat("object {\n", 300) + repeat("}\n", 300)),
            "t.scene:256:8: error: " + kTooDeep + "\n  object {\n         ^\n");
}

TEST(Hostile, TheIssuesDeepInputsAreRefusedQuickly) {
  // Expect each of the inputs that crashed the parser (SIGSEGV) to give the nesting error, each in well under a
  // second.
  const std::vector<std::string> inputs = {
      repeat("union { ", 5000) + "box{0,1}" + repeat(" }", 5000),
      "#declare A = " + repeat("(", 10000) + "1" + repeat(")", 10000) + ";",
      repeat("#if (1) ", 20000) + repeat("#end ", 20000),
      "#declare A = " + repeat("-", 100000) + "1;",
      "#declare A = " + repeat("!", 100000) + "1;",
      "#declare A = " + repeat("<", 100000) + "1" + repeat(",1,1>", 100000) + ";",
      "#declare A = " + repeat("1?", 100000) + "1" + repeat(":1", 100000) + ";",
      "#declare M = " + repeat("material { ", 20000) + repeat("} ", 20000),
      repeat("object { ", 20000) + repeat("} ", 20000),
      "#declare A = " + repeat("sqrt(", 20000) + "1" + repeat(")", 20000) + ";",
  };
  for (const std::string& input : inputs) {
    double seconds = 0;
    EXPECT_EQ(first_error(input, &seconds), kTooDeep) << input.substr(0, 40);
    EXPECT_LT(seconds, 60.0) << input.substr(0, 40);  // a guard against a hang, not a timing: ASan is slower
  }
}

TEST(Hostile, VectorsReReadPerLevelStopAtTheBacktrackingBudget) {
  // `(<(<...,1,1>+1),1,1>+1)`: each vector followed by '+' is read twice (a lone vector first), so 20 levels in
  // 200 bytes took 49 s (2^20 readings). Expect the budget (64 readings a byte) to stop it at once, and 5 levels
  // to parse.
  const auto nested = [](int n) { return "#declare A = " + repeat("(<", n) + "1" + repeat(",1,1>+1)", n) + ";\n"; };
  double seconds = 0;
  EXPECT_EQ(first_error(nested(30), &seconds),
            "vectors followed by an operator are nested too deeply here to parse in reasonable time; declare the "
            "inner vectors first");
  EXPECT_LT(seconds, 120.0);  // a guard against the hang (30 levels took hours), not a timing: ASan is slower
  EXPECT_EQ(first_error(nested(5)), "expected a number for a vector component, found a vector");
}

TEST(Hostile, MacrosCannotStackDeeperThanTheEvaluationLimit) {
  // Expect 5 macro levels of 250 unary '-' each (1250 levels, the file's text within its 256) to stop at 1024.
  std::string text = "#macro M(N)\n#if (N > 0)\n" + repeat("- ", 250) + "M(N - 1)" +
                     "\n#else\n0\n#end\n#end\n#declare A = M(5);\n";
  std::string errors = errors_of(kCameraAndLight + text);
  const std::string first = errors.substr(0, errors.find('\n'));
  const std::string tail = " levels, counting the macro calls and include files that lead here (at most 1024, and half "
                           "the stack)";
  // A build with larger frames (AddressSanitizer) reaches half the stack first, a few levels earlier.
  if (first.find(": 1025 levels") == std::string::npos) {
    EXPECT_EQ(first.rfind("t.scene:5:", 0), 0u) << first;
    EXPECT_NE(first.find("error: nested too deeply: "), std::string::npos) << first;
    EXPECT_EQ(first.substr(first.size() - tail.size()), tail) << first;
  } else {
    EXPECT_EQ(first, "t.scene:5:39: error: nested too deeply: 1025" + tail);
  }
  EXPECT_NE(errors.find("t.scene:10:14: note: in macro 'M' called from here"), std::string::npos) << errors;
}

TEST(Hostile, ObjectsNestedThroughMacrosStopBeforeTheStackEnds) {
  // Expect 5 macro levels of 250 nested unions (1250 object levels; 1024 need 1 to 2 MB of stack in the release
  // build, more under the sanitizers) to stop with the nesting error, never a stack overflow.
  const std::string text = "#macro U(N) #if (N > 0) " + repeat("union { ", 250) + "U(N - 1)" + repeat(" }", 250) +
                           " #else box { 0, 1 } #end #end\nU(5)\n";
  const std::string error = first_error(text);
  EXPECT_EQ(error.substr(0, error.find(':')), "nested too deeply");
  EXPECT_NE(error.find("levels, counting the macro calls and include files that lead here (at most 1024, and half "
                       "the stack)"),
            std::string::npos)
      << error;
}

TEST(Hostile, GrowingAStringInALoopStopsAtTheByteBudget) {
  // Expect the quadratic copy of `S = S + "x"` (3e5 rounds took 20 s) to stop at 2^31 bytes, in a few seconds.
  double seconds = 0;
  EXPECT_EQ(first_error("#declare S = \"\";\n#while (true) #declare S = S + \"x\"; #end\n", &seconds),
            "strings built or copied hold more than 2147483648 bytes in all; stopping (a string grown in a loop?)");
  EXPECT_LT(seconds, 120.0);  // a hang guard, not a timing (AddressSanitizer builds are several times slower)
}

TEST(Hostile, ALoopAroundDebugKeepsAThousandMessages) {
  // Expect a #debug in a loop to keep 1000 notes and one saying the rest are dropped (a fuzzer input kept one a
  // round of an endless loop, 10^7 within the loop budget: 96 s and gigabytes; now 3 s).
  ParseResult r = parse_string(kCameraAndLight + "#for (I, 1, 5000) #debug \"round\" #end\n", "t.scene");
  std::size_t notes = 0;
  std::string last_note, error;
  for (const auto& d : r.diagnostics.items) {
    if (d.severity == scene::Severity::note) ++notes, last_note = d.message;
    if (d.severity == scene::Severity::error && error.empty()) error = d.message;
  }
  EXPECT_EQ(notes, 1001u);
  EXPECT_EQ(last_note, "more than 1000 messages or 1048576 bytes of them (#debug, #warning, warnings); the rest are not shown");
  EXPECT_EQ(error, "");
  // A long message spends the byte budget: two messages of 512 KiB fit, the third is replaced by the note.
  ParseResult big = parse_string(kCameraAndLight + "#declare S = \"x\"; #for (K, 1, 19) #declare S = S + S; #end\n"
                                 "#debug S #debug S #debug S\n", "t.scene");
  ASSERT_EQ(big.diagnostics.items.size(), 3u) << big.diagnostics.format_all().substr(0, 300);
  EXPECT_EQ(big.diagnostics.items[2].message.rfind("more than 1000 messages", 0), 0u);
}

TEST(Hostile, ADoublyRecursiveMacroStopsAtTheCallBudget) {
  // Expect Fib(40) (3e8 calls below the nesting limit, 14 minutes) to stop after 10^6 calls.
  double seconds = 0;
  EXPECT_EQ(first_error("#macro Fib(N) #if (N < 2) N #else Fib(N - 1) + Fib(N - 2) #end #end\n"
                        "#declare F = Fib(40);\n",
                        &seconds),
            "more than 1000000 macro calls in all; stopping (a macro that calls itself twice?)");
  EXPECT_LT(seconds, 240.0);  // a hang guard (14 minutes before), not a timing: 24 s under AddressSanitizer
}

TEST(Hostile, DoublingAnObjectStopsAtTheTriangleBudget) {
  // Expect `O = union { O O }` in a loop (2^n triangles in memory) to stop at 2^26 triangles made or copied.
  EXPECT_EQ(first_error("#declare O = sphere { 0, 1 subdivisions 7 }\n"
                        "#while (true) #declare O = union { O O } #end\n"),
            "objects made or copied hold more than 67108864 triangles in all; stopping (an object doubled in a loop?)");
}

TEST(Hostile, APolygonHasAtMost4096Points) {
  std::string points;
  for (int i = 0; i <= 4096; ++i) points += "<" + std::to_string(i) + ", " + std::to_string(i % 7) + ", 0>, ";
  EXPECT_EQ(first_error("polygon { " + points + "<0, 0, 0> }\n"),
            "a polygon has at most 4096 points (use a mesh)");
}

TEST(Hostile, EmittedPowerBeyondFloatIsRefusedAtTheEmitter) {
  // Expect the issue's scene (pi * 1e28 * 4e10 = 1.3e39, past float) to be refused at the polygon, in double.
  const std::string text =
      "camera { location <0, 1.2e5, -1.9e5> look_at <0, 0.6e5, 0> fov 60 }\n"
      "settings { image { width 32 height 24 } gather { samples 16 } }\n"
      "box { <-2e5, 0, -2e5>, <2e5, 2.5e5, 2e5> material { diffuse 0.95 } double_sided }\n"
      "polygon { <-1e5, 2.49e5, -1e5>, <1e5, 2.49e5, -1e5>, <1e5, 2.49e5, 1e5>, <-1e5, 2.49e5, 1e5> "
      "material { emission 1e28 } }\n";
  EXPECT_EQ(errors_of(text),
            "t.scene:4:1: error: this object emits pi * L_e * A = 1.25664e+39 (emission 1e+28 over an area of 4e+10), "
            "more than 1e+34; lower its emission or its size\n"
            "  " + text.substr(text.find("polygon"), text.size() - text.find("polygon") - 1) + "\n  ^\n");
  // Many emitters that each pass add up: the sum is checked too.
  EXPECT_EQ(first_error("#for (I, 1, 20) box { <I * 10, 0, 0>, <I * 10 + 1e5, 1e5, 1e5> material { emission 1e22 } } "
                        "#end\n"),
            "the emitters up to this one emit pi * L_e * A = 1.13097e+34 in all, more than 1e+34; lower their "
            "emission or size");
}

class SceneFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = std::filesystem::temp_directory_path() / ("thrifty-hostile-" + std::to_string(::getpid()));
    std::filesystem::create_directories(folder_);
  }
  void TearDown() override { std::filesystem::remove_all(folder_); }
  std::string path(const std::string& name) const { return (folder_ / name).string(); }
  std::filesystem::path folder_;
};

TEST_F(SceneFiles, DevicesAndFoldersAreRefusedNamingWhatTheyAre) {
  EXPECT_EQ(parse_file("/dev/zero").diagnostics.format_all(),
            "/dev/zero: error: cannot read scene file: it is a character device, not a regular file or a pipe\n");
  EXPECT_EQ(parse_file(folder_.string()).diagnostics.format_all(),
            folder_.string() + ": error: cannot read scene file: it is a folder\n");
  EXPECT_EQ(errors_of(kCameraAndLight + "#include \"/dev/zero\"\n"),
            "t.scene:3:1: error: cannot read include file '/dev/zero': it is a character device, not a regular file or "
            "a pipe\n  #include \"/dev/zero\"\n  ^\n");
}

TEST_F(SceneFiles, AFileLargerThan16MiBIsRefused) {
  const std::string big = path("big.scene");
  std::ofstream(big) << std::string((std::size_t(1) << 24) + 1, ' ');
  EXPECT_EQ(parse_file(big).diagnostics.format_all(),
            big + ": error: cannot read scene file: it is larger than 16777216 bytes, the most thrifty reads from one "
                  "file\n");
}

TEST_F(SceneFiles, AnEndlessPipeIsRefusedAtTheSizeLimit) {
  // Expect `yes | thrifty check /dev/stdin` to stop reading at 16 MiB, not to grow until the OOM killer comes.
  const std::string fifo = path("endless.scene");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::signal(SIGPIPE, SIG_IGN);
  std::thread writer([&] {
    const int fd = ::open(fifo.c_str(), O_WRONLY);
    const std::string line(4096, 'y');
    while (::write(fd, line.data(), line.size()) > 0) {
    }
    ::close(fd);
  });
  ParseResult r = parse_file(fifo);
  writer.join();
  EXPECT_EQ(r.diagnostics.format_all(),
            fifo + ": error: cannot read scene file: it is larger than 16777216 bytes, the most thrifty reads from one "
                   "file\n");
}

TEST_F(SceneFiles, AByteOrderMarkIsSkipped) {
  const std::string file = path("bom.scene");
  std::ofstream(file) << "\xEF\xBB\xBF" << kCameraAndLight << "box { 0, 1 }\n";
  ParseResult r = parse_file(file);
  EXPECT_TRUE(r.ok()) << r.diagnostics.format_all();
  EXPECT_EQ(r.scene.meshes.size(), 2u);
}

TEST_F(SceneFiles, ACancelledParseStopsAndSaysSo) {
  // Expect a parse whose progress is cancelled to stop at once with `interrupted` and no error diagnostic.
  scene::Progress progress;
  progress.cancel();
  ParseOptions options;
  options.progress = &progress;
  ParseResult r = parse_string(kCameraAndLight + "#while (true) #end\n", "t.scene", options);
  EXPECT_TRUE(r.interrupted);
  EXPECT_FALSE(r.ok());
  EXPECT_FALSE(r.diagnostics.has_errors());
}

TEST(Hostile, DeclaredNamesAreCheckedLikeDeclare) {
  EXPECT_EQ(declared_name_error("Width"), std::nullopt);
  EXPECT_EQ(declared_name_error("_a1"), std::nullopt);
  EXPECT_EQ(*declared_name_error("pi"), "'pi' is a reserved word and cannot be declared");
  EXPECT_EQ(*declared_name_error("box"), "'box' is a reserved word and cannot be declared");
  EXPECT_EQ(*declared_name_error("1abc"), "'1abc' is not a name (a letter or '_', then letters, digits and '_')");
  EXPECT_EQ(*declared_name_error("a-b"), "'a-b' is not a name (a letter or '_', then letters, digits and '_')");
  EXPECT_EQ(*declared_name_error("Q "), "'Q ' is not a name (a letter or '_', then letters, digits and '_')");
}

}  // namespace
}  // namespace thrifty::lang
