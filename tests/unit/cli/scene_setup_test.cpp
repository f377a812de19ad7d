#include <gtest/gtest.h>

#include "gather/cli/render_report.h"
#include "gather/cli/scene_setup.h"

namespace thrifty::cli {
namespace {

scene::Scene two_variants() {
  scene::Scene s;
  s.settings.gather.jnd = 1.5;
  s.variants.push_back({"fast", {{"gather.jnd", 3.0, {}}, {"seed", 9.0, {}}}, {}});
  s.variants.push_back({"path", {{"gather.method", std::string("path"), {}}}, {}});
  return s;
}

TEST(SceneSetup, VariantSelection) {
  // "" picks the base, "all" the base then each variant, a name that variant; others list the names.
  scene::Scene s = two_variants();
  std::string error;
  EXPECT_EQ(select_variants(s, "", error)->size(), 1u);
  EXPECT_EQ(select_variants(s, "", error)->front(), nullptr);
  auto all = select_variants(s, "all", error);
  ASSERT_EQ(all->size(), 3u);
  EXPECT_EQ((*all)[2]->name, "path");
  EXPECT_EQ(select_variants(s, "fast", error)->front()->name, "fast");
  EXPECT_FALSE(select_variants(s, "slow", error));
  EXPECT_EQ(error, "unknown variant 'slow'; the scene has: fast, path");
  EXPECT_FALSE(select_variants(scene::Scene(), "slow", error));
  EXPECT_EQ(error, "unknown variant 'slow'; the scene has no variants");
}

TEST(SceneSetup, SettingsApplyInOrder) {
  // Base, then the variant, then each --set in order, then --seed and --threads.
  scene::Scene s = two_variants();
  RenderOptions o;
  std::string error;
  EXPECT_DOUBLE_EQ(settings_in_force(s, nullptr, o, error)->gather.jnd, 1.5);
  scene::Settings fast = *settings_in_force(s, &s.variants[0], o, error);
  EXPECT_DOUBLE_EQ(fast.gather.jnd, 3.0);
  EXPECT_EQ(fast.seed, 9u);
  o.sets = {{"gather.jnd", "2"}, {"gather.jnd", "4"}, {"radiosity.clustering", "off"}};
  o.seed = 11;
  o.threads = 1;
  scene::Settings set = *settings_in_force(s, &s.variants[0], o, error);
  EXPECT_DOUBLE_EQ(set.gather.jnd, 4.0);
  EXPECT_FALSE(set.radiosity.clustering);
  EXPECT_EQ(set.seed, 11u);
  EXPECT_EQ(set.threads, 1);
}

TEST(SceneSetup, RefusedSetNamesTheKey) {
  // A --set the table refuses is an error naming the option, the key and what it expects.
  RenderOptions o;
  o.sets = {{"gather.samples", "many"}};
  std::string error;
  EXPECT_FALSE(settings_in_force(two_variants(), nullptr, o, error));
  EXPECT_EQ(error, "--set gather.samples=many: setting 'gather.samples' expects an integer in [1, 1000000]");
  o.sets = {{"gather.speed", "2"}};
  EXPECT_FALSE(settings_in_force(two_variants(), nullptr, o, error));
  EXPECT_EQ(error, "--set gather.speed=2: unknown setting 'gather.speed'");
}

TEST(SceneSetup, AbsurdSampleCountsAreRefused) {
  // More than 2^31 camera samples is refused with the settings named; exactly 2^31 is allowed.
  scene::Settings s;
  s.image.width = 16384;
  s.image.height = 8192;
  s.gather.antialias = 4;
  EXPECT_FALSE(refuse_absurd(s));
  s.image.height = 8193;
  ASSERT_TRUE(refuse_absurd(s));
  EXPECT_EQ(*refuse_absurd(s), "image.width * image.height * gather.antialias^2 = 16384 * 8193 * 4^2 = 2147745792 "
                               "camera samples, more than 2^31; lower one of these settings");
}

TEST(RenderReport, SummaryNamesTheFilesAndTimes) {
  // The paragraph names the image, the method, each timed phase and the statistics file.
  RenderJob job;
  job.settings.gather.samples = 100;
  job.paths = output_paths_for("out.exr");
  scene::Statistics stats;
  stats.set("time.total", 2.5);
  stats.set("time.parse", 0.25);
  stats.set("time.gather", 2.0);
  stats.set("input.triangles", 12);
  stats.set("samples.visibility_per_point", 25);
  stats.set("samples.form_factor_per_point", 50);
  EXPECT_EQ(summary_paragraph(job, stats),
            "thrifty: wrote out.exr (512 x 384, thrifty) in 2.50 s: parse 0.25 s, gather 2.00 s; 12 input "
            "triangles. Per shading point: 25.0 visibility and 50.0 form-factor samples (0.250 N, 0.500 N, "
            "N = 100). Figures in out.stats.json.\n");
}

TEST(RenderReport, SummarySaysHowMuchCoherenceGathered) {
  // With gather.coherence on, the paragraph gives the share of the samples the gather evaluated.
  RenderJob job;
  job.settings.gather.coherence = 2;
  job.paths = output_paths_for("out.exr");
  scene::Statistics stats;
  stats.set("time.total", 1.0);
  stats.set("gather.coherence_blocks", 100);
  stats.set("gather.coherence_evaluated_fraction", 0.153);
  EXPECT_NE(summary_paragraph(job, stats).find(" Image-space coherence gathered 15.3% of the samples. Figures in"),
            std::string::npos)
      << summary_paragraph(job, stats);
}

TEST(SceneSetup, ImagesThatCannotFitInMemoryAreRefusedUpFront) {
  // 16384^2 pixels ended in std::bad_alloc after the parse and the solve: expect the estimate (64 bytes a pixel,
  // 32 more for the mesh image) to refuse it on an 8 GB machine before any work, and 1024^2 to pass.
  scene::Settings s;
  s.image.width = s.image.height = 16384;
  const std::uint64_t eight_gb = std::uint64_t(8) << 30;
  EXPECT_EQ(refuse_too_big(s, false, false, eight_gb),
            "image.width * image.height = 16384 * 16384 pixels need about 17.4 GB of memory (64 bytes a pixel), more "
            "than this machine's 8.6 GB; lower the image size");
  EXPECT_EQ(*refuse_too_big(s, true, false, std::uint64_t(24) << 30),
            "image.width * image.height = 16384 * 16384 pixels need about 26.0 GB of memory (96 bytes a pixel), more "
            "than this machine's 25.8 GB; lower the image size");
  s.image.width = s.image.height = 1024;
  EXPECT_FALSE(refuse_too_big(s, true, true, eight_gb));
  EXPECT_FALSE(refuse_too_big(s, true, true, 0));
}

}  // namespace
}  // namespace thrifty::cli
