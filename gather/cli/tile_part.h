#pragma once
/// Farm tiles (`render --tile I/N`, `thrifty merge`): the fixed split of an image into N bands of rows, and the
/// part file one tile is written to. A part is self-describing: the image size, the split and the tile, the hash
/// of the scene (its solution key: geometry, materials, radiosity settings and seed) and of every setting that
/// changes pixels (image, gather, camera), and a checksum, so that merge refuses parts that do not belong together.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "gather/tiled_render.h"
#include "lang/scene/scene.h"
#include "lang/scene/settings.h"
#include "solver/input_geometry.h"

namespace thrifty::cli {

/// Tile `index` of `count` (0 <= index < count): rows [floor(index H / count), floor((index + 1) H / count)), the
/// whole width. Every row belongs to exactly one tile; no tile is empty when count <= H.
gather::PixelRect farm_tile(int index, int count, int width, int height);

/// What identifies the render a part belongs to.
struct PartIdentity {
  std::uint64_t scene_hash = 0;     ///< solver::solution_key(...).combined(): geometry, materials, radiosity, seed
  std::uint64_t settings_hash = 0;  ///< every setting but threads and the output names, and the camera
  std::int32_t width = 0, height = 0;
  std::int32_t count = 0;           ///< N of the split
  std::int32_t antialias = 1;       ///< points per pixel = antialias^2 (for the sample means)
  std::int32_t samples = 0;         ///< gather.samples (N of the gather)
  double exposure = 1.0;            ///< image.exposure, for a merged .png or .jpg
  std::string method;               ///< gather.method, for messages

  bool operator==(const PartIdentity&) const = default;
};

/// The identity of a render with `settings` from `camera` over `geometry`, split into `count` tiles.
PartIdentity part_identity(const solver::InputGeometry& geometry, const scene::Settings& settings,
                           const scene::Camera& camera, int count);

/// One tile as written to its part file.
struct TilePart {
  PartIdentity identity;
  std::int32_t index = 0;
  double seconds = 0.0;       ///< wall seconds of the render that wrote it, from the radiosity step
  gather::TilePixels pixels;
};

/// The part file's name for an image path and a tile: "renders/box.exr" -> "renders/box.tile-2-of-7.part".
std::string part_path_for(const std::string& image_path, int index, int count);

/// The bytes of a part file (little-endian, with a checksum over all before the last 8 bytes).
std::vector<std::uint8_t> encode_part(const TilePart& part);

/// Reads encode_part()'s bytes; nullopt and `error` (a phrase after the file name: "is not a thrifty part file")
/// on any defect.
std::optional<TilePart> decode_part(const std::vector<std::uint8_t>& bytes, std::string& error);

}  // namespace thrifty::cli
