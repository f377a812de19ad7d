// The conventions of the command line that the CLI11 table and its thin layer keep (issue 15 item 12), and the
// JSON files the command line writes through nlohmann-json.
#include <gtest/gtest.h>

#include "gather/cli/comparison_sheet.h"
#include "gather/cli/json_text.h"
#include "gather/cli/options.h"

namespace thrifty::cli {
namespace {

TEST(CommandLine, AnEqualsSignAfterAShortOptionIsNotPartOfTheValue) {
  // Expect -o=out.png to write out.png (the hand-written parser wrote "=out.png"), as -oout.png and -o out.png do.
  for (std::vector<std::string> args : {std::vector<std::string>{"render", "a.scene", "-o=out.png"},
                                        {"render", "a.scene", "-oout.png"},
                                        {"render", "a.scene", "-o", "out.png"},
                                        {"render", "a.scene", "--output=out.png"}}) {
    ParsedArguments p = parse_arguments(args);
    ASSERT_TRUE(p.ok()) << p.error;
    EXPECT_EQ(p.options.render.output, "out.png") << args[2];
  }
  ParsedArguments d = parse_arguments({"check", "a.scene", "-D=N=3"});
  ASSERT_TRUE(d.ok()) << d.error;
  EXPECT_EQ(d.options.render.defines.at(0), std::make_pair(std::string("N"), std::string("3")));
}

TEST(CommandLine, AnEmptyValueIsAnErrorNotTheDefault) {
  // Expect an empty value, given apart or after '=', to be refused by the option's name (it was taken as absent).
  EXPECT_EQ(parse_arguments({"render", "a.scene", "-o", ""}).error, "option '-o' has an empty value");
  EXPECT_EQ(parse_arguments({"render", "a.scene", "--output="}).error, "option '--output' has an empty value");
  EXPECT_EQ(parse_arguments({"render", "a.scene", "--variant="}).error, "option '--variant' has an empty value");
  EXPECT_EQ(parse_arguments({"render", "a.scene", "--threads", ""}).error, "option '--threads' has an empty value");
  EXPECT_EQ(parse_arguments({"compare", "a.exr", "b.exr", "--diff="}).error, "option '--diff' has an empty value");
  EXPECT_EQ(parse_arguments({"render", "a.scene", "--cache="}).error, "option '--cache' needs a folder");
  EXPECT_EQ(parse_arguments({"render", "a.scene", "-D", ""}).error, "option '-D' expects Name=value, got ''");
  // "--output=" followed by a word does not take that word (CLI11 alone would).
  EXPECT_EQ(parse_arguments({"render", "a.scene", "--output=", "--quiet"}).error, "option '--output' has an empty value");
}

TEST(CommandLine, MessagesNameTheSpellingTyped) {
  // Expect the long spellings to work like the short ones, and every message to name the word the user typed.
  ParsedArguments p = parse_arguments({"render", "a.scene", "-D", "A=1", "--define", "B=2", "-DC=3", "--define=D=4",
                                       "--include", "x", "-Iy", "-q"});
  ASSERT_TRUE(p.ok()) << p.error;
  ASSERT_EQ(p.options.render.defines.size(), 4u);
  EXPECT_EQ(p.options.render.defines[0].first + p.options.render.defines[1].first + p.options.render.defines[2].first +
                p.options.render.defines[3].first,
            "ABCD");
  EXPECT_EQ(p.options.render.include_dirs, (std::vector<std::string>{"x", "y"}));
  EXPECT_TRUE(p.options.render.quiet);
  EXPECT_EQ(parse_arguments({"render", "a.scene", "--define", "pi=3"}).error,
            "option '--define' pi=3: 'pi' is a reserved word and cannot be declared");
  EXPECT_EQ(parse_arguments({"render", "a.scene", "--output"}).error, "option '--output' needs a value");
  EXPECT_EQ(parse_arguments({"render", "a.scene", "-qo"}).error, "option '-o' needs a value");
  EXPECT_EQ(parse_arguments({"render", "a.scene", "-q=1"}).error, "option '-q' takes no value");
  EXPECT_EQ(parse_arguments({"render", "a.scene", "--mesh=no"}).error, "option '--mesh' takes no value");
  EXPECT_EQ(parse_arguments({"render", "a.scene", "--fast=3"}).error, "unknown option '--fast' for 'thrifty render'");
  EXPECT_EQ(parse_arguments({"render", "a.scene", "-xyz"}).error, "unknown option '-xyz' for 'thrifty render'");
}

TEST(CommandLine, TheFirstMistakeOnTheLineIsReported) {
  // Expect values to be checked in the order they are given, so the message is about the first bad word.
  EXPECT_EQ(parse_arguments({"render", "a.scene", "--threads", "x", "--seed", "y"}).error,
            "option '--threads' expects an integer in [0, 4096], got 'x'");
  EXPECT_EQ(parse_arguments({"render", "a.scene", "--seed", "y", "--threads", "x"}).error,
            "option '--seed' expects an integer in [0, 2^53], got 'y'");
  // The last of a repeated single option counts.
  EXPECT_EQ(parse_arguments({"render", "a.scene", "-o", "a.png", "-o", "b.png"}).options.render.output, "b.png");
}

TEST(CommandLine, WordsAfterDoubleDashAreFiles) {
  // Expect "--" to end the options: a word after it is a file, even one naming an option or a command.
  EXPECT_EQ(parse_arguments({"render", "a.scene", "--", "-b"}).error,
            "'thrifty render' takes one scene file, got also '-b'");
  EXPECT_EQ(parse_arguments({"check", "--", "--quiet"}).options.render.scene_file, "--quiet");
  EXPECT_EQ(parse_arguments({"check", "render"}).options.render.scene_file, "render");
  EXPECT_EQ(parse_arguments({"compare", "--", "-a", "b", "c"}).error,
            "'thrifty compare' takes two images, got also 'c'");
  ParsedArguments m = parse_arguments({"merge", "out.exr", "--", "-a.part", "render"});
  ASSERT_TRUE(m.ok()) << m.error;
  EXPECT_EQ(m.options.merge.parts, (std::vector<std::string>{"-a.part", "render"}));
}

TEST(CommandLine, HelpListsEveryOptionTheParserTakes) {
  // Expect the generated help of each command to list each of its options once, aliases left out.
  const std::string render = usage_text(Command::render);
  for (const char* option : {"-o OUT", "--variant NAME|all", "--reference NAME", "-D Name=value", "-I DIR",
                             "--set key=value", "--threads N", "--seed N", "--mesh", "--samples-image",
                             "--camera NAME|all", "--frames N", "--clock A:B", "--frame-range A:B", "--solution FILE",
                             "--cache DIR", "--tile I/N", "--tile-size S", "-q, --quiet", "-h, --help"})
    EXPECT_NE(render.find("\n  " + std::string(option) + " "), std::string::npos) << option;
  EXPECT_EQ(render.find("--output"), std::string::npos);
  EXPECT_EQ(render.find("--define"), std::string::npos);
  EXPECT_EQ(usage_text(Command::check).find("--threads"), std::string::npos);
  EXPECT_NE(usage_text(Command::compare).find("  --scale S            scale of the difference image"), std::string::npos);
  EXPECT_EQ(usage_text(Command::none).rfind("usage: thrifty render FILE.scene [options]", 0), 0u);
}

TEST(Json, StatisticsKeepTheirOrderAndNineDigits) {
  // Expect one key a line in the order first set, 9 significant digits, whole numbers without ".0", null for
  // figures that are not finite, and keys escaped.
  scene::Statistics s;
  s.set("time.total", 1.23456789012);
  s.set("hr.links", 4599);
  s.set("bad", std::nan(""));
  s.set("quote\"key", 0.5);
  EXPECT_EQ(statistics_json(s),
            "{\n  \"time.total\": 1.23456789,\n  \"hr.links\": 4599,\n  \"bad\": null,\n  \"quote\\\"key\": 0.5\n}\n");
  EXPECT_EQ(statistics_json(scene::Statistics()), "{}\n");
}

TEST(Json, TextThatIsNotUtf8StaysValidJson) {
  // Expect a byte that is not UTF-8 (a Latin-1 file name) to become U+FFFD instead of an invalid JSON file.
  EXPECT_EQ(json_quoted("caf\xe9"), "\"caf\xef\xbf\xbd\"");
  EXPECT_EQ(json_text(nlohmann::ordered_json{{"a", {1, 2}}, {"b", {{"c", nullptr}}}}, 1),
            "{\n  \"a\": [1, 2],\n  \"b\": {\"c\": null}\n}\n");
}

}  // namespace
}  // namespace thrifty::cli
