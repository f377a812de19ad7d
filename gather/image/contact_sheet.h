#pragma once
/// A contact sheet: pictures laid out in a grid, each with caption lines drawn under it in the built-in label
/// font (gather/image/label_font.h). The sheet holds linear display values in [0, 1] (each picture's exposure already
/// applied and clamped), so writing it as .png at exposure 1 gives each picture the display values its own PNG
/// would have. Pure; thread-safe.
#include <string>
#include <vector>

#include "gather/image/image.h"

namespace thrifty::gather {

/// One cell of the grid.
struct SheetCell {
  const Image* image = nullptr;      ///< linear radiance, not owned; null leaves the picture area empty
  double exposure = 1.0;             ///< display value = exposure * radiance, clamped to [0, 1]
  std::vector<std::string> caption;  ///< lines under the picture, the first drawn brighter
};

/// Sizes of the grid, in pixels of the sheet.
struct SheetLayout {
  int max_picture_width = 320;  ///< larger pictures are scaled down (area average) to fit
  int max_picture_height = 320;
  int min_picture_width = 128;  ///< smaller pictures are enlarged by a whole factor (pixel copies)
  int margin = 8;               ///< around the sheet and between cells
};

/// A picture's size on the sheet, in pixels.
struct PictureSize {
  int width = 0;
  int height = 0;
};

/// The size a width x height picture is shown at: scaled down to fit the largest size keeping its aspect ratio
/// (each side at least 1), or enlarged by the smallest whole factor that makes it min_picture_width wide, as far
/// as the largest size allows. 0 x 0 for an empty picture.
PictureSize fitted_size(int width, int height, const SheetLayout& layout);

/// `image` as display values (exposure applied, clamped to [0, 1]), resampled to width x height by averaging the
/// area each new pixel covers (pixel copies when enlarging by a whole factor).
Image fit_picture(const Image& image, double exposure, int width, int height);

/// The sheet: `title` lines at the top, then `rows` of cells. Every column has the width of the widest cell
/// (picture or caption); each row is as tall as its tallest picture plus its longest caption. Pictures are
/// centred in their cells, captions left-aligned under them.
Image contact_sheet(const std::vector<std::string>& title, const std::vector<std::vector<SheetCell>>& rows,
                    const SheetLayout& layout = {});

}  // namespace thrifty::gather
