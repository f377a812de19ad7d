#include <gtest/gtest.h>

#include <cmath>

#include "gather/image/image_io.h"
#include "tests/unit/temp_dir.h"

namespace thrifty::gather {
namespace {

Image ramp(int w, int h) {
  Image image(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) image.at(x, y) = glm::vec3(x * 0.13f, y * 0.29f + 0.001f, 0.5f * (x + y) / (w + h));
  return image;
}

TEST(ImageIo, FormatsFromExtensions) {
  // Extensions map to formats case-insensitively; others are unknown.
  EXPECT_EQ(image_format_for("a.EXR"), ImageFormat::exr);
  EXPECT_EQ(image_format_for("d/a.jpeg"), ImageFormat::jpg);
  EXPECT_EQ(image_format_for("a.pfm"), ImageFormat::pfm);
  EXPECT_FALSE(image_format_for("a.tif"));
  EXPECT_FALSE(image_format_for("dir.exr/a"));
  EXPECT_TRUE(is_display_format(ImageFormat::png));
  EXPECT_FALSE(is_display_format(ImageFormat::hdr));
}

TEST(ImageIo, SrgbCurve) {
  // The sRGB curve's fixed points and its inverse.
  EXPECT_FLOAT_EQ(srgb_from_linear(0.0f), 0.0f);
  EXPECT_FLOAT_EQ(srgb_from_linear(1.0f), 1.0f);
  EXPECT_FLOAT_EQ(srgb_from_linear(2.0f), 1.0f);
  EXPECT_FLOAT_EQ(srgb_from_linear(NAN), 0.0f);
  EXPECT_NEAR(srgb_from_linear(0.18f), 0.4614f, 1e-4f);
  for (float v : {0.001f, 0.02f, 0.18f, 0.5f, 0.9f}) EXPECT_NEAR(linear_from_srgb(srgb_from_linear(v)), v, 1e-5f);
}

TEST(ImageIo, ExrRoundTripIsExact) {
  // .exr stores 32-bit float: every pixel comes back bit for bit, rows in order.
  test::TempDir dir("io-exr");
  Image image = ramp(7, 5);
  ASSERT_FALSE(write_image(dir.file("a.exr"), image, 3.0));
  ReadImageResult back = read_image(dir.file("a.exr"));
  ASSERT_TRUE(back.ok()) << back.error;
  ASSERT_EQ(back.image.width, 7);
  ASSERT_EQ(back.image.height, 5);
  for (std::size_t i = 0; i < image.pixels.size(); ++i) EXPECT_EQ(back.image.pixels[i], image.pixels[i]);
}

TEST(ImageIo, PfmRoundTripIsExact) {
  // .pfm stores 32-bit float and keeps row 0 at the top.
  test::TempDir dir("io-pfm");
  Image image = ramp(4, 3);
  ASSERT_FALSE(write_image(dir.file("a.pfm"), image));
  ReadImageResult back = read_image(dir.file("a.pfm"));
  ASSERT_TRUE(back.ok()) << back.error;
  for (std::size_t i = 0; i < image.pixels.size(); ++i) EXPECT_EQ(back.image.pixels[i], image.pixels[i]);
}

TEST(ImageIo, HdrRoundTripWithinRgbe) {
  // .hdr keeps about 1% (shared-exponent 8-bit mantissas) of the brightest channel.
  test::TempDir dir("io-hdr");
  Image image = ramp(4, 3);
  ASSERT_FALSE(write_image(dir.file("a.hdr"), image));
  ReadImageResult back = read_image(dir.file("a.hdr"));
  ASSERT_TRUE(back.ok()) << back.error;
  for (std::size_t i = 0; i < image.pixels.size(); ++i) {
    float peak = std::max({image.pixels[i].x, image.pixels[i].y, image.pixels[i].z});
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(back.image.pixels[i][c], image.pixels[i][c], 0.01f * peak + 1e-6f);
  }
}

TEST(ImageIo, PngRoundTripWithinOneStep) {
  // .png stores exposure * radiance through the sRGB curve in 8 bits: back within 1/255 in display value.
  test::TempDir dir("io-png");
  Image image = ramp(6, 4);
  const double exposure = 0.8;
  ASSERT_FALSE(write_image(dir.file("a.png"), image, exposure));
  ReadImageResult back = read_image(dir.file("a.png"));
  ASSERT_TRUE(back.ok()) << back.error;
  for (std::size_t i = 0; i < image.pixels.size(); ++i)
    for (int c = 0; c < 3; ++c) {
      float want = srgb_from_linear(static_cast<float>(exposure * image.pixels[i][c]));
      EXPECT_NEAR(srgb_from_linear(back.image.pixels[i][c]), want, 0.5f / 255.0f + 1e-6f);
    }
}

TEST(ImageIo, JpgRoundTripIsClose) {
  // .jpg is lossy: a flat grey comes back within a few steps.
  test::TempDir dir("io-jpg");
  Image image(16, 16, glm::vec3(0.18f));
  ASSERT_FALSE(write_image(dir.file("a.jpg"), image));
  ReadImageResult back = read_image(dir.file("a.jpg"));
  ASSERT_TRUE(back.ok()) << back.error;
  for (const glm::vec3& p : back.image.pixels)
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(srgb_from_linear(p[c]), srgb_from_linear(0.18f), 3.0f / 255.0f);
}

TEST(ImageIo, ErrorsNameThePath) {
  // Unknown formats and missing files are errors naming the path, never exceptions.
  test::TempDir dir("io-errors");
  EXPECT_EQ(*write_image(dir.file("a.bmp"), Image(1, 1)),
            "cannot write '" + dir.file("a.bmp") + "': unknown image format; known: .exr .hdr .pfm .png .jpg");
  ReadImageResult missing = read_image(dir.file("none.exr"));
  EXPECT_FALSE(missing.ok());
  EXPECT_EQ(missing.error.rfind("cannot read '" + dir.file("none.exr") + "'", 0), 0u) << missing.error;
  EXPECT_TRUE(write_image(dir.file("no/such/folder.exr"), Image(1, 1)));
  EXPECT_TRUE(write_image(dir.file("empty.exr"), Image()));
}

}  // namespace
}  // namespace thrifty::gather
