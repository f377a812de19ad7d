#pragma once
/// Image files: .exr .hdr .pfm hold linear float radiance; .png .jpg hold 8-bit display values (exposure, then the
/// sRGB curve, clamped). OpenImageIO stays private to image_io.cpp. Thread-safe (no shared state).
#include <optional>
#include <string>
#include <string_view>

#include "gather/image/image.h"

namespace thrifty::gather {

enum class ImageFormat { exr, hdr, pfm, png, jpg };

/// The format named by a path's extension (case-insensitive; .jpeg counts as .jpg), or nullopt.
std::optional<ImageFormat> image_format_for(std::string_view path);

/// The extensions that image_format_for knows, for messages: ".exr .hdr .pfm .png .jpg".
std::string_view known_image_extensions();

/// True for .png and .jpg, which store display values rather than radiance.
bool is_display_format(ImageFormat format);

/// sRGB transfer curve, display value in [0, 1] from linear value (clamped to [0, 1] first; NaN gives 0).
float srgb_from_linear(float linear);
/// Inverse sRGB curve: linear value from display value in [0, 1].
float linear_from_srgb(float encoded);

/// Writes `image` to `path` directly (not atomically; see gather/cli/atomic_file.h) in the format its extension
/// names. `exposure` scales radiance for .png and .jpg only. Returns an error message naming the path, or nullopt.
std::optional<std::string> write_image(const std::string& path, const Image& image, double exposure = 1.0);

/// An image read back as linear RGB, or the reason it could not be read.
struct ReadImageResult {
  Image image;
  std::string error;  ///< empty on success

  bool ok() const { return error.empty(); }
};

/// Reads `path` as linear RGB: .png and .jpg are decoded through the inverse sRGB curve (exposure 1); a grey
/// image is copied to all three channels; channels past the third (alpha) are dropped.
ReadImageResult read_image(const std::string& path);

}  // namespace thrifty::gather
