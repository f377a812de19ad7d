#pragma once
/// A render split into pixel rectangles (the tiles of MPI ranks and of farm jobs): prepared once for the whole
/// image, then asked for any rectangle, in any order, in any process. The final gather's preparation (which
/// corners get the vertex pass, the classification) is decided from the pixel samples of the whole image, counted
/// up front, never from a tile's own: so a pixel's value depends only on its position and the seed, and the tiles
/// of any split stitch to the image render() draws, bit for bit.
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "gather/render.h"
#include "gather/screen/pixel_loop.h"

namespace thrifty::gather {

/// One rectangle's pixels: radiance and, for methods thrifty and brute, the samples each pixel spent.
struct TilePixels {
  PixelRect rect;
  std::vector<glm::vec3> radiance;    ///< rect.area(), row-major inside the rectangle
  std::vector<SampleCounts> counts;   ///< rect.area() (thrifty, brute) or empty
};

/// An image and its per-pixel sample counts, stitched from tiles.
struct StitchedImage {
  Image image;
  std::vector<SampleCounts> counts;   ///< width * height, or empty if no tile had counts
  std::size_t pixels_covered = 0;     ///< pixels written; width * height when the tiles cover the image once
};

/// Copies each tile into a width x height image (pure; `thrifty merge` uses it without a scene).
StitchedImage stitch(std::span<const TilePixels> tiles, int width, int height);

class TiledRender {
 public:
  /// Does everything before the pixels: the visible-triangle counts of the whole image and, for thrifty and brute,
  /// the final gather's preparation. `request` (and what it points to) must outlive this object.
  TiledRender(const RenderRequest& request, scene::Progress& progress);
  ~TiledRender();
  TiledRender(const TiledRender&) = delete;
  TiledRender& operator=(const TiledRender&) = delete;

  /// Empty if the render can start; else why not (as RenderOutput::error).
  const std::string& error() const;
  /// False with gather.coherence: its lattice spans the image, so only the whole image may be asked for.
  bool splits() const;
  int width() const;
  int height() const;

  /// The pixels of `rect` (inside the image). Parallel on the caller's TBB arena; one call at a time. Stops
  /// early, leaving pixels black, if progress.cancelled().
  TilePixels render(const PixelRect& rect, scene::Progress& progress) const;

  /// The per-point timings of this process's render() calls so far.
  PointTimes point_times() const;

  /// What render() returns, from tiles that cover the image once; `points`: the per-point timings summed over
  /// every process that rendered tiles. Draws the mesh image if the request asked for it.
  RenderOutput assemble(std::span<const TilePixels> tiles, const PointTimes& points, scene::Progress& progress) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace thrifty::gather
