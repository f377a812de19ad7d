#include <gtest/gtest.h>

#include "gather/cli/options.h"

namespace thrifty::cli {
namespace {

ParsedArguments parse(std::vector<std::string> args) { return parse_arguments(args); }

TEST(Options, RenderTakesEveryOption) {
  // Every render option lands in its field, in both "-o X" and "--opt=X" spellings.
  ParsedArguments p = parse({"render", "a.scene", "-o", "x.png", "--variant=fast", "-D", "N=3", "-DM=4", "-I", "inc",
                             "-Ilib", "--set", "gather.jnd=2", "--set=seed=5", "--threads", "2", "--quiet", "--mesh",
                             "--seed", "7", "--samples-image"});
  ASSERT_TRUE(p.ok()) << p.error;
  const RenderOptions& r = p.options.render;
  EXPECT_EQ(p.options.command, Command::render);
  EXPECT_EQ(r.scene_file, "a.scene");
  EXPECT_EQ(r.output, "x.png");
  EXPECT_EQ(r.variant, "fast");
  ASSERT_EQ(r.defines.size(), 2u);
  EXPECT_EQ(r.defines[0], std::make_pair(std::string("N"), std::string("3")));
  EXPECT_EQ(r.defines[1], std::make_pair(std::string("M"), std::string("4")));
  EXPECT_EQ(r.include_dirs, (std::vector<std::string>{"inc", "lib"}));
  ASSERT_EQ(r.sets.size(), 2u);
  EXPECT_EQ(r.sets[0], std::make_pair(std::string("gather.jnd"), std::string("2")));
  EXPECT_EQ(r.sets[1], std::make_pair(std::string("seed"), std::string("5")));
  EXPECT_EQ(r.threads, 2);
  EXPECT_EQ(r.seed, 7u);
  EXPECT_TRUE(r.quiet && r.mesh && r.samples_image);
}

TEST(Options, DefaultsWhenOnlyAScene) {
  // A bare render has no overrides and writes where the settings say.
  ParsedArguments p = parse({"render", "a.scene"});
  ASSERT_TRUE(p.ok());
  EXPECT_TRUE(p.options.render.output.empty());
  EXPECT_FALSE(p.options.render.threads.has_value());
  EXPECT_FALSE(p.options.render.quiet);
}

TEST(Options, ExactErrorTexts) {
  // Each mistake gets its own message naming the option or the command.
  EXPECT_EQ(parse({}).error, "no command given");
  EXPECT_EQ(parse({"draw"}).error, "unknown command 'draw'");
  EXPECT_EQ(parse({"--fast"}).error, "unknown option '--fast'");
  EXPECT_EQ(parse({"render", "a.scene", "--fast"}).error, "unknown option '--fast' for 'thrifty render'");
  EXPECT_EQ(parse({"render", "a.scene", "-x"}).error, "unknown option '-x' for 'thrifty render'");
  EXPECT_EQ(parse({"render", "a.scene", "-o"}).error, "option '-o' needs a value");
  EXPECT_EQ(parse({"render"}).error, "'thrifty render' needs a scene file");
  EXPECT_EQ(parse({"render", "a.scene", "b.scene"}).error, "'thrifty render' takes one scene file, got also 'b.scene'");
  EXPECT_EQ(parse({"render", "a.scene", "--threads", "two"}).error,
            "option '--threads' expects an integer in [0, 4096], got 'two'");
  EXPECT_EQ(parse({"render", "a.scene", "--threads", "-1"}).error,
            "option '--threads' expects an integer in [0, 4096], got '-1'");
  EXPECT_EQ(parse({"render", "a.scene", "--seed", "1.5"}).error,
            "option '--seed' expects an integer in [0, 2^53], got '1.5'");
  EXPECT_EQ(parse({"render", "a.scene", "-D", "N"}).error, "option '-D' expects Name=value, got 'N'");
  EXPECT_EQ(parse({"render", "a.scene", "--set", "gather.jnd"}).error,
            "option '--set' expects key=value, got 'gather.jnd'");
  EXPECT_EQ(parse({"render", "a.scene", "--quiet=yes"}).error, "option '--quiet' takes no value");
  EXPECT_EQ(parse({"check", "a.scene", "-o", "x.exr"}).error, "unknown option '-o' for 'thrifty check'");
  EXPECT_EQ(parse({"compare", "a.exr"}).error, "'thrifty compare' needs two images");
  EXPECT_EQ(parse({"compare", "a.exr", "b.exr", "c.exr"}).error, "'thrifty compare' takes two images, got also 'c.exr'");
  EXPECT_EQ(parse({"compare", "a.exr", "b.exr", "--scale", "0"}).error,
            "option '--scale' expects a number in (0, 1e30], got '0'");
}

TEST(Options, SolutionCameraAndFrameOptions) {
  // Issue 11: solve takes its options, render the new ones; combinations that cannot work are refused by name.
  ParsedArguments solve = parse({"solve", "a.scene", "-o", "a.sol", "--cache", "c", "--variant", "fast", "-q"});
  ASSERT_TRUE(solve.ok()) << solve.error;
  EXPECT_EQ(solve.options.command, Command::solve);
  EXPECT_EQ(solve.options.render.output, "a.sol");
  EXPECT_EQ(solve.options.render.cache, "c");
  ParsedArguments frames = parse({"render", "a.scene", "--frames", "24", "--clock", "-1:0.5", "--camera", "all"});
  ASSERT_TRUE(frames.ok()) << frames.error;
  EXPECT_EQ(frames.options.render.frames, 24);
  EXPECT_EQ(frames.options.render.clock_from, -1.0);
  EXPECT_EQ(frames.options.render.clock_to, 0.5);
  EXPECT_EQ(frames.options.render.camera, "all");
  EXPECT_EQ(parse({"render", "a.scene", "--frames", "0"}).error,
            "option '--frames' expects an integer in [1, 100000], got '0'");
  EXPECT_EQ(parse({"render", "a.scene", "--frames", "2", "--clock", "1"}).error,
            "option '--clock' expects A:B, two numbers, got '1'");
  EXPECT_EQ(parse({"render", "a.scene", "--clock", "0:1"}).error, "option '--clock' needs '--frames'");
  EXPECT_EQ(parse({"render", "a.scene", "--frames", "2", "--variant", "all"}).error,
            "'--frames' and '--variant all' exclude each other: render the frames of one variant at a time");
  EXPECT_EQ(parse({"render", "a.scene", "--camera", "all", "--variant", "all"}).error,
            "'--camera all' and '--variant all' exclude each other: the comparison sheet compares the variants of "
            "one camera");
  EXPECT_EQ(parse({"render", "a.scene", "--solution", "a.sol", "--cache", "c"}).error,
            "options '--solution' and '--cache' exclude each other");
  EXPECT_EQ(parse({"solve", "a.scene", "--variant", "all"}).error,
            "'thrifty solve' writes one solution: '--variant' takes a name, not 'all'");
  EXPECT_EQ(parse({"solve", "a.scene", "--solution", "a.sol"}).error, "unknown option '--solution' for 'thrifty solve'");
  EXPECT_EQ(parse({"render", "a.scene", "--cache", ""}).error, "option '--cache' needs a folder");
}

TEST(Options, HelpAndVersion) {
  // --help works alone, after a command (even without its arguments), and as "help COMMAND".
  EXPECT_TRUE(parse({"--help"}).options.help);
  EXPECT_TRUE(parse({"--version"}).options.version);
  ParsedArguments p = parse({"render", "--help"});
  ASSERT_TRUE(p.ok());
  EXPECT_TRUE(p.options.help);
  EXPECT_EQ(p.options.command, Command::render);
  EXPECT_EQ(parse({"help", "compare"}).options.command, Command::compare);
  EXPECT_NE(usage_text(Command::render).find("--variant NAME|all"), std::string::npos);
  EXPECT_NE(usage_text(Command::none), usage_text(Command::check));
}

TEST(Options, DoubleDashEndsOptions) {
  // After "--" a word starting with '-' is a file name.
  ParsedArguments p = parse({"render", "--", "-odd.scene"});
  ASSERT_TRUE(p.ok()) << p.error;
  EXPECT_EQ(p.options.render.scene_file, "-odd.scene");
}

TEST(Options, CompareOptions) {
  // compare reads two images, a diff path and a scale.
  ParsedArguments p = parse({"compare", "a.exr", "b.png", "--diff", "d.exr", "--scale=10"});
  ASSERT_TRUE(p.ok()) << p.error;
  EXPECT_EQ(p.options.compare.a, "a.exr");
  EXPECT_EQ(p.options.compare.b, "b.png");
  EXPECT_EQ(p.options.compare.diff, "d.exr");
  EXPECT_DOUBLE_EQ(p.options.compare.scale, 10.0);
}

TEST(Options, SetValuesAreTyped) {
  // --set values: numbers, the six boolean words, else strings (quotes removed).
  EXPECT_EQ(typed_setting_value("2"), scene::SettingValue(2.0));
  EXPECT_EQ(typed_setting_value("-0.5e1"), scene::SettingValue(-5.0));
  EXPECT_EQ(typed_setting_value("on"), scene::SettingValue(true));
  EXPECT_EQ(typed_setting_value("Yes"), scene::SettingValue(true));
  EXPECT_EQ(typed_setting_value("true"), scene::SettingValue(true));
  EXPECT_EQ(typed_setting_value("off"), scene::SettingValue(false));
  EXPECT_EQ(typed_setting_value("no"), scene::SettingValue(false));
  EXPECT_EQ(typed_setting_value("false"), scene::SettingValue(false));
  EXPECT_EQ(typed_setting_value("thrifty"), scene::SettingValue(std::string("thrifty")));
  EXPECT_EQ(typed_setting_value("\"a b.exr\""), scene::SettingValue(std::string("a b.exr")));
  EXPECT_EQ(typed_setting_value("inf"), scene::SettingValue(std::string("inf")));
  EXPECT_EQ(typed_setting_value("2x"), scene::SettingValue(std::string("2x")));
}

TEST(Options, TypedValuesReachTheSettingsTable) {
  // A typed --set value is accepted by the table, and a wrong type is refused with the key named.
  scene::Settings s;
  EXPECT_FALSE(scene::apply_setting(s, "gather.jnd", typed_setting_value("2")));
  EXPECT_DOUBLE_EQ(s.gather.jnd, 2.0);
  EXPECT_FALSE(scene::apply_setting(s, "radiosity.clustering", typed_setting_value("off")));
  EXPECT_FALSE(s.radiosity.clustering);
  std::optional<std::string> error = scene::apply_setting(s, "image.width", typed_setting_value("wide"));
  ASSERT_TRUE(error);
  EXPECT_NE(error->find("image.width"), std::string::npos);
}

}  // namespace
}  // namespace thrifty::cli

