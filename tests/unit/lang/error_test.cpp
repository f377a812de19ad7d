#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "lang/parse.h"

namespace thrifty::lang {
namespace {

namespace fs = std::filesystem;

// Every case starts with a camera and a light, so only the mistake under test is reported.
const std::string kPrefix =
    "camera { location -5*z look_at 0 }\n"
    "triangle { 0, x, y material { emission 1 } }\n";

std::string errors_of(const std::string& text, const ParseOptions& options = {}) {
  return parse_string(kPrefix + text, "t.scene", options).diagnostics.format_all();
}

// Unexpected character: one exact diagnostic.
TEST(Errors, UnexpectedCharacter) {
  EXPECT_EQ(errors_of(R"txt(box { 0, 1 } @)txt"),
            R"txt(t.scene:3:14: error: unexpected character '@'
  box { 0, 1 } @
               ^
)txt");
}

// A string without its closing quote: one exact diagnostic.
TEST(Errors, UnterminatedString) {
  EXPECT_EQ(errors_of(R"txt(#declare S = "abc
)txt"),
            R"txt(t.scene:3:14: error: unterminated string
  #declare S = "abc
               ^
)txt");
}

// A block comment that never ends: one exact diagnostic.
TEST(Errors, UnterminatedComment) {
  EXPECT_EQ(errors_of(R"txt(/* open
)txt"),
            R"txt(t.scene:3:1: error: unterminated comment
  /* open
  ^
)txt");
}

// A block without its closing brace: one exact diagnostic.
TEST(Errors, MissingBrace) {
  EXPECT_EQ(errors_of(R"txt(sphere { <0,0,0>, 1
)txt"),
            R"txt(t.scene:3:8: error: missing '}' for this '{'
  sphere { <0,0,0>, 1
         ^
)txt");
}

// A vector without its closing '>': one exact diagnostic.
TEST(Errors, MissingAngle) {
  EXPECT_EQ(errors_of(R"txt(#declare V = <1, 2, 3;)txt"),
            R"txt(t.scene:3:22: error: missing '>' to close the vector
  #declare V = <1, 2, 3;
                       ^
)txt");
}

// Commas between arguments are optional, as in POV-Ray: a box without one parses, a missing corner does not.
TEST(Errors, OptionalCommaThenMissingArgument) {
  EXPECT_EQ(errors_of(R"txt(box { <0,0,0> <1,1,1> })txt"), "");
  EXPECT_EQ(errors_of(R"txt(box { <0,0,0> })txt"),
            R"txt(t.scene:3:15: error: missing the box's second corner before '}'
  box { <0,0,0> }
                ^
)txt");
}

// Vector components without commas: '1 -2' subtracts, so the vector is one component short.
TEST(Errors, VectorWithoutCommasSubtracts) {
  EXPECT_EQ(errors_of(R"txt(#declare V = <1 -2 3>;)txt"),
            R"txt(t.scene:3:14: error: expected 3 components in the vector, found 2 (without a comma, '1 -2' subtracts: write <1, -2, 3>)
  #declare V = <1 -2 3>;
               ^
)txt");
}

// A declared number without ';': one exact diagnostic.
TEST(Errors, MissingSemicolon) {
  EXPECT_EQ(errors_of(R"txt(#declare A = 1
box { 0, 1 })txt"),
            R"txt(t.scene:4:1: error: missing ';' after the declared value
  box { 0, 1 }
  ^
)txt");
}

// A misspelt object keyword, with the nearest word: one exact diagnostic.
TEST(Errors, UnknownKeyword) {
  EXPECT_EQ(errors_of(R"txt(boz { 0, 1 })txt"),
            R"txt(t.scene:3:1: error: unknown identifier 'boz'; did you mean 'box'?
  boz { 0, 1 }
  ^
)txt");
}

// A misspelt modifier, with the nearest word: one exact diagnostic.
TEST(Errors, UnknownModifier) {
  EXPECT_EQ(errors_of(R"txt(box { 0, 1 tranlate x })txt"),
            R"txt(t.scene:3:12: error: unknown identifier 'tranlate'; did you mean 'translate'?
  box { 0, 1 tranlate x }
             ^
)txt");
}

// A misspelt declared name, with the nearest name: one exact diagnostic.
TEST(Errors, UnknownIdentifier) {
  EXPECT_EQ(errors_of(R"txt(#declare Width = 2;
box { 0, Widht })txt"),
            R"txt(t.scene:4:10: error: unknown identifier 'Widht'; did you mean 'Width'?
  box { 0, Widht }
           ^
)txt");
}

// A misspelt directive: one exact diagnostic.
TEST(Errors, UnknownDirective) {
  EXPECT_EQ(errors_of(R"txt(#delcare A = 1;)txt"),
            R"txt(t.scene:3:1: error: unknown directive '#delcare'
  #delcare A = 1;
  ^
)txt");
}

// A shape option on the wrong shape: one exact diagnostic.
TEST(Errors, MisplacedWord) {
  EXPECT_EQ(errors_of(R"txt(sphere { 0, 1 segments 3 })txt"),
            R"txt(t.scene:3:15: error: 'segments' is not allowed in a sphere
  sphere { 0, 1 segments 3 }
                ^
)txt");
}

// A string where a vector is expected: one exact diagnostic.
TEST(Errors, WrongValueType) {
  EXPECT_EQ(errors_of(R"txt(sphere { 0, 1 translate "up" })txt"),
            R"txt(t.scene:3:25: error: expected a vector for the translation, found a string
  sphere { 0, 1 translate "up" }
                          ^
)txt");
}

// A number where a material is expected: one exact diagnostic.
TEST(Errors, WrongMaterialType) {
  EXPECT_EQ(errors_of(R"txt(#declare M = 3;
box { 0, 1 material M })txt"),
            R"txt(t.scene:4:21: error: expected a material, found a number
  box { 0, 1 material M }
                      ^
)txt");
}

// A diffuse reflectance of 1: one exact diagnostic.
TEST(Errors, ReflectanceOne) {
  EXPECT_EQ(errors_of(R"txt(sphere { 0, 1 material { diffuse rgb <1, 0.5, 0.5> } })txt"),
            R"txt(t.scene:3:34: error: diffuse reflectance must be in [0, 1) in each channel, found <1, 0.5, 0.5>
  sphere { 0, 1 material { diffuse rgb <1, 0.5, 0.5> } }
                                   ^
)txt");
}

// A negative diffuse reflectance: one exact diagnostic.
TEST(Errors, ReflectanceNegative) {
  EXPECT_EQ(errors_of(R"txt(sphere { 0, 1 material { diffuse -0.1 } })txt"),
            R"txt(t.scene:3:34: error: diffuse reflectance must be in [0, 1) in each channel, found <-0.1, -0.1, -0.1>
  sphere { 0, 1 material { diffuse -0.1 } }
                                   ^
)txt");
}

// A negative emission: one exact diagnostic.
TEST(Errors, NegativeEmission) {
  EXPECT_EQ(errors_of(R"txt(sphere { 0, 1 material { emission rgb <-1, 0, 0> } })txt"),
            R"txt(t.scene:3:35: error: emission must not be negative, found <-1, 0, 0>
  sphere { 0, 1 material { emission rgb <-1, 0, 0> } }
                                    ^
)txt");
}

// A polygon with collinear points: one exact diagnostic.
TEST(Errors, DegeneratePolygon) {
  EXPECT_EQ(errors_of(R"txt(polygon { <0,0,0>, <1,0,0>, <2,0,0> })txt"),
            R"txt(t.scene:3:1: error: polygon is degenerate (zero area)
  polygon { <0,0,0>, <1,0,0>, <2,0,0> }
  ^
)txt");
}

// A polygon whose last point leaves the plane: one exact diagnostic.
TEST(Errors, NonPlanarPolygon) {
  EXPECT_EQ(errors_of(R"txt(polygon { <0,0,0>, <1,0,0>, <1,1,0>, <0,1,1> })txt"),
            R"txt(t.scene:3:1: error: polygon is not planar: vertex 4 lies 1 units off the plane of the others
  polygon { <0,0,0>, <1,0,0>, <1,1,0>, <0,1,1> }
  ^
)txt");
}

// A polygon with two points: one exact diagnostic.
TEST(Errors, TooFewPolygonPoints) {
  EXPECT_EQ(errors_of(R"txt(polygon { <0,0,0>, <1,0,0> })txt"),
            R"txt(t.scene:3:11: error: a polygon needs at least 3 points, found 2
  polygon { <0,0,0>, <1,0,0> }
            ^
)txt");
}

// 1/0: one exact diagnostic.
TEST(Errors, DivisionByZero) {
  EXPECT_EQ(errors_of(R"txt(#declare A = 1/0;)txt"),
            R"txt(t.scene:3:15: error: division by zero
  #declare A = 1/0;
                ^
)txt");
}

// Sqrt(-1): one exact diagnostic.
TEST(Errors, SqrtOfNegative) {
  EXPECT_EQ(errors_of(R"txt(#declare A = sqrt(-1);)txt"),
            R"txt(t.scene:3:14: error: sqrt(-1) is not a finite number
  #declare A = sqrt(-1);
               ^
)txt");
}

// 1e999: one exact diagnostic.
TEST(Errors, NumberOutOfRange) {
  EXPECT_EQ(errors_of(R"txt(#declare A = 1e999;)txt"),
            R"txt(t.scene:3:14: error: number out of range: 1e999
  #declare A = 1e999;
               ^
)txt");
}

// A face index past the last vertex: one exact diagnostic.
TEST(Errors, BadMeshIndex) {
  EXPECT_EQ(errors_of(R"txt(mesh { vertex_vectors { 3, <0,0,0>, <1,0,0>, <0,1,0> }
       face_indices { 1, <0,1,3> } })txt"),
            R"txt(t.scene:4:26: error: face 0 has index 3, but the vertices are numbered 0 to 2
         face_indices { 1, <0,1,3> } }
                           ^
)txt");
}

// A vertex count that disagrees with the list: one exact diagnostic.
TEST(Errors, BadMeshCount) {
  EXPECT_EQ(errors_of(R"txt(mesh { vertex_vectors { 4, <0,0,0>, <1,0,0>, <0,1,0> }
       face_indices { 1, <0,1,2> } })txt"),
            R"txt(t.scene:3:25: error: vertex_vectors says 4 but lists 3
  mesh { vertex_vectors { 4, <0,0,0>, <1,0,0>, <0,1,0> }
                          ^
)txt");
}

// An include file that does not exist: one exact diagnostic.
TEST(Errors, MissingInclude) {
  EXPECT_EQ(errors_of(R"txt(#include "missing.inc")txt"),
            R"txt(t.scene:3:1: error: cannot find include file 'missing.inc' (searched the including file's folder, thrifty's standard includes and POV-Ray's include folder)
  #include "missing.inc"
  ^
)txt");
}

// A mesh file that does not exist: one exact diagnostic.
TEST(Errors, MissingMeshFile) {
  EXPECT_EQ(errors_of(R"txt(mesh { file "missing.obj" })txt"),
            R"txt(t.scene:3:13: error: cannot find mesh file 'missing.obj' (searched the scene file's folder)
  mesh { file "missing.obj" }
              ^
)txt");
}

// A #while whose condition stays true: one exact diagnostic.
TEST(Errors, EndlessWhile) {
  EXPECT_EQ(errors_of(R"txt(#while (1) #end)txt"),
            R"txt(t.scene:3:1: error: loop ran 10000000 times; stopping (is its condition ever false?)
  #while (1) #end
  ^
)txt");
}

// #error stops with its text: one exact diagnostic.
TEST(Errors, ErrorDirective) {
  EXPECT_EQ(errors_of(R"txt(#error "stop here")txt"),
            R"txt(t.scene:3:1: error: stop here
  #error "stop here"
  ^
)txt");
}

// A macro called with too many arguments: one exact diagnostic.
TEST(Errors, MacroArguments) {
  EXPECT_EQ(errors_of(R"txt(#macro M(A) box { A, 1 } #end
M(1, 2))txt"),
            R"txt(t.scene:4:1: error: macro 'M' takes 1 argument, 2 given
  M(1, 2)
  ^
)txt");
}

// An error inside a macro names the call: one exact diagnostic.
TEST(Errors, ErrorInsideMacro) {
  EXPECT_EQ(errors_of(R"txt(#macro M(R) sphere { 0, R } #end
M(-1))txt"),
            R"txt(t.scene:3:25: error: the sphere's radius must be positive, found -1
  #macro M(R) sphere { 0, R } #end
                          ^
t.scene:4:1: note: in macro 'M' called from here
)txt");
}

// A key followed by a negative number: one exact diagnostic.
TEST(Errors, NegativeSettingValue) {
  EXPECT_EQ(errors_of(R"txt(settings { gather { jnd -1 } })txt"),
            R"txt(t.scene:3:21: error: 'jnd -' reads as a subtraction; put a signed value in parentheses: jnd (-...)
  settings { gather { jnd -1 } }
                      ^
)txt");
}

// A misspelt setting, with the nearest key: one exact diagnostic.
TEST(Errors, UnknownSetting) {
  EXPECT_EQ(errors_of(R"txt(settings { gather { jn 1 } })txt"),
            R"txt(t.scene:3:21: error: unknown setting 'gather.jn'; did you mean 'gather.jnd'?
  settings { gather { jn 1 } }
                      ^
)txt");
}

// A setting value out of range: one exact diagnostic.
TEST(Errors, RefusedSetting) {
  EXPECT_EQ(errors_of(R"txt(variant "v" { image { width 0 } })txt"),
            R"txt(t.scene:3:29: error: setting 'image.width' expects an integer in [1, 16384]
  variant "v" { image { width 0 } }
                              ^
)txt");
}

// A word that is not one of the choices: one exact diagnostic.
TEST(Errors, RefusedChoice) {
  EXPECT_EQ(errors_of(R"txt(settings { gather { method fancy } })txt"),
            R"txt(t.scene:3:28: error: setting 'gather.method' expects one of thrifty | brute | radiosity | path
  settings { gather { method fancy } }
                             ^
)txt");
}

// Two cameras: one exact diagnostic.
TEST(Errors, SecondCamera) {
  EXPECT_EQ(errors_of(R"txt(camera { location -z look_at 0 })txt"),
            R"txt(t.scene:3:1: error: a second unnamed camera (the first is at t.scene:1); name the others: camera "side" { ... }
  camera { location -z look_at 0 }
  ^
)txt");
}

// Two cameras of one name, and a camera named 'all': exact diagnostics at the name.
TEST(Errors, NamedCameraTwiceOrAll) {
  EXPECT_EQ(errors_of(R"txt(camera "top" { location 5*y look_at 0 up z } camera "top" { location y look_at 0 up z })txt"),
            R"txt(t.scene:3:53: error: camera 'top' is defined twice (the first is at t.scene:3)
  camera "top" { location 5*y look_at 0 up z } camera "top" { location y look_at 0 up z }
                                                      ^
)txt");
  EXPECT_EQ(errors_of(R"txt(camera "all" { location y look_at 0 up z })txt"),
            R"txt(t.scene:3:8: error: a camera's name must not be empty or 'all'
  camera "all" { location y look_at 0 up z }
         ^
)txt");
}

// An #end without a directive: one exact diagnostic.
TEST(Errors, StrayEnd) {
  EXPECT_EQ(errors_of(R"txt(#end)txt"),
            R"txt(t.scene:3:1: error: '#end' without a matching #if, #ifdef, #ifndef, #switch, #while, #for or #macro
  #end
  ^
)txt");
}

// An #if without #end: one exact diagnostic.
TEST(Errors, MissingEnd) {
  EXPECT_EQ(errors_of(R"txt(#if (1)
box { 0, 1 }
)txt"),
            R"txt(t.scene:3:1: error: missing '#end' for this '#if'
  #if (1)
  ^
)txt");
}

// An emission too large for single precision to sum is refused.
TEST(Errors, HugeEmission) {
  EXPECT_EQ(errors_of("sphere { 0, 1 material { emission 1e31 } }"),
            "t.scene:3:35: error: emission must be at most 1e30, found <1e+31, 1e+31, 1e+31>\n"
            "  sphere { 0, 1 material { emission 1e31 } }\n"
            "                                    ^\n");
}

// A shape's non-fatal note (a dropped zero-area mesh face) is a warning at the object; the parse goes on.
TEST(Errors, ShapeWarning) {
  ParseResult r = parse_string(kPrefix + "mesh { vertex_vectors { 3, 0, x, y } face_indices { 2, <0,1,2>, <0,0,1> } }",
                               "t.scene");
  EXPECT_TRUE(r.ok());
  EXPECT_EQ(r.scene.meshes.back().triangle_count(), 1u);
  EXPECT_EQ(r.diagnostics.format_all(),
            "t.scene:3:1: warning: dropped 1 zero-area face (first: face 1)\n"
            "  mesh { vertex_vectors { 3, 0, x, y } face_indices { 2, <0,1,2>, <0,0,1> } }\n"
            "  ^\n");
}

// The whole-scene checks: no camera is an error, no emitter a warning, each at the file.
TEST(Errors, SceneChecks) {
  EXPECT_EQ(parse_string("box { 0, 1 material { emission 1 } }", "t.scene").diagnostics.format_all(),
            "t.scene: error: the scene has no camera\n");
  EXPECT_EQ(parse_string("camera { location -z look_at 0 }\nbox { 0, 1 }", "t.scene").diagnostics.format_all(),
            "t.scene: warning: no object emits light (no material has emission); the image will be black\n");
  ParseResult missing = parse_file("/nonexistent/none.scene");
  EXPECT_EQ(missing.diagnostics.format_all(),
            "/nonexistent/none.scene: error: cannot read scene file: No such file or directory\n");
}

// A macro that calls itself without end stops at the nesting limit, listing every call.
TEST(Errors, MacroRecursion) {
  std::string expected =
      "t.scene:3:13: error: macro calls nested deeper than 64 (does 'R' call itself without end?)\n"
      "  #macro R(N) R(N + 1) #end\n"
      "              ^\n";
  for (int i = 0; i < 63; ++i) expected += "t.scene:3:13: note: in macro 'R' called from here\n";
  expected += "t.scene:4:1: note: in macro 'R' called from here\n";
  EXPECT_EQ(errors_of("#macro R(N) R(N + 1) #end\nR(1)"), expected);
}

fs::path error_folder(const std::string& name) {
  fs::path dir = fs::path(THRIFTY_BINARY_DIR) / "lang_test_files" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// Errors inside an included file name the file and the #include line that led there.
TEST(Errors, InsideInclude) {
  fs::path dir = error_folder("include_errors");
  std::ofstream(dir / "main.scene") << kPrefix << "#include \"bad.inc\"\n";
  std::ofstream(dir / "bad.inc") << "box { 0, 1 }\nbox { 0, <1, 1> }\n";  // two components
  std::string main = (dir / "main.scene").string();
  std::string bad = (dir / "bad.inc").string();
  EXPECT_EQ(parse_file(main).diagnostics.format_all(),
            bad + ":2:10: error: expected 3 components in the vector, found 2 (without a comma, '1 -2' subtracts: "
                  "write <1, -2, 3>)\n  box { 0, <1, 1> }\n"
                  "           ^\n" + main + ":3:1: note: included from here\n");
  std::ofstream(dir / "bad.inc") << "box { 0, 1 }\nsphere { 0, \"r\" }\n";
  EXPECT_EQ(parse_file(main).diagnostics.format_all(),
            bad + ":2:13: error: expected a number for the sphere's radius, found a string\n"
                  "  sphere { 0, \"r\" }\n              ^\n" + main + ":3:1: note: included from here\n");
}

// A file that includes itself stops at the nesting limit.
TEST(Errors, IncludeRecursion) {
  fs::path dir = error_folder("include_recursion");
  std::ofstream(dir / "self.inc") << "#include \"self.inc\"\n";
  std::ofstream(dir / "main.scene") << kPrefix << "#include \"self.inc\"\n";
  std::string self = (dir / "self.inc").string();
  std::string expected = self + ":1:1: error: includes nested deeper than 64 files (does a file include itself?)\n"
                                "  #include \"self.inc\"\n  ^\n";
  for (int i = 0; i < 63; ++i) expected += self + ":1:1: note: included from here\n";
  expected += (dir / "main.scene").string() + ":3:1: note: included from here\n";
  EXPECT_EQ(parse_file((dir / "main.scene").string()).diagnostics.format_all(), expected);
}

// A -D value is an expression; its errors name the definition.
TEST(Errors, BadDefine) {
  ParseOptions options;
  options.defines = {{"N", "1 +"}};
  EXPECT_EQ(errors_of("", options), "-D N:1:4: error: expected a value after the operator\n  1 +\n     ^\n");
}

}  // namespace
}  // namespace thrifty::lang
