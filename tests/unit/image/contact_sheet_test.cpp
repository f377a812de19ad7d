#include "gather/image/contact_sheet.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <set>

#include "gather/image/label_font.h"

namespace thrifty::gather {
namespace {

int ink(const GlyphRows& rows) {
  int n = 0;
  for (std::uint8_t r : rows) n += std::popcount(static_cast<unsigned>(r));
  return n;
}

int pixels_unlike(const Image& image, glm::vec3 background) {
  int n = 0;
  for (const glm::vec3& p : image.pixels) n += p != background;
  return n;
}

TEST(LabelFont, EveryPrintableGlyphIsDistinctAndFitsFiveColumns) {
  // Space is blank; every other printable character has ink within 5 columns, and no two glyphs are alike.
  EXPECT_EQ(ink(glyph_rows(' ')), 0);
  std::set<GlyphRows> seen;
  for (int c = 33; c <= 126; ++c) {
    const GlyphRows& rows = glyph_rows(static_cast<char>(c));
    EXPECT_GT(ink(rows), 0) << static_cast<char>(c);
    for (std::uint8_t r : rows) EXPECT_LT(r, 32) << static_cast<char>(c);
    EXPECT_TRUE(seen.insert(rows).second) << "glyph of '" << static_cast<char>(c) << "' repeats an earlier one";
  }
  EXPECT_EQ(glyph_rows('\n'), glyph_rows('?'));
  EXPECT_EQ(glyph_rows(static_cast<char>(200)), glyph_rows('?'));
}

TEST(LabelFont, DrawnInkMatchesTheGlyphsAndWidth) {
  // Drawing "Hi" sets exactly the glyphs' ink pixels (times scale squared) and nothing past text_width.
  EXPECT_EQ(text_width(""), 0);
  EXPECT_EQ(text_width("Hi"), 11);
  EXPECT_EQ(text_width("Hi", 2), 22);
  for (int scale : {1, 2}) {
    Image image(40, 24);
    draw_text(image, 1, 2, "Hi", glm::vec3(1.0f), scale);
    int expected = (ink(glyph_rows('H')) + ink(glyph_rows('i'))) * scale * scale;
    EXPECT_EQ(pixels_unlike(image, glm::vec3(0.0f)), expected);
    for (int y = 0; y < image.height; ++y)
      for (int x = 1 + text_width("Hi", scale); x < image.width; ++x) EXPECT_EQ(image.at(x, y), glm::vec3(0.0f));
  }
}

TEST(LabelFont, TextIsClippedAtTheEdges) {
  // Text partly outside the image draws only the pixels inside it.
  Image image(4, 4);
  draw_text(image, -3, -3, "MM", glm::vec3(1.0f));
  draw_text(image, 2, 2, "MM", glm::vec3(1.0f));
  EXPECT_GT(pixels_unlike(image, glm::vec3(0.0f)), 0);
}

TEST(ContactSheet, FittedSizes) {
  // Large pictures shrink to fit 320 x 320 keeping their aspect; small ones grow by a whole factor to >= 128 wide.
  SheetLayout layout;
  auto size = [&](int w, int h) {
    PictureSize s = fitted_size(w, h, layout);
    return std::make_pair(s.width, s.height);
  };
  EXPECT_EQ(size(640, 480), std::make_pair(320, 240));
  EXPECT_EQ(size(100, 400), std::make_pair(80, 320));
  EXPECT_EQ(size(32, 24), std::make_pair(128, 96));
  EXPECT_EQ(size(200, 100), std::make_pair(200, 100));
  EXPECT_EQ(size(100, 300), std::make_pair(100, 300));
  EXPECT_EQ(size(1, 1), std::make_pair(128, 128));
  EXPECT_EQ(size(0, 5), std::make_pair(0, 0));
}

TEST(ContactSheet, FitPictureAveragesDisplayValues) {
  // Shrinking averages exposure * radiance clamped to [0, 1] over the area; enlarging by 2 copies pixels.
  Image image(2, 2);
  image.at(0, 0) = glm::vec3(0.2f);
  image.at(1, 0) = glm::vec3(0.4f);
  image.at(0, 1) = glm::vec3(5.0f);  // clamped to 1 after exposure
  image.at(1, 1) = glm::vec3(NAN);   // shown black
  Image one = fit_picture(image, 1.0, 1, 1);
  EXPECT_NEAR(one.at(0, 0).x, (0.2f + 0.4f + 1.0f + 0.0f) / 4.0f, 1e-6f);
  Image half = fit_picture(image, 0.5, 1, 1);
  EXPECT_NEAR(half.at(0, 0).y, (0.1f + 0.2f + 1.0f + 0.0f) / 4.0f, 1e-6f);
  Image big = fit_picture(image, 1.0, 4, 4);
  EXPECT_FLOAT_EQ(big.at(1, 1).x, 0.2f);
  EXPECT_FLOAT_EQ(big.at(3, 0).x, 0.4f);
  EXPECT_FLOAT_EQ(big.at(0, 3).x, 1.0f);
  Image thirds = fit_picture(Image(3, 1, glm::vec3(0.3f)), 1.0, 2, 1);
  EXPECT_NEAR(thirds.at(1, 0).z, 0.3f, 1e-6f);
}

TEST(ContactSheet, SizeFollowsPicturesAndCaptions) {
  // Two 32 x 24 pictures grow to 128 x 96; columns take the widest caption; rows the tallest picture + caption.
  Image a(32, 24, glm::vec3(0.5f)), b(32, 24, glm::vec3(0.1f));
  std::string wide(30, 'x');  // 179 pixels
  std::vector<std::vector<SheetCell>> rows{{{&a, 1.0, {"a", wide}}, {&b, 1.0, {"b"}}}, {{nullptr, 1.0, {}}}};
  Image sheet = contact_sheet({"title"}, rows);
  int column = text_width(wide);
  EXPECT_EQ(sheet.width, 8 + 2 * (column + 8));
  EXPECT_EQ(sheet.height, 8 + (kLineHeight + 8) + (96 + 4 + 2 * kLineHeight) + 8 + 0 + 8);
  // The first picture is centred in its column, below the title.
  int left = 8 + (column - 128) / 2, top = 8 + kLineHeight + 8;
  EXPECT_FLOAT_EQ(sheet.at(left, top).x, 0.5f);
  EXPECT_FLOAT_EQ(sheet.at(left + 127, top + 95).x, 0.5f);
  EXPECT_NE(sheet.at(left - 1, top).x, 0.5f);
}

TEST(ContactSheet, CaptionsChangePixels) {
  // Different caption texts of the same length give sheets of the same size that differ under the picture only.
  Image a(40, 30, glm::vec3(0.25f));
  Image one = contact_sheet({}, {{{&a, 1.0, {"fast", "1.00 s"}}}});
  Image two = contact_sheet({}, {{{&a, 1.0, {"slow", "2.00 s"}}}});
  ASSERT_EQ(one.width, two.width);
  ASSERT_EQ(one.height, two.height);
  int differing = 0, above_caption = 0;
  for (int y = 0; y < one.height; ++y)
    for (int x = 0; x < one.width; ++x)
      if (one.at(x, y) != two.at(x, y)) {
        ++differing;
        above_caption += y < 8 + 120 + 4;
      }
  EXPECT_GT(differing, 10);
  EXPECT_EQ(above_caption, 0);
  Image bare = contact_sheet({}, {{{&a, 1.0, {}}}});
  EXPECT_LT(bare.height, one.height);
}

}  // namespace
}  // namespace thrifty::gather
