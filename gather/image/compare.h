#pragma once
/// Image metrics for `thrifty compare` and the golden tests: RMSE of radiance and CIELAB Delta E (CIE 1976)
/// after mapping linear sRGB radiance to Lab (gather/image/cielab.h) with exposure 1 and a D65 white of luminance 1.
/// Thread-safe.
#include <optional>
#include <string>

#include "gather/image/image.h"

namespace thrifty::gather {

/// How far image b is from image a.
struct ImageDifference {
  double rmse = 0.0;           ///< root mean square of the per-channel radiance difference, over all channels
  double mean_delta_e = 0.0;   ///< mean CIELAB Delta E over pixels
  double p99_delta_e = 0.0;    ///< 99th percentile (nearest rank) of the per-pixel Delta E
  double max_delta_e = 0.0;    ///< largest per-pixel Delta E
};

/// Compares two images of the same size; returns nullopt (and sets `error`) if the sizes differ or are empty.
std::optional<ImageDifference> compare_images(const Image& a, const Image& b, std::string& error);

/// |a - b| * scale per channel, for viewing; the images must have the same size.
Image difference_image(const Image& a, const Image& b, double scale);

}  // namespace thrifty::gather