namespace thrifty::cli {
namespace {

TEST(Options, TileFrameRangeAndMerge) {
  ParsedArguments p = parse_arguments({"render", "a.scene", "--tile", "2/7", "--tile-size=16", "--frames", "10",
                                       "--frame-range", "3:5"});
  ASSERT_TRUE(p.ok()) << p.error;
  EXPECT_EQ(p.options.render.tile_index, 2);
  EXPECT_EQ(p.options.render.tile_count, 7);
  EXPECT_EQ(p.options.render.tile_size, 16);
  EXPECT_EQ(p.options.render.frame_first, 3);
  EXPECT_EQ(p.options.render.frame_last, 5);
  ParsedArguments m = parse_arguments({"merge", "out.exr", "a.part", "b.part"});
  ASSERT_TRUE(m.ok()) << m.error;
  EXPECT_EQ(m.options.command, Command::merge);
  EXPECT_EQ(m.options.merge.output, "out.exr");
  EXPECT_EQ(m.options.merge.parts, (std::vector<std::string>{"a.part", "b.part"}));
  EXPECT_EQ(parse_arguments({"merge", "out.exr"}).error, "'thrifty merge' needs an output image and at least one part");
  EXPECT_EQ(parse_arguments({"render", "a.scene", "--tile-size", "0"}).error,
            "option '--tile-size' expects an integer in [1, 16384], got '0'");
  EXPECT_EQ(parse_arguments({"render", "a.scene", "--tile", "0/2", "--mesh"}).error,
            "'--tile' writes a part file only: '--mesh' and '--samples-image' need the whole image");
  EXPECT_EQ(parse_arguments({"render", "a.scene", "--frames", "4", "--frame-range", "3:2"}).error,
            "option '--frame-range' expects A:B, frame numbers with 0 <= A <= B, got '3:2'");
  EXPECT_EQ(parse_arguments({"merge", "out.exr", "--quiet"}).error, "unknown option '--quiet' for 'thrifty merge'");
}

}  // namespace
}  // namespace thrifty::cli
