// 2-D drawing on an Image: filled rectangles, thick lines, discs and text in the project's bitmap
// font (render/font.h), scaled up by a whole factor. Enough for stick figures and captions drawn
// without OpenGL (the reward view, docs/render.md). Coordinates are pixels, x right, y down;
// whatever falls outside the image is clipped.
#pragma once

#include <array>
#include <cstdint>
#include <string_view>

#include "render/image.h"

namespace flam::render {

using Rgb = std::array<uint8_t, 3>;

void FillRect(Image& image, int x, int y, int w, int h, Rgb colour);
// A line of `width` pixels with round ends, from (x0, y0) to (x1, y1).
void DrawLine(Image& image, double x0, double y0, double x1, double y1, double width, Rgb colour);
void DrawDisc(Image& image, double cx, double cy, double radius, Rgb colour);
// Text with its top-left corner at (x, y), glyph cells of 6 x 10 pixels times `scale`.
void DrawText(Image& image, int x, int y, std::string_view text, Rgb colour, int scale = 1);
// The width in pixels DrawText takes for `text`.
int TextWidth(std::string_view text, int scale = 1);

}  // namespace flam::render
