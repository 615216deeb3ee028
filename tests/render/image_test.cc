#include "render/image.h"

#include <gtest/gtest.h>
#include <png.h>

#include <cstdio>
#include <filesystem>
#include <vector>

namespace flam::render {
namespace {

Image Filled(int w, int h, uint8_t r, uint8_t g, uint8_t b) {
  Image img(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      uint8_t* p = img.Pixel(x, y);
      p[0] = r, p[1] = g, p[2] = b;
    }
  }
  return img;
}

TEST(ImageTest, VarianceIsZeroForAFlatImageAndPositiveForAnEdge) {
  Image img = Filled(8, 8, 100, 100, 100);
  EXPECT_EQ(PixelVariance(img), 0.0);
  img.Pixel(3, 3)[0] = 255;
  EXPECT_GT(PixelVariance(img), 0.0);
}

TEST(ImageTest, ContactSheetTilesFramesInRowsAndAveragesThemDown) {
  const std::vector<Image> frames = {Filled(40, 20, 255, 0, 0), Filled(40, 20, 0, 255, 0),
                                     Filled(40, 20, 0, 0, 255)};
  const Image sheet = ContactSheet(frames, 2, 20);
  // Two columns of 20x10 tiles, two rows, 2-pixel gutters.
  EXPECT_EQ(sheet.width, 2 * 20 + 3 * 2);
  EXPECT_EQ(sheet.height, 2 * 10 + 3 * 2);
  const uint8_t* first = sheet.Pixel(2 + 5, 2 + 5);
  EXPECT_EQ(first[0], 255);
  EXPECT_EQ(first[1], 0);
  const uint8_t* second = sheet.Pixel(2 + 20 + 2 + 5, 2 + 5);
  EXPECT_EQ(second[1], 255);
  const uint8_t* third = sheet.Pixel(2 + 5, 2 + 10 + 2 + 5);
  EXPECT_EQ(third[2], 255);
  const uint8_t* empty_slot = sheet.Pixel(2 + 20 + 2 + 5, 2 + 10 + 2 + 5);
  EXPECT_EQ(empty_slot[0], 255);  // the fourth slot stays white
  EXPECT_EQ(empty_slot[2], 255);
}

TEST(ImageTest, ContactSheetRefusesFramesOfDifferentSizes) {
  const std::vector<Image> frames = {Filled(40, 20, 0, 0, 0), Filled(20, 20, 0, 0, 0)};
  EXPECT_THROW(ContactSheet(frames, 2, 10), std::invalid_argument);
  EXPECT_THROW(ContactSheet({}, 2, 10), std::invalid_argument);
}

TEST(ImageTest, EvenlySpacedIndicesIncludeBothEndsAndNeverRepeat) {
  EXPECT_EQ(EvenlySpaced(4, 10), (std::vector<size_t>{0, 3, 6, 9}));
  EXPECT_EQ(EvenlySpaced(1, 10), (std::vector<size_t>{0}));
  EXPECT_EQ(EvenlySpaced(12, 3), (std::vector<size_t>{0, 1, 2}));
}

TEST(ImageTest, WritesAPngThatReadsBackPixelForPixel) {
  Image img(6, 4);
  for (size_t i = 0; i < img.rgb.size(); ++i) img.rgb[i] = static_cast<uint8_t>(i * 7);
  const auto path = std::filesystem::temp_directory_path() / "flam_image_test.png";
  WritePng(img, path);
  png_image read{};
  read.version = PNG_IMAGE_VERSION;
  ASSERT_TRUE(png_image_begin_read_from_file(&read, path.c_str()));
  read.format = PNG_FORMAT_RGB;
  std::vector<uint8_t> pixels(PNG_IMAGE_SIZE(read));
  ASSERT_TRUE(png_image_finish_read(&read, nullptr, pixels.data(), 0, nullptr));
  EXPECT_EQ(read.width, 6u);
  EXPECT_EQ(read.height, 4u);
  EXPECT_EQ(pixels, img.rgb);
  std::filesystem::remove(path);
}

TEST(ImageTest, WritingIntoAMissingDirectoryNamesTheFile) {
  try {
    WritePng(Image(4, 4), "/nonexistent/dir/x.png");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/x.png"), std::string::npos);
  }
}

}  // namespace
}  // namespace flam::render
