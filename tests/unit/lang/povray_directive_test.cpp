// POV-Ray's header and directives: #version, #ifdef / #ifndef / #undef, #switch, #default, the identifiers
// version, clock, image_width, image_height, optional commas, global_settings.
#include <gtest/gtest.h>

#include "lang_test_util.h"

namespace thrifty::lang {
namespace {

using testing::errors_of;
using testing::kCameraAndLight;
using testing::parse_snippet;
using testing::warnings_of;

// The messages of the notes (#debug) in order.
std::string notes_of(const ParseResult& r) { return testing::messages_of(r, scene::Severity::note, " "); }

// #version sets what `version` gives (3.7 before any #version); its ';' is optional as in old files.
TEST(PovDirectives, VersionIsRecorded) {
  ParseResult r = parse_snippet("#debug version\n#version 3.6;\n#debug version\n#version 3.5\n#debug version\n");
  ASSERT_TRUE(r.ok()) << r.diagnostics.format_all();
  EXPECT_EQ(notes_of(r), "3.7 3.6 3.5 ");
}

// The include-file idiom: save the version, set one, restore it.
TEST(PovDirectives, VersionSaveAndRestore) {
  ParseResult r = parse_snippet("#local Saved = version;\n#version 3.5;\n#version Saved;\n#debug version\n");
  ASSERT_TRUE(r.ok()) << r.diagnostics.format_all();
  EXPECT_EQ(notes_of(r), "3.7 ");
}

// #ifdef / #ifndef test whether a name (or macro) is declared; #undef forgets it.
TEST(PovDirectives, IfdefIfndefUndef) {
  ParseResult r = parse_snippet(
      "#ifndef (Colors_Inc_Temp) #declare Colors_Inc_Temp = 1; #debug \"first\" #end\n"
      "#ifndef (Colors_Inc_Temp) #debug \"again\" #else #debug \"skipped\" #end\n"
      "#ifdef (Colors_Inc_Temp) #debug \"defined\" #end\n"
      "#undef Colors_Inc_Temp\n"
      "#ifdef (Colors_Inc_Temp) #debug \"still\" #elseif (1) #debug \"gone\" #end\n"
      "#macro M() #end #ifdef (M) #debug \"macro\" #end\n");
  ASSERT_TRUE(r.ok()) << r.diagnostics.format_all();
  EXPECT_EQ(notes_of(r), "first skipped defined gone macro ");
}

// #undef of a name that was never declared is a warning, as in POV-Ray.
TEST(PovDirectives, UndefUnknownWarns) {
  EXPECT_EQ(errors_of(kCameraAndLight + "#undef Nothing\n"),
            R"txt(t.scene:3:1: warning: #undef of 'Nothing', which is not declared
  #undef Nothing
  ^
)txt");
}

// #switch runs the first matching #case or #range (else #else) until #break, falling through as POV-Ray does.
TEST(PovDirectives, SwitchCaseRangeBreak) {
  auto run = [](double value) {
    ParseResult r = parse_snippet("#declare V = " + std::to_string(value) +
                                  ";\n#switch (V)\n"
                                  "  #case (1) #debug \"one\" #break\n"
                                  "  #range (2, 4) #debug \"two-four\"\n"
                                  "  #case (5) #debug \"five\" #break\n"
                                  "  #else #debug \"other\"\n"
                                  "#end\n");
    EXPECT_TRUE(r.ok()) << r.diagnostics.format_all();
    return notes_of(r);
  };
  EXPECT_EQ(run(1), "one ");
  EXPECT_EQ(run(3), "two-four five ");
  EXPECT_EQ(run(5), "five ");
  EXPECT_EQ(run(9), "other ");
}

// #break inside an #if inside a case leaves the whole #switch; in a loop it leaves the loop.
TEST(PovDirectives, BreakLeavesSwitchAndLoop) {
  ParseResult r = parse_snippet(
      "#switch (2) #case (2) #if (1) #debug \"a\" #break #end #debug \"b\" #case (3) #debug \"c\" #end\n"
      "#for (I, 1, 10) #if (I = 3) #break #end #debug I #end\n"
      "#debug \"after\"\n");
  ASSERT_TRUE(r.ok()) << r.diagnostics.format_all();
  EXPECT_EQ(notes_of(r), "a 1 2 after ");
}

// A #break with nothing to leave: one exact diagnostic.
TEST(PovDirectives, StrayBreak) {
  EXPECT_EQ(errors_of(kCameraAndLight + "#break\n"),
            R"txt(t.scene:3:1: error: #break outside a #switch, #while or #for
  #break
  ^
)txt");
}

// version, clock, clock_on, image_width and image_height are POV-Ray's identifiers.
TEST(PovDirectives, Identifiers) {
  ParseResult r = parse_snippet("settings { image { width 320 height 240 } }\n"
                                "#debug clock #debug clock_on #debug image_width #debug image_height / 2\n");
  ASSERT_TRUE(r.ok()) << r.diagnostics.format_all();
  EXPECT_EQ(notes_of(r), "0 false 320 120 ");
  // An animation frame (thrifty render --frames) sets the clock.
  ParseOptions frame;
  frame.clock = 0.25;
  ParseResult f = parse_string(kCameraAndLight + "#debug clock #debug clock_on\n", "t.scene", frame);
  ASSERT_TRUE(f.ok()) << f.diagnostics.format_all();
  EXPECT_EQ(notes_of(f), "0.25 true ");
}

// Commas are optional between vector components and between arguments: these are the same shapes.
TEST(PovDirectives, OptionalCommas) {
  ParseResult a = parse_snippet("box { <0 0 0> <1 2 3> } sphere { <0 1 0> 0.5 } cylinder { 0 y 1 }\n"
                                "#declare C = <1, 1, 1>; box { C <2 2 2> }\n");
  ParseResult b = parse_snippet("box { <0, 0, 0>, <1, 2, 3> } sphere { <0, 1, 0>, 0.5 } cylinder { 0, y, 1 }\n"
                                "#declare C = <1, 1, 1>; box { C, <2, 2, 2> }\n");
  ASSERT_TRUE(a.ok()) << a.diagnostics.format_all();
  ASSERT_EQ(a.scene.meshes.size(), b.scene.meshes.size());
  for (std::size_t i = 0; i < a.scene.meshes.size(); ++i)
    EXPECT_EQ(a.scene.meshes[i].positions, b.scene.meshes[i].positions) << i;
}

// global_settings is read: radiosity and assumed_gamma warn once each, other keys once per key.
TEST(PovDirectives, GlobalSettings) {
  EXPECT_EQ(errors_of(kCameraAndLight +
                      "global_settings { assumed_gamma 1.0 max_trace_level 5\n"
                      "  radiosity { pretrace_start 0.08 count 35 } charset utf8 ambient_light rgb <1, 1, 1> }\n"
                      "global_settings { assumed_gamma 2.2 }\n"),
            R"txt(t.scene:3:19: warning: assumed_gamma is ignored: thrifty computes in linear light and writes 8-bit images as sRGB
  global_settings { assumed_gamma 1.0 max_trace_level 5
                    ^
t.scene:3:37: warning: global_settings 'max_trace_level' is ignored: thrifty has no use for it
  global_settings { assumed_gamma 1.0 max_trace_level 5
                                      ^
t.scene:4:3: warning: POV-Ray's radiosity { ... } settings are ignored: thrifty's hierarchical radiosity always runs, tuned by settings { radiosity { ... } }
    radiosity { pretrace_start 0.08 count 35 } charset utf8 ambient_light rgb <1, 1, 1> }
    ^
t.scene:4:46: warning: global_settings 'charset' is ignored: thrifty has no use for it
    radiosity { pretrace_start 0.08 count 35 } charset utf8 ambient_light rgb <1, 1, 1> }
                                               ^
)txt");
}

// A typical POV-Ray header parses with warnings only.
TEST(PovDirectives, TypicalHeader) {
  ParseResult r = parse_snippet("#version 3.7;\n#ifndef (Quality) #declare Quality = 2; #end\n"
                                "global_settings { assumed_gamma 1 }\n"
                                "#switch (Quality) #case (1) box { 0, 1 } #break #else sphere { 0, 1 } #end\n");
  ASSERT_TRUE(r.ok()) << r.diagnostics.format_all();
  EXPECT_EQ(r.scene.meshes.size(), 2u);
  EXPECT_EQ(r.scene.meshes[1].triangle_count(), 1280u);
}

}  // namespace
}  // namespace thrifty::lang
