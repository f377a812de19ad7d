#include "gather/image/contact_sheet.h"

#include <algorithm>
#include <cmath>
#include <glm/common.hpp>

#include "gather/image/label_font.h"

namespace thrifty::gather {
namespace {

constexpr glm::vec3 kBackground(0.012f);  // linear display value: sRGB 28 of 255
constexpr glm::vec3 kTitleInk(1.0f);
constexpr glm::vec3 kFirstLineInk(0.9f);
constexpr glm::vec3 kCaptionInk(0.5f);  // sRGB 188 of 255
constexpr int kCaptionGap = 4;          // pixels between a picture and its caption

struct Weight {
  int source = 0;
  float weight = 0.0f;
};

// For each of `to` new pixels along one axis, the old pixels it covers and the share of each (summing to 1).
std::vector<std::vector<Weight>> axis_weights(int from, int to) {
  std::vector<std::vector<Weight>> out(static_cast<std::size_t>(to));
  double step = static_cast<double>(from) / to;
  for (int i = 0; i < to; ++i) {
    double a = i * step, b = (i + 1) * step;
    for (int s = static_cast<int>(std::floor(a)); s < from && s < b; ++s) {
      double covered = std::min<double>(b, s + 1) - std::max<double>(a, s);
      if (covered > 1e-9) out[static_cast<std::size_t>(i)].push_back({s, static_cast<float>(covered / step)});
    }
  }
  return out;
}

int caption_width(const SheetCell& cell) {
  int widest = 0;
  for (const std::string& line : cell.caption) widest = std::max(widest, text_width(line));
  return widest;
}

PictureSize cell_picture(const SheetCell& cell, const SheetLayout& layout) {
  if (!cell.image || cell.image->width <= 0 || cell.image->height <= 0) return {};
  return fitted_size(cell.image->width, cell.image->height, layout);
}

void paste(Image& sheet, const Image& picture, int left, int top) {
  for (int y = 0; y < picture.height; ++y)
    for (int x = 0; x < picture.width; ++x) {
      int sx = left + x, sy = top + y;
      if (sx >= 0 && sy >= 0 && sx < sheet.width && sy < sheet.height) sheet.at(sx, sy) = picture.at(x, y);
    }
}

// One row's size: its tallest picture and its longest caption.
struct RowSize {
  int picture_height = 0;
  int caption_lines = 0;

  int height() const { return picture_height + (caption_lines > 0 ? kCaptionGap + caption_lines * kLineHeight : 0); }
};

RowSize row_size(const std::vector<SheetCell>& row, const SheetLayout& layout) {
  RowSize size;
  for (const SheetCell& cell : row) {
    size.picture_height = std::max(size.picture_height, cell_picture(cell, layout).height);
    size.caption_lines = std::max(size.caption_lines, static_cast<int>(cell.caption.size()));
  }
  return size;
}

void draw_cell(Image& sheet, const SheetCell& cell, int left, int top, int column_width, const RowSize& row,
               const SheetLayout& layout) {
  PictureSize size = cell_picture(cell, layout);
  if (size.width > 0)
    paste(sheet, fit_picture(*cell.image, cell.exposure, size.width, size.height),
          left + (column_width - size.width) / 2, top + (row.picture_height - size.height) / 2);
  int y = top + row.picture_height + kCaptionGap;
  for (std::size_t i = 0; i < cell.caption.size(); ++i, y += kLineHeight)
    draw_text(sheet, left, y, cell.caption[i], i == 0 ? kFirstLineInk : kCaptionInk);
}

}  // namespace

PictureSize fitted_size(int width, int height, const SheetLayout& layout) {
  if (width <= 0 || height <= 0) return {};
  if (width > layout.max_picture_width || height > layout.max_picture_height) {
    double s = std::min(static_cast<double>(layout.max_picture_width) / width,
                        static_cast<double>(layout.max_picture_height) / height);
    return {std::max(1, static_cast<int>(std::lround(width * s))),
            std::max(1, static_cast<int>(std::lround(height * s)))};
  }
  int wanted = (layout.min_picture_width + width - 1) / width;
  int k = std::max(1, std::min({wanted, layout.max_picture_width / width, layout.max_picture_height / height}));
  return {width * k, height * k};
}

Image fit_picture(const Image& image, double exposure, int width, int height) {
  Image out(width, height);
  if (image.width <= 0 || image.height <= 0 || width <= 0 || height <= 0) return out;
  std::vector<std::vector<Weight>> columns = axis_weights(image.width, width);
  std::vector<std::vector<Weight>> rows = axis_weights(image.height, height);
  float e = static_cast<float>(exposure);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      glm::vec3 sum(0.0f);
      for (const Weight& r : rows[static_cast<std::size_t>(y)])
        for (const Weight& c : columns[static_cast<std::size_t>(x)]) {
          glm::vec3 v = glm::clamp(e * image.at(c.source, r.source), 0.0f, 1.0f);
          // NaN fails every comparison and would survive clamp: show it black, as the PNG writer does.
          if (!(v.x >= 0.0f)) v.x = 0.0f;
          if (!(v.y >= 0.0f)) v.y = 0.0f;
          if (!(v.z >= 0.0f)) v.z = 0.0f;
          sum += r.weight * c.weight * v;
        }
      out.at(x, y) = glm::clamp(sum, 0.0f, 1.0f);
    }
  return out;
}

Image contact_sheet(const std::vector<std::string>& title, const std::vector<std::vector<SheetCell>>& rows,
                    const SheetLayout& layout) {
  const int m = layout.margin;
  int column_width = 0, columns = 0;
  int title_width = 0;
  for (const std::string& line : title) title_width = std::max(title_width, text_width(line));
  for (const auto& row : rows) {
    columns = std::max(columns, static_cast<int>(row.size()));
    for (const SheetCell& cell : row)
      column_width = std::max({column_width, cell_picture(cell, layout).width, caption_width(cell)});
  }
  std::vector<RowSize> sizes;
  int height = m + (title.empty() ? 0 : static_cast<int>(title.size()) * kLineHeight + m);
  for (const auto& row : rows) {
    sizes.push_back(row_size(row, layout));
    height += sizes.back().height() + m;
  }
  int width = std::max(m + columns * (column_width + m), 2 * m + title_width);
  Image sheet(width, height, kBackground);
  int y = m;
  for (const std::string& line : title) draw_text(sheet, m, y, line, kTitleInk), y += kLineHeight;
  if (!title.empty()) y += m;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    for (std::size_t c = 0; c < rows[r].size(); ++c)
      draw_cell(sheet, rows[r][c], m + static_cast<int>(c) * (column_width + m), y, column_width, sizes[r], layout);
    y += sizes[r].height() + m;
  }
  return sheet;
}

}  // namespace thrifty::gather
