#pragma once
/// A small built-in bitmap font for labels drawn into images (the comparison sheet's captions): 5 x 7 glyphs with
/// one descender row, for ASCII 32..126, advancing 6 pixels. No font files, no dependencies. Pure; thread-safe.
#include <array>
#include <cstdint>
#include <glm/vec3.hpp>
#include <string_view>

#include "gather/image/image.h"

namespace thrifty::gather {

inline constexpr int kGlyphWidth = 5;    ///< pixels of ink per glyph, at scale 1
inline constexpr int kGlyphHeight = 8;   ///< 7 rows down to the baseline, then one descender row
inline constexpr int kGlyphAdvance = 6;  ///< pixels from one glyph's left edge to the next, at scale 1
inline constexpr int kLineHeight = 10;   ///< pixels from one text line's top to the next, at scale 1

/// One glyph: 8 rows, top first; bit 4 of a row is its leftmost pixel, bit 0 its rightmost.
using GlyphRows = std::array<std::uint8_t, kGlyphHeight>;

/// The glyph of `c`; characters outside 32..126 get the glyph of '?'.
const GlyphRows& glyph_rows(char c);

/// Width in pixels of `text` drawn at `scale` (no trailing gap): 0 for empty text.
int text_width(std::string_view text, int scale = 1);

/// Draws `text` with its top-left corner at pixel (x, y), each font pixel a `scale` x `scale` square of
/// `colour`; pixels outside the image are skipped.
void draw_text(Image& image, int x, int y, std::string_view text, glm::vec3 colour, int scale = 1);

}  // namespace thrifty::gather
