// Embedded bitmap font for captions and labels drawn on frames (render/canvas.h): printable ASCII
// in 6x10 px cells (a 5 px wide glyph plus one column of spacing; row 0 is blank, rows 1-7 hold
// capitals and digits, rows 8-9 descenders).
#pragma once

#include <array>
#include <cstdint>

namespace flam::render {

inline constexpr int kGlyphCellWidth = 6;
inline constexpr int kGlyphCellHeight = 10;

// The rows of `c`'s glyph, top to bottom; bit 4 is the leftmost pixel. Characters outside printable
// ASCII (32-126) get the glyph of '?'.
const std::array<std::uint8_t, kGlyphCellHeight>& Glyph(char c);

}  // namespace flam::render
