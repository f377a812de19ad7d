// image_map files through OpenImageIO, the only file of lang that includes it (tests/check_includes.cmake).
#include "lang/image_file.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>
#include <OpenImageIO/imageio.h>

namespace thrifty::lang {
namespace {

constexpr std::int64_t kMaxPixels = std::int64_t(1) << 24;

float srgb_decode(float v) {
  v = std::clamp(v, 0.0f, 1.0f);
  return v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f);
}

std::string oiio_reason(std::string e) {
  while (!e.empty() && (e.back() == '\n' || e.back() == ' ')) e.pop_back();
  return e.empty() ? std::string("not an image file OpenImageIO can read") : e;
}

}  // namespace

ImageFileResult read_image_file(const std::string& path, ImageDecoding decoding) {
  ImageFileResult result;
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);  // the colours as written, not multiplied by alpha
  std::unique_ptr<OIIO::ImageInput> in = OIIO::ImageInput::open(path, &config);
  if (!in) {
    result.error = oiio_reason(OIIO::geterror());
    return result;
  }
  const OIIO::ImageSpec& spec = in->spec();
  const int channels = spec.nchannels;
  if (spec.width <= 0 || spec.height <= 0 || channels <= 0 || spec.depth > 1) {
    result.error = "the image has no pixels";
    return result;
  }
  if (std::int64_t(spec.width) * spec.height > kMaxPixels) {
    result.error = "the image is " + std::to_string(spec.width) + " x " + std::to_string(spec.height) +
                   " pixels, more than thrifty reads (2^24)";
    return result;
  }
  std::vector<float> data(std::size_t(spec.width) * std::size_t(spec.height) * std::size_t(channels));
  if (!in->read_image(0, 0, 0, channels, OIIO::TypeDesc::FLOAT, data.data())) {
    result.error = oiio_reason(in->geterror());
    return result;
  }
  in->close();
  const bool floating = spec.format.is_floating_point();
  ImageDecoding::Kind kind = decoding.kind;
  float gamma = decoding.gamma;
  if (kind == ImageDecoding::Kind::automatic) {
    const float file_gamma = spec.get_float_attribute("oiio:Gamma", 0.0f);
    const std::string space = spec.get_string_attribute("oiio:ColorSpace");
    if (floating) {
      kind = ImageDecoding::Kind::raw;
    } else if (file_gamma > 0.0f && std::abs(file_gamma - 1.0f) > 1e-3f && space != "sRGB") {
      kind = ImageDecoding::Kind::power;
      gamma = file_gamma;
    } else if (file_gamma > 0.0f && std::abs(file_gamma - 1.0f) <= 1e-3f) {
      kind = ImageDecoding::Kind::raw;  // a file that says it is linear
    } else {
      kind = ImageDecoding::Kind::srgb;
    }
  }
  auto decode = [&](float v) {
    if (!std::isfinite(v)) return 0.0f;
    switch (kind) {
      case ImageDecoding::Kind::srgb: return srgb_decode(v);
      case ImageDecoding::Kind::power: return std::pow(std::max(v, 0.0f), gamma);
      default: return std::max(v, 0.0f);
    }
  };
  auto image = std::make_shared<scene::TextureImage>();
  image->width = spec.width;
  image->height = spec.height;
  image->texels.resize(std::size_t(spec.width) * std::size_t(spec.height));
  glm::dvec3 sum(0.0);
  const int colour_channels = channels >= 3 ? 3 : 1;
  result.had_alpha = channels == 2 || channels >= 4;
  for (std::size_t i = 0; i < image->texels.size(); ++i) {
    glm::vec3& t = image->texels[i];
    for (int c = 0; c < 3; ++c) t[c] = decode(data[i * std::size_t(channels) + std::size_t(colour_channels == 3 ? c : 0)]);
    sum += glm::dvec3(t);
  }
  image->mean = glm::vec3(sum / double(image->texels.size()));
  result.image = std::move(image);
  return result;
}

}  // namespace thrifty::lang
