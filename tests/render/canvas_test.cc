#include "render/canvas.h"

#include <gtest/gtest.h>

namespace flam::render {
namespace {

constexpr Rgb kRed = {255, 0, 0};

bool IsRed(const Image& img, int x, int y) {
  const uint8_t* p = img.Pixel(x, y);
  return p[0] == 255 && p[1] == 0 && p[2] == 0;
}

TEST(CanvasTest, ALineCoversItsPathAndItsWidthOnly) {
  Image img(40, 40, 255);
  DrawLine(img, 5, 20, 35, 20, 4, kRed);
  EXPECT_TRUE(IsRed(img, 20, 20));
  EXPECT_TRUE(IsRed(img, 20, 21));
  EXPECT_FALSE(IsRed(img, 20, 24));  // beyond the half width
  EXPECT_FALSE(IsRed(img, 38, 20));  // beyond the round end
}

TEST(CanvasTest, DiscsAndRectanglesAreClippedAtTheBorder) {
  Image img(20, 20, 255);
  DrawDisc(img, 0, 0, 5, kRed);
  FillRect(img, 15, 15, 100, 100, kRed);
  EXPECT_TRUE(IsRed(img, 1, 1));
  EXPECT_TRUE(IsRed(img, 19, 19));
  EXPECT_FALSE(IsRed(img, 10, 10));
}

TEST(CanvasTest, TextDrawsGlyphsScaledInTheirCells) {
  Image img(60, 30, 255);
  DrawText(img, 0, 0, "H", kRed, 2);
  int red = 0;
  for (int y = 0; y < 30; ++y) {
    for (int x = 0; x < 60; ++x) red += IsRed(img, x, y);
  }
  EXPECT_GT(red, 0);
  // Nothing right of the one 12-pixel cell.
  for (int y = 0; y < 30; ++y) {
    for (int x = 12; x < 60; ++x) EXPECT_FALSE(IsRed(img, x, y));
  }
  EXPECT_EQ(TextWidth("abc", 2), 36);
}

}  // namespace
}  // namespace flam::render
