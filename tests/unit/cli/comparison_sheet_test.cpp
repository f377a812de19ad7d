#include "gather/cli/comparison_sheet.h"

#include <gtest/gtest.h>

#include "gather/cli/options.h"
#include "gather/cli/render_report.h"

namespace thrifty::cli {
namespace {

RenderJob job(const scene::Variant* variant, const std::string& image) {
  RenderJob j;
  j.variant = variant;
  j.paths = output_paths_for(image);
  return j;
}

// The jobs of --variant all -o v.png on a scene with variants fast and exact.
struct Jobs {
  scene::Variant fast{"fast", {}, {}};
  scene::Variant exact{"exact", {}, {}};
  std::vector<RenderJob> jobs;

  Jobs() {
    jobs.push_back(job(nullptr, "r/v.png"));
    jobs.push_back(job(&fast, "r/v-fast.png"));
    jobs.push_back(job(&exact, "r/v-exact.png"));
  }
};

SheetEntry entry(const std::string& name, bool compared) {
  SheetEntry e{name, "v-" + name + ".png", "thrifty", 1.5, 12.25, 40.0, std::nullopt, ""};
  if (compared) {
    e.difference = gather::ImageDifference{0.0125, 0.5, 2.25, 3.0};
    e.diff_image = "v-" + name + "-diff.png";
  }
  return e;
}

TEST(ComparisonSheet, ReferenceFromOptionOrSetting) {
  // --reference wins over the setting; "base" names the base; neither gives -1.
  Jobs j;
  std::string error;
  EXPECT_EQ(reference_index(j.jobs, "", "", error), -1);
  EXPECT_EQ(reference_index(j.jobs, "", "exact", error), 2);
  EXPECT_EQ(reference_index(j.jobs, "fast", "exact", error), 1);
  EXPECT_EQ(reference_index(j.jobs, "base", "exact", error), 0);
  EXPECT_EQ(reference_index(j.jobs, "", "base", error), 0);
  EXPECT_TRUE(error.empty()) << error;
}

TEST(ComparisonSheet, UnknownReferenceListsTheNames) {
  // An unknown name is refused, saying where it came from and listing every render's name.
  Jobs j;
  std::string error;
  EXPECT_FALSE(reference_index(j.jobs, "slow", "exact", error));
  EXPECT_EQ(error, "unknown reference 'slow' (from --reference); the renders are: base, fast, exact");
  EXPECT_FALSE(reference_index(j.jobs, "", "Exact", error));
  EXPECT_EQ(error, "unknown reference 'Exact' (from the setting reference); the renders are: base, fast, exact");
}

TEST(ComparisonSheet, PathsBesideTheBaseImage) {
  // The sheet and the difference images take the base image's stem and each render's name.
  Jobs j;
  SheetPaths p = sheet_paths_for(j.jobs);
  EXPECT_EQ(p.png, "r/v-sheet.png");
  EXPECT_EQ(p.json, "r/v-sheet.json");
  EXPECT_EQ(p.diffs, (std::vector<std::string>{"r/v-base-diff.png", "r/v-fast-diff.png", "r/v-exact-diff.png"}));
  EXPECT_FALSE(sheet_collision(j.jobs, p, {}));
}

TEST(ComparisonSheet, RefusesAVariantThatWritesASheetFile) {
  // A variant called "sheet" would write its image over the sheet; "fast-diff" over fast's difference image.
  Jobs j;
  scene::Variant sheet{"sheet", {}, {}};
  j.jobs.push_back(job(&sheet, "r/v-sheet.png"));
  EXPECT_EQ(sheet_collision(j.jobs, sheet_paths_for(j.jobs), {}),
            "the comparison sheet writes 'r/v-sheet.png', which another output of this run also writes");
  Jobs k;
  scene::Variant diff{"fast-diff", {}, {}};
  k.jobs.push_back(job(&diff, "r/v-fast-diff.png"));
  EXPECT_TRUE(sheet_collision(k.jobs, sheet_paths_for(k.jobs), {}));
}

TEST(ComparisonSheet, JsonText) {
  // The JSON names the scene, the reference and every render, with null metrics for the reference itself.
  std::vector<SheetEntry> entries{entry("base", true), entry("exact", false)};
  std::string json = sheet_json("dir/box \"1\".scene", "exact", entries);
  EXPECT_EQ(json,
            "{\n"
            "  \"scene\": \"dir/box \\\"1\\\".scene\",\n"
            "  \"reference\": \"exact\",\n"
            "  \"variants\": [\n"
            "    {\"name\": \"base\", \"image\": \"v-base.png\", \"seconds\": 1.5, \"avg_vis_samples\": 12.25, "
            "\"avg_ff_samples\": 40, \"method\": \"thrifty\", \"delta_e_mean\": 0.5, \"delta_e_p99\": 2.25, "
            "\"rmse\": 0.0125, \"diff_image\": \"v-base-diff.png\"},\n"
            "    {\"name\": \"exact\", \"image\": \"v-exact.png\", \"seconds\": 1.5, \"avg_vis_samples\": 12.25, "
            "\"avg_ff_samples\": 40, \"method\": \"thrifty\", \"delta_e_mean\": null, \"delta_e_p99\": null, "
            "\"rmse\": null, \"diff_image\": null}\n"
            "  ]\n"
            "}\n");
  EXPECT_NE(sheet_json("s", "", entries).find("\"reference\": null,"), std::string::npos);
}

TEST(ComparisonSheet, JsonQuoting) {
  // Quotes, backslashes and control characters are escaped; other bytes pass through.
  EXPECT_EQ(json_quoted("a\"b\\c"), "\"a\\\"b\\\\c\"");
  EXPECT_EQ(json_quoted("x\ny\tz\x01"), "\"x\\ny\\tz\\u0001\"");
  EXPECT_EQ(json_quoted("caf\xc3\xa9"), "\"caf\xc3\xa9\"");
}

TEST(ComparisonSheet, Captions) {
  // A render's caption: name, seconds and method, samples per pixel, then its mean Delta E to the reference.
  SheetEntry fast = entry("fast", true);
  EXPECT_EQ(picture_caption(fast, false, true),
            (std::vector<std::string>{"fast", "1.50 s  thrifty", "vis 12.2 ff 40.0 spp", "dE mean 0.50"}));
  EXPECT_EQ(picture_caption(entry("exact", false), true, true),
            (std::vector<std::string>{"exact  (reference)", "1.50 s  thrifty", "vis 12.2 ff 40.0 spp"}));
  EXPECT_EQ(picture_caption(entry("fast", false), false, false).size(), 3u);
  EXPECT_EQ(picture_caption(entry("fast", false), false, true).back(), "dE n/a: size differs");
  EXPECT_EQ(difference_caption(fast, "exact"),
            (std::vector<std::string>{"fast - exact, x10", "dE p99 2.25 max 3.00", "rmse 0.0125"}));
}

TEST(ComparisonSheet, SheetHasADifferenceRowOnlyWithAReference) {
  // With a reference the sheet gains a row of difference images under the pictures.
  gather::Image a(32, 24, glm::vec3(0.5f)), b(32, 24, glm::vec3(0.4f));
  std::vector<SheetEntry> entries{entry("base", true), entry("exact", false)};
  std::vector<const gather::Image*> pictures{&a, &b};
  std::vector<gather::Image> diffs{gather::difference_image(a, b, 10.0), gather::Image()};
  gather::Image with = sheet_image("t", entries, pictures, {1.0, 1.0}, diffs, 1);
  gather::Image without = sheet_image("t", entries, pictures, {1.0, 1.0}, {}, -1);
  EXPECT_EQ(with.width, without.width);
  EXPECT_GT(with.height, without.height + 96);
}

TEST(ComparisonSheet, TableGainsADeltaEColumnWithAReference) {
  // The --variant all table shows each render's mean Delta E, "ref" for the reference, "n/a" if not compared.
  Jobs j;
  std::vector<JobResult> results(3);
  results[1].seconds = 2.0;
  std::vector<SheetEntry> entries{entry("base", true), entry("fast", false), entry("exact", false)};
  std::vector<std::string> column = delta_e_column(entries, 2);
  EXPECT_EQ(column, (std::vector<std::string>{"0.50", "n/a", "ref"}));
  EXPECT_TRUE(delta_e_column(entries, -1).empty());
  EXPECT_EQ(variant_table(j.jobs, results, column),
            "variant              seconds   visibility/pt  form-factor/pt  dE mean  image\n"
            "base                    0.00             0.0             0.0     0.50  r/v.png\n"
            "fast                    2.00             0.0             0.0      n/a  r/v-fast.png\n"
            "exact                   0.00             0.0             0.0      ref  r/v-exact.png\n");
  EXPECT_EQ(variant_table(j.jobs, results).find("dE"), std::string::npos);
}

TEST(ComparisonSheet, ReferenceOptionNeedsVariantAll) {
  // --reference is a render option that only makes sense with --variant all.
  ParsedArguments ok = parse_arguments({"render", "a.scene", "--variant", "all", "--reference=exact"});
  ASSERT_TRUE(ok.ok()) << ok.error;
  EXPECT_EQ(ok.options.render.reference, "exact");
  EXPECT_EQ(parse_arguments({"render", "a.scene", "--reference", "exact"}).error,
            "option '--reference' needs '--variant all'");
  EXPECT_EQ(parse_arguments({"render", "a.scene", "--variant", "all", "--reference"}).error,
            "option '--reference' needs a value");
  EXPECT_EQ(parse_arguments({"check", "a.scene", "--reference", "exact"}).error,
            "unknown option '--reference' for 'thrifty check'");
}

}  // namespace
}  // namespace thrifty::cli
