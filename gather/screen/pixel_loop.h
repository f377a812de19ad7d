#pragma once
/// The parallel loop over an image's pixels (16 x 16 tiles) and the placement of samples inside a pixel.
/// Each pixel's work must depend only on its own index and the seed, so images are bit-identical whatever the
/// thread count.
#include <cstddef>
#include <functional>
#include <string_view>

#include <glm/vec2.hpp>

#include "gather/screen/pixel_sampling.h"
#include "lang/scene/progress.h"

namespace thrifty::gather {

inline constexpr int kTileSize = 16;  ///< tile edge in pixels

/// A rectangle of pixels, [x0, x1) x [y0, y1): a tile of a split image, or the whole image.
struct PixelRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;

  int width() const { return x1 - x0; }
  int height() const { return y1 - y0; }
  std::size_t area() const { return static_cast<std::size_t>(width()) * static_cast<std::size_t>(height()); }
  bool operator==(const PixelRect&) const = default;
};

/// Calls shade(x, y) exactly once for every pixel of a width x height image, tiles in parallel on the caller's
/// TBB arena. Reports `phase` to `progress` (one unit per tile). Returns false, with some pixels never shaded,
/// if progress.cancelled() became true. `shade` must be safe to call concurrently for different pixels.
bool for_each_pixel(int width, int height, std::string_view phase, scene::Progress& progress,
                    const std::function<void(int x, int y)>& shade);

/// for_each_pixel over the pixels of `rect` only (image coordinates; 16 x 16 tiles from its corner).
bool for_each_pixel_in(const PixelRect& rect, std::string_view phase, scene::Progress& progress,
                       const std::function<void(int x, int y)>& shade);

/// Continuous image position of sample `k` of pixel (x, y): the pixel centre if antialias == 1, else a jittered
/// point in stratum k mod antialias^2 of the antialias x antialias grid (jitter drawn from `rng`).
glm::vec2 sample_position(int x, int y, int k, int antialias, SampleRng& rng);

/// Linear pixel index, the key of the pixel's random streams.
inline std::uint64_t pixel_index(int x, int y, int width) {
  return static_cast<std::uint64_t>(y) * static_cast<std::uint64_t>(width) + static_cast<std::uint64_t>(x);
}

}  // namespace thrifty::gather
