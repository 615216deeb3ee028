#include "render/canvas.h"

#include <algorithm>
#include <cmath>

#include "render/font.h"

namespace flam::render {
namespace {

void Put(Image& image, int x, int y, Rgb c) {
  if (x < 0 || y < 0 || x >= image.width || y >= image.height) return;
  uint8_t* p = image.Pixel(x, y);
  p[0] = c[0], p[1] = c[1], p[2] = c[2];
}

}  // namespace

void FillRect(Image& image, int x, int y, int w, int h, Rgb colour) {
  for (int yy = std::max(y, 0); yy < std::min(y + h, image.height); ++yy) {
    for (int xx = std::max(x, 0); xx < std::min(x + w, image.width); ++xx)
      Put(image, xx, yy, colour);
  }
}

void DrawLine(Image& image, double x0, double y0, double x1, double y1, double width, Rgb colour) {
  const double r = width / 2;
  const double dx = x1 - x0, dy = y1 - y0, len2 = dx * dx + dy * dy;
  const int xa = static_cast<int>(std::floor(std::min(x0, x1) - r));
  const int xb = static_cast<int>(std::ceil(std::max(x0, x1) + r));
  const int ya = static_cast<int>(std::floor(std::min(y0, y1) - r));
  const int yb = static_cast<int>(std::ceil(std::max(y0, y1) + r));
  for (int y = std::max(ya, 0); y <= std::min(yb, image.height - 1); ++y) {
    for (int x = std::max(xa, 0); x <= std::min(xb, image.width - 1); ++x) {
      // Distance from the pixel centre to the segment.
      const double px = x + 0.5 - x0, py = y + 0.5 - y0;
      const double t = len2 > 0 ? std::clamp((px * dx + py * dy) / len2, 0.0, 1.0) : 0.0;
      const double ex = px - t * dx, ey = py - t * dy;
      if (ex * ex + ey * ey <= r * r) Put(image, x, y, colour);
    }
  }
}

void DrawDisc(Image& image, double cx, double cy, double radius, Rgb colour) {
  DrawLine(image, cx, cy, cx, cy, 2 * radius, colour);
}

void DrawText(Image& image, int x, int y, std::string_view text, Rgb colour, int scale) {
  scale = std::max(scale, 1);
  for (size_t i = 0; i < text.size(); ++i) {
    const auto& rows = Glyph(text[i]);
    const int ox = x + static_cast<int>(i) * kGlyphCellWidth * scale;
    for (int gy = 0; gy < kGlyphCellHeight; ++gy) {
      for (int gx = 0; gx < kGlyphCellWidth - 1; ++gx) {
        if ((rows[static_cast<size_t>(gy)] >> (4 - gx) & 1) == 0) continue;
        FillRect(image, ox + gx * scale, y + gy * scale, scale, scale, colour);
      }
    }
  }
}

int TextWidth(std::string_view text, int scale) {
  return static_cast<int>(text.size()) * kGlyphCellWidth * std::max(scale, 1);
}

}  // namespace flam::render
