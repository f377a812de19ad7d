#pragma once
/// The image files of POV-Ray's image_map, read through OpenImageIO (private to lang/image_file.cpp) and decoded to
/// the linear RGB the renderer computes in (docs/povray.md, "image_map").
#include <memory>
#include <string>

#include "lang/scene/texture.h"

namespace thrifty::lang {

/// How an image file's integer values become linear reflectances.
struct ImageDecoding {
  enum class Kind {
    automatic,  ///< the file's own gamma (a PNG's gAMA), else the sRGB curve; float files (EXR, HDR) as they are
    srgb,       ///< the sRGB curve
    power,      ///< `gamma G`: value^G
    raw,        ///< POV-Ray 3.6 and older (a scene of #version < 3.7): the values as they are
  };
  Kind kind = Kind::automatic;
  float gamma = 1.0f;
};

struct ImageFileResult {
  std::shared_ptr<const scene::TextureImage> image;  ///< null on failure
  std::string error;                                  ///< why it failed: the reason only, without the path
  bool had_alpha = false;                             ///< an alpha channel was dropped
};

/// Reads `path` (at most 2^24 pixels) as linear RGB; a grey image gives three equal channels.
ImageFileResult read_image_file(const std::string& path, ImageDecoding decoding);

}  // namespace thrifty::lang
