#include "gather/screen/pixel_loop.h"

#include <algorithm>
#include <cstdint>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace thrifty::gather {

bool for_each_pixel(int width, int height, std::string_view phase, scene::Progress& progress,
                    const std::function<void(int x, int y)>& shade) {
  return for_each_pixel_in(PixelRect{0, 0, width, height}, phase, progress, shade);
}

bool for_each_pixel_in(const PixelRect& rect, std::string_view phase, scene::Progress& progress,
                       const std::function<void(int x, int y)>& shade) {
  if (rect.width() <= 0 || rect.height() <= 0) return true;
  int tiles_x = (rect.width() + kTileSize - 1) / kTileSize;
  int tiles_y = (rect.height() + kTileSize - 1) / kTileSize;
  int tiles = tiles_x * tiles_y;
  progress.begin(phase, static_cast<std::uint64_t>(tiles));
  tbb::parallel_for(tbb::blocked_range<int>(0, tiles, 1), [&](const tbb::blocked_range<int>& range) {
    for (int tile = range.begin(); tile != range.end(); ++tile) {
      if (progress.cancelled()) return;
      int x0 = rect.x0 + (tile % tiles_x) * kTileSize, y0 = rect.y0 + (tile / tiles_x) * kTileSize;
      int x1 = std::min(x0 + kTileSize, rect.x1), y1 = std::min(y0 + kTileSize, rect.y1);
      for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) shade(x, y);
      progress.advance(1);
    }
  });
  progress.end();
  return !progress.cancelled();
}

glm::vec2 sample_position(int x, int y, int k, int antialias, SampleRng& rng) {
  if (antialias <= 1) return {static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f};
  int stratum = k % (antialias * antialias);
  glm::vec2 jitter = rng.uniform2();
  float n = static_cast<float>(antialias);
  return {static_cast<float>(x) + (static_cast<float>(stratum % antialias) + jitter.x) / n,
          static_cast<float>(y) + (static_cast<float>(stratum / antialias) + jitter.y) / n};
}

}  // namespace thrifty::gather
