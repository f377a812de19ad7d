#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "lang_test_util.h"

namespace thrifty::lang {
namespace {

using testing::parse_snippet;

namespace fs = std::filesystem;

// A fresh folder for files that include each other.
fs::path temp_folder(const std::string& name) {
  fs::path dir = fs::path(THRIFTY_BINARY_DIR) / "lang_test_files" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void write(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path) << text;
}

// #declare is global; #local stays inside the macro that made it.
TEST(Directives, DeclareAndLocalScopes) {
  ParseResult r = parse_snippet(
      "#declare A = 1;\n#macro M() #local A = 5; #declare B = A; #end\nM()\n#debug A\n#debug B\n");
  ASSERT_TRUE(r.ok()) << r.diagnostics.format_all();
  std::vector<std::string> notes;
  for (const auto& d : r.diagnostics.items)
    if (d.severity == scene::Severity::note) notes.push_back(d.message);
  EXPECT_EQ(notes, (std::vector<std::string>{"1", "5"}));
}

// #if takes the first true branch, else #else; conditions may be numbers or booleans.
TEST(Directives, IfElseifElse) {
  ParseResult r = parse_snippet("#if (0) #debug \"a\" #elseif (1 > 0) #debug \"b\" #else #debug \"c\" #end\n"
                                "#if (false) #debug \"d\" #else #debug \"e\" #end\n#if (1) #end");
  ASSERT_TRUE(r.ok()) << r.diagnostics.format_all();
  ASSERT_EQ(r.diagnostics.items.size(), 2u);
  EXPECT_EQ(r.diagnostics.items[0].message, "b");
  EXPECT_EQ(r.diagnostics.items[1].message, "e");
}

// #while repeats while its condition holds; #for includes its end and honours the step's sign.
TEST(Directives, Loops) {
  auto run = [](const std::string& text) {
    ParseResult r = parse_snippet(text);
    std::string out;
    for (const auto& d : r.diagnostics.items) out += d.message + " ";
    return out;
  };
  EXPECT_EQ(run("#declare I = 0; #while (I < 3) #debug I #declare I = I + 1; #end"), "0 1 2 ");
  EXPECT_EQ(run("#for (I, 1, 3) #debug I #end"), "1 2 3 ");
  EXPECT_EQ(run("#for (I, 0, 1, 0.25) #debug I #end"), "0 0.25 0.5 0.75 1 ");
  EXPECT_EQ(run("#for (I, 3, 1, -1) #debug I #end"), "3 2 1 ");
  EXPECT_EQ(run("#for (I, 3, 1) #debug I #end"), "");
  ParseResult boxes = parse_snippet("#for (I, 1, 4) box { 0, 1 translate I * x } #end");
  EXPECT_EQ(boxes.scene.meshes.size(), 5u);
}

// A macro expands in place (objects, modifiers) or gives a value inside an expression.
TEST(Directives, Macros) {
  ParseResult r = parse_snippet(
      "#macro Pair(P, S) box { P, P + S } box { -P, -P + S } #end\n"
      "#macro Up(D) translate D * y #end\n"
      "#macro Twice(V) (2 * V) #end\n"
      "Pair(<1, 0, 0>, 1)\nsphere { 0, Twice(0.5) Up(Twice(3)) }\n");
  ASSERT_TRUE(r.ok()) << r.diagnostics.format_all();
  ASSERT_EQ(r.scene.meshes.size(), 4u);
  const scene::Mesh& ball = r.scene.meshes[3];
  float top = -1e9f;
  for (const glm::vec3& p : ball.positions) top = std::max(top, p.y);
  EXPECT_NEAR(top, 7.0f, 1e-4);
  // A mesh made inside a macro remembers the call.
  const scene::Mesh& box = r.scene.meshes[1];
  EXPECT_EQ(box.where.position.line, 3u);
  ASSERT_EQ(box.where.chain.size(), 1u);
  EXPECT_EQ(box.where.chain[0].kind, scene::SourceFrame::Kind::macro_call);
  EXPECT_EQ(box.where.chain[0].macro, "Pair");
  EXPECT_EQ(box.where.chain[0].position.line, 6u);
}

// A recursive macro works until its own condition stops it.
TEST(Directives, RecursiveMacroValue) {
  ParseResult r = parse_snippet("#macro F(N) #if (N <= 1) 1 #else N * F(N - 1) #end #end\n#debug F(5)");
  ASSERT_TRUE(r.ok()) << r.diagnostics.format_all();
  EXPECT_EQ(r.diagnostics.items.back().message, "120");
}

// #include reads a file next to the including one, then from -I folders; #local stays in the file.
TEST(Directives, IncludeFiles) {
  fs::path dir = temp_folder("include");
  write(dir / "main.scene", "camera { location -5*z look_at 0 }\n#include \"parts/a.inc\"\n"
                            "#include \"b.inc\"\nobject { Part }\n#debug Kept\n");
  write(dir / "parts/a.inc", "#local Hidden = 1;\n#declare Kept = 2;\n"
                             "#declare Part = box { 0, 1 material { emission 1 } }\nbox { 0, 1 }\n");
  write(dir / "lib/b.inc", "sphere { 0, 1 }\n");
  ParseOptions options;
  options.include_dirs = {(dir / "lib").string()};
  ParseResult r = parse_file((dir / "main.scene").string(), options);
  ASSERT_TRUE(r.ok()) << r.diagnostics.format_all();
  ASSERT_EQ(r.scene.meshes.size(), 3u);
  const scene::Mesh& inner = r.scene.meshes[0];
  EXPECT_EQ(inner.where.position.file, (dir / "parts/a.inc").string());
  EXPECT_EQ(inner.where.position.line, 4u);
  ASSERT_EQ(inner.where.chain.size(), 1u);
  EXPECT_EQ(inner.where.chain[0].kind, scene::SourceFrame::Kind::included_from);
  EXPECT_EQ(inner.where.chain[0].position.line, 2u);
  EXPECT_EQ(r.scene.meshes[1].where.position.file, (dir / "lib/b.inc").string());
  EXPECT_EQ(r.diagnostics.items.back().message, "2");
  ParseResult hidden = parse_string("#include \"" + (dir / "parts/a.inc").string() + "\"\n#debug Hidden",
                                    "t.scene");
  EXPECT_NE(hidden.diagnostics.format_all().find("unknown identifier 'Hidden'"), std::string::npos);
}

// -D Name=value acts as #declare before the file; the value is an expression.
TEST(Directives, CommandLineDefines) {
  ParseOptions options;
  options.defines = {{"N", "2 + 1"}, {"Label", "\"abc\""}};
  ParseResult r = parse_snippet("#debug N * 2\n#debug Label", options);
  ASSERT_TRUE(r.ok()) << r.diagnostics.format_all();
  EXPECT_EQ(r.diagnostics.items[0].message, "6");
  EXPECT_EQ(r.diagnostics.items[1].message, "abc");
}

// #debug is a note and #warning a warning, each at its line; neither stops the parse.
TEST(Directives, DebugAndWarning) {
  ParseResult r = parse_snippet("#debug \"hello\"\n#warning \"careful\"\n");
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(r.diagnostics.items.size(), 2u);
  EXPECT_EQ(scene::format(r.diagnostics.items[0]), "t.scene:3:1: note: hello\n  #debug \"hello\"\n  ^\n");
  EXPECT_EQ(scene::format(r.diagnostics.items[1]), "t.scene:4:1: warning: careful\n  #warning \"careful\"\n  ^\n");
}

}  // namespace
}  // namespace thrifty::lang
