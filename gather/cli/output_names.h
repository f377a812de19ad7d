#pragma once
/// Where a render writes: the image, and beside it OUT.stats.json, OUT-mesh.png and OUT-samples.exr, where OUT
/// is the image path without its extension.
#include <string>
#include <string_view>

#include "lang/scene/scene.h"

namespace thrifty::cli {

struct OutputPaths {
  std::string image;    ///< out.exr
  std::string stats;    ///< out.stats.json
  std::string mesh;     ///< out-mesh.png
  std::string samples;  ///< out-samples.exr
};

/// `path` without its extension ("renders/out.exr" -> "renders/out"; a dot in a folder name is no extension).
std::string without_extension(const std::string& path);

/// "-NAME" inserted before the extension: ("out.exr", "fast") -> "out-fast.exr".
std::string with_suffix(const std::string& path, std::string_view suffix);

/// The image path of one render: `cli_output` (-o) if not empty, else settings.image.output (already resolved
/// with the variant and --set). A variant's name is added before the extension unless the variant set
/// image.output itself (and -o was not given).
std::string image_path_for(const std::string& cli_output, const scene::Settings& resolved,
                           const scene::Variant* variant);

/// The image path and the files written beside it.
OutputPaths output_paths_for(const std::string& image_path);

}  // namespace thrifty::cli
