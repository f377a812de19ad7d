#include "gather/image/compare.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <glm/common.hpp>

#include "gather/image/cielab.h"

namespace thrifty::gather {
namespace {

// Pixel radiance at exposure 1 is the display value that gather/image/cielab.h maps to CIELAB.
double pixel_delta_e(glm::vec3 a, glm::vec3 b) { return delta_e(to_lab(a), to_lab(b)); }

}  // namespace

std::optional<ImageDifference> compare_images(const Image& a, const Image& b, std::string& error) {
  if (a.width != b.width || a.height != b.height) {
    error = "the images differ in size: " + std::to_string(a.width) + " x " + std::to_string(a.height) + " and " +
            std::to_string(b.width) + " x " + std::to_string(b.height);
    return std::nullopt;
  }
  if (a.pixels.empty()) {
    error = "the images are empty";
    return std::nullopt;
  }
  ImageDifference d;
  std::vector<double> de(a.pixels.size());
  double squares = 0.0, sum_de = 0.0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i) {
    for (int c = 0; c < 3; ++c) {
      double diff = static_cast<double>(a.pixels[i][c]) - b.pixels[i][c];
      squares += diff * diff;
    }
    de[i] = pixel_delta_e(a.pixels[i], b.pixels[i]);
    sum_de += de[i];
    d.max_delta_e = std::max(d.max_delta_e, de[i]);
  }
  double n = static_cast<double>(a.pixels.size());
  d.rmse = std::sqrt(squares / (3.0 * n));
  d.mean_delta_e = sum_de / n;
  // Nearest rank: the smallest value with at least 99% of the pixels at or below it.
  std::size_t rank = (99 * de.size() + 99) / 100;
  std::size_t index = std::clamp<std::size_t>(rank, 1, de.size()) - 1;
  std::nth_element(de.begin(), de.begin() + static_cast<std::ptrdiff_t>(index), de.end());
  d.p99_delta_e = de[index];
  return d;
}

Image difference_image(const Image& a, const Image& b, double scale) {
  Image out(a.width, a.height);
  for (std::size_t i = 0; i < out.pixels.size() && i < b.pixels.size(); ++i)
    out.pixels[i] = glm::abs(a.pixels[i] - b.pixels[i]) * static_cast<float>(scale);
  return out;
}

}  // namespace thrifty::gather
