// The settings table: every key settable, defaults as documented, bad values refused with the key named.
#include <gtest/gtest.h>

#include "lang/scene/settings.h"

namespace thrifty::scene {
namespace {

TEST(Settings, DefaultsMatchTable) {
  Settings s;
  for (const SettingInfo& info : setting_table()) EXPECT_EQ(setting_text(s, info.key), info.default_text) << info.key;
}

TEST(Settings, AppliesEachKind) {
  Settings s;
  EXPECT_FALSE(apply_setting(s, "image.width", 128.0));
  EXPECT_FALSE(apply_setting(s, "gather.method", std::string("brute")));
  EXPECT_FALSE(apply_setting(s, "radiosity.clustering", false));
  EXPECT_FALSE(apply_setting(s, "image.output", std::string("a.png")));
  EXPECT_EQ(s.image.width, 128);
  EXPECT_EQ(s.gather.method, GatherMethod::brute);
  EXPECT_FALSE(s.radiosity.clustering);
  EXPECT_EQ(s.image.output, "a.png");
}

TEST(Settings, RefusesBadValuesNamingTheKey) {
  Settings s;
  EXPECT_EQ(*apply_setting(s, "image.width", 0.0), "setting 'image.width' expects an integer in [1, 16384]");
  EXPECT_EQ(*apply_setting(s, "image.width", 2.5), "setting 'image.width' expects an integer in [1, 16384]");
  EXPECT_EQ(*apply_setting(s, "gather.oracle", std::string("both")),
            "setting 'gather.oracle' expects one of vertex | link");
  EXPECT_EQ(*apply_setting(s, "gather.jnd", true), "setting 'gather.jnd' expects a number in [0, 1000]");
  EXPECT_EQ(*apply_setting(s, "gather.nope", 1.0), "unknown setting 'gather.nope'");
  EXPECT_EQ(s.image.width, 512);
}

TEST(Settings, VariantOverridesOnlyWhatItNames) {
  Settings base;
  Variant fast{"fast", {{"gather.jnd", 3.0, {}}, {"gather.samples", 100.0, {}}}, {}};
  Settings s = resolve(base, fast);
  EXPECT_EQ(s.gather.jnd, 3.0);
  EXPECT_EQ(s.gather.samples, 100);
  EXPECT_EQ(s.image.width, base.image.width);
}

}  // namespace
}  // namespace thrifty::scene
