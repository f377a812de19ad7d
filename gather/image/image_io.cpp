#include "gather/image/image_io.h"

#include <algorithm>
#include <bit>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <memory>
#include <vector>

#include <OpenImageIO/imageio.h>

namespace thrifty::gather {
namespace {

std::string lower_extension(std::string_view path) {
  std::size_t slash = path.find_last_of('/');
  std::size_t dot = path.find_last_of('.');
  if (dot == std::string_view::npos || (slash != std::string_view::npos && dot < slash)) return {};
  std::string ext(path.substr(dot));
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

std::vector<std::uint8_t> display_bytes(const Image& image, double exposure) {
  std::vector<std::uint8_t> bytes(image.pixels.size() * 3);
  for (std::size_t i = 0; i < image.pixels.size(); ++i)
    for (int c = 0; c < 3; ++c) {
      float v = srgb_from_linear(static_cast<float>(exposure * image.pixels[i][c]));
      bytes[3 * i + c] = static_cast<std::uint8_t>(std::lround(v * 255.0f));
    }
  return bytes;
}

// OpenImageIO 2.4 reads PFM but writes only 8-bit PNM, so PFM is written here: "PF", size, -1 (little-endian),
// then rows of float RGB from the bottom row up.
std::optional<std::string> write_pfm(const std::string& path, const Image& image) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) return "cannot write '" + path + "': " + std::strerror(errno);
  out << "PF\n" << image.width << " " << image.height << "\n-1.0\n";
  static_assert(std::endian::native == std::endian::little, "PFM is written little-endian");
  static_assert(sizeof(glm::vec3) == 3 * sizeof(float), "pixels are packed float RGB");
  for (int y = image.height - 1; y >= 0; --y)
    out.write(reinterpret_cast<const char*>(&image.at(0, y)), static_cast<std::streamsize>(image.width * 12));
  out.close();
  if (!out) return "cannot write '" + path + "': write failed";
  return std::nullopt;
}

std::string oiio_error(const OIIO::ImageOutput* out) {
  std::string e = out ? out->geterror() : OIIO::geterror();
  return e.empty() ? std::string("unknown error") : e;
}

}  // namespace

std::optional<ImageFormat> image_format_for(std::string_view path) {
  std::string ext = lower_extension(path);
  if (ext == ".exr") return ImageFormat::exr;
  if (ext == ".hdr") return ImageFormat::hdr;
  if (ext == ".pfm") return ImageFormat::pfm;
  if (ext == ".png") return ImageFormat::png;
  if (ext == ".jpg" || ext == ".jpeg") return ImageFormat::jpg;
  return std::nullopt;
}

std::string_view known_image_extensions() { return ".exr .hdr .pfm .png .jpg"; }

bool is_display_format(ImageFormat format) { return format == ImageFormat::png || format == ImageFormat::jpg; }

float srgb_from_linear(float linear) {
  float x = std::isnan(linear) ? 0.0f : std::clamp(linear, 0.0f, 1.0f);
  return x <= 0.0031308f ? 12.92f * x : 1.055f * std::pow(x, 1.0f / 2.4f) - 0.055f;
}

float linear_from_srgb(float encoded) {
  float x = std::clamp(encoded, 0.0f, 1.0f);
  return x <= 0.04045f ? x / 12.92f : std::pow((x + 0.055f) / 1.055f, 2.4f);
}

std::optional<std::string> write_image(const std::string& path, const Image& image, double exposure) {
  std::optional<ImageFormat> format = image_format_for(path);
  if (!format)
    return "cannot write '" + path + "': unknown image format; known: " + std::string(known_image_extensions());
  if (image.width <= 0 || image.height <= 0 ||
      image.pixels.size() != static_cast<std::size_t>(image.width) * image.height)
    return "cannot write '" + path + "': the image is empty";
  if (*format == ImageFormat::pfm) return write_pfm(path, image);
  std::unique_ptr<OIIO::ImageOutput> out = OIIO::ImageOutput::create(path);
  if (!out) return "cannot write '" + path + "': " + oiio_error(nullptr);
  bool display = is_display_format(*format);
  OIIO::ImageSpec spec(image.width, image.height, 3, display ? OIIO::TypeDesc::UINT8 : OIIO::TypeDesc::FLOAT);
  if (*format == ImageFormat::jpg) spec.attribute("CompressionQuality", 95);
  if (!out->open(path, spec)) return "cannot write '" + path + "': " + oiio_error(out.get());
  bool ok = display ? out->write_image(OIIO::TypeDesc::UINT8, display_bytes(image, exposure).data())
                    : out->write_image(OIIO::TypeDesc::FLOAT, image.pixels.data());
  std::string error = ok ? std::string() : oiio_error(out.get());
  if (!out->close() && ok) error = oiio_error(out.get());
  if (!error.empty()) return "cannot write '" + path + "': " + error;
  return std::nullopt;
}

ReadImageResult read_image(const std::string& path) {
  ReadImageResult result;
  std::optional<ImageFormat> format = image_format_for(path);
  if (!format) {
    result.error = "cannot read '" + path + "': unknown image format; known: " + std::string(known_image_extensions());
    return result;
  }
  std::unique_ptr<OIIO::ImageInput> in = OIIO::ImageInput::open(path);
  if (!in) {
    std::string e = OIIO::geterror();
    result.error = "cannot read '" + path + "': " + (e.empty() ? std::string("unknown error") : e);
    return result;
  }
  const OIIO::ImageSpec& spec = in->spec();
  int channels = spec.nchannels;
  std::vector<float> data(static_cast<std::size_t>(spec.width) * spec.height * channels);
  if (spec.width <= 0 || spec.height <= 0 || channels <= 0 ||
      !in->read_image(0, 0, 0, channels, OIIO::TypeDesc::FLOAT, data.data())) {
    result.error = "cannot read '" + path + "': " + in->geterror();
    return result;
  }
  in->close();
  bool display = is_display_format(*format);
  result.image = Image(spec.width, spec.height);
  for (std::size_t i = 0; i < result.image.pixels.size(); ++i)
    for (int c = 0; c < 3; ++c) {
      float v = data[i * channels + (channels >= 3 ? c : 0)];
      result.image.pixels[i][c] = display ? linear_from_srgb(v) : v;
    }
  return result;
}

}  // namespace thrifty::gather
