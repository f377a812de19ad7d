// Inputs that once crashed, hung, tripped a sanitizer or gave a wrong result: each must now give a clean result.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "lang/parse.h"
#include "lang/shapes.h"
#include "solver/solution_file.h"

namespace thrifty::lang {
namespace {

namespace fs = std::filesystem;

const fs::path kRegressions = fs::path(THRIFTY_SOURCE_DIR) / "tests" / "fuzz" / "regressions";

const std::string kCameraAndLight =
    "camera { location -5*z look_at 0 }\ntriangle { 0, x, y material { emission 1 } }\n";

std::string read_all(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The saved fuzzer inputs whose names end in `suffix`, sorted.
std::vector<fs::path> saved_inputs(const std::string& suffix) {
  std::vector<fs::path> out;
  for (const auto& entry : fs::directory_iterator(kRegressions))
    if (entry.path().string().ends_with(suffix)) out.push_back(entry.path());
  std::sort(out.begin(), out.end());
  return out;
}

// Every saved scene-parser input parses without crashing; a failed parse names its error. Inputs saved for a
// timeout take seconds to reach the parse-wide budgets, so they run as `fuzz_timeout.*` tests (label slow).
TEST(FuzzRegressions, SavedSceneInputsGiveCleanResults) {
  for (const fs::path& path : saved_inputs(".scene")) {
    if (path.filename().string().find("-timeout-") != std::string::npos) continue;
    const ParseResult r = parse_string(read_all(path), "/nonexistent-fuzz-dir/fuzz.scene");
    if (!r.ok()) EXPECT_NE(r.diagnostics.format_all().find(": error: "), std::string::npos) << path;
  }
}

// Every saved mesh-file input loads, as .obj and as .ply, to triangles or an error naming the file.
TEST(FuzzRegressions, SavedMeshInputsGiveCleanResults) {
  const fs::path folder = fs::temp_directory_path() / "thrifty_fuzz_regressions";
  fs::create_directories(folder);
  for (const fs::path& path : saved_inputs(".mesh"))
    for (const char* extension : {".obj", ".ply"}) {
      const fs::path copy = folder / ("input" + std::string(extension));
      fs::copy_file(path, copy, fs::copy_options::overwrite_existing);
      const ShapeResult r = load_mesh_file(copy.string());
      if (r.error) EXPECT_NE(r.error->find(copy.string()), std::string::npos) << path << ": " << *r.error;
    }
  fs::remove_all(folder);
}

// Emission that overflows single precision (1e39 becomes infinity) is refused, not rendered black.
TEST(FuzzRegressions, OverflowingEmissionIsRefused) {
  const ParseResult r = parse_string(kCameraAndLight + "box { 0, 1 material { emission 1e39 } }", "t.scene");
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.diagnostics.format_all().find("t.scene:3:32: error: emission must be at most 1e30"), std::string::npos)
      << r.diagnostics.format_all();
  EXPECT_TRUE(parse_string(kCameraAndLight + "box { 0, 1 material { emission 1e30 } }", "t.scene").ok());
}

// A shape's non-fatal notes (zero-area mesh faces dropped) reach the diagnostics as warnings at the shape.
TEST(FuzzRegressions, DroppedMeshFacesAreReported) {
  const ParseResult r = parse_string(kCameraAndLight +
                                         "mesh { vertex_vectors { 4, 0, x, y, 2*x } face_indices { 2, <0, 1, 2>,"
                                         " <0, 1, 3> } }",
                                     "t.scene");
  ASSERT_TRUE(r.ok()) << r.diagnostics.format_all();
  EXPECT_NE(r.diagnostics.format_all().find("t.scene:3:1: warning: dropped 1 zero-area face (first: face 1)"),
            std::string::npos)
      << r.diagnostics.format_all();
}

// The solution-file seeds decode; every saved solution-reader input decodes or is refused with a reason.
TEST(FuzzRegressions, SavedSolutionInputsGiveCleanResults) {
  std::vector<fs::path> seeds;
  for (const auto& e : fs::directory_iterator(kRegressions.parent_path() / "corpus" / "solution"))
    seeds.push_back(e.path());
  ASSERT_FALSE(seeds.empty());
  for (const fs::path& path : seeds) {
    std::string text = read_all(path);
    std::vector<std::uint8_t> bytes(text.begin(), text.end());
    solver::DecodedSolution d = solver::decode_solution(bytes);
    EXPECT_TRUE(d.ok()) << path << ": " << d.error;
  }
  for (const fs::path& path : saved_inputs(".sol")) {
    std::string text = read_all(path);
    std::vector<std::uint8_t> bytes(text.begin(), text.end());
    solver::DecodedSolution d = solver::decode_solution(bytes);
    if (!d.ok()) EXPECT_FALSE(d.error.empty()) << path;
  }
}

}  // namespace
}  // namespace thrifty::lang
