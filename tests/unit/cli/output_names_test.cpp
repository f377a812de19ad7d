#include <gtest/gtest.h>

#include "gather/cli/output_names.h"

namespace thrifty::cli {
namespace {

TEST(OutputNames, SuffixGoesBeforeTheExtension) {
  // A variant's name sits between the stem and the extension; dots in folders are not extensions.
  EXPECT_EQ(with_suffix("out.exr", "fast"), "out-fast.exr");
  EXPECT_EQ(with_suffix("a.b/out", "fast"), "a.b/out-fast");
  EXPECT_EQ(with_suffix("dir/.hidden", "x"), "dir/.hidden-x");
  EXPECT_EQ(without_extension("renders/out.v2.png"), "renders/out.v2");
}

TEST(OutputNames, FilesBesideTheImage) {
  // Statistics, mesh and sample images take the image's stem.
  OutputPaths p = output_paths_for("r/out.exr");
  EXPECT_EQ(p.image, "r/out.exr");
  EXPECT_EQ(p.stats, "r/out.stats.json");
  EXPECT_EQ(p.mesh, "r/out-mesh.png");
  EXPECT_EQ(p.samples, "r/out-samples.exr");
}

TEST(OutputNames, ChoiceOfImagePath) {
  // -o wins over the setting; a variant adds its name unless it chose its own output.
  scene::Settings s;
  s.image.output = "set.exr";
  scene::Variant fast{"fast", {}, {}};
  scene::Variant named{"named", {{"image.output", std::string("own.png"), {}}}, {}};
  EXPECT_EQ(image_path_for("", s, nullptr), "set.exr");
  EXPECT_EQ(image_path_for("cli.png", s, nullptr), "cli.png");
  EXPECT_EQ(image_path_for("", s, &fast), "set-fast.exr");
  EXPECT_EQ(image_path_for("cli.png", s, &fast), "cli-fast.png");
  scene::Settings own = s;
  own.image.output = "own.png";
  EXPECT_EQ(image_path_for("", own, &named), "own.png");
  EXPECT_EQ(image_path_for("cli.png", own, &named), "cli-named.png");
}

}  // namespace
}  // namespace thrifty::cli
