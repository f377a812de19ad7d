#pragma once
/// The mean Rec. 709 luminance of an image's pixels (0 for an empty image): the figure the whole-scene gather tests
/// compare between methods.
#include "gather/image/image.h"
#include "lang/numerics/luminance.h"

namespace thrifty::gather {

inline double mean_luminance(const Image& image) {
  double sum = 0.0;
  for (const glm::vec3& p : image.pixels) sum += numerics::luminance(p);
  return image.pixels.empty() ? 0.0 : sum / static_cast<double>(image.pixels.size());
}

}  // namespace thrifty::gather
