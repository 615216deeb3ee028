// An RGB image (8 bits per channel, rows top to bottom), as rendered frames, contact sheets and
// the reward view are passed around and written.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <vector>

namespace flam::render {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> rgb;  // width * height * 3, row 0 at the top

  Image() = default;
  Image(int w, int h, uint8_t fill = 0) : width(w), height(h), rgb(size_t(w) * h * 3, fill) {}
  uint8_t* Pixel(int x, int y) { return &rgb[(size_t(y) * width + x) * 3]; }
  const uint8_t* Pixel(int x, int y) const { return &rgb[(size_t(y) * width + x) * 3]; }
};

// Variance of all channel values (0 for a blank image), a cheap "something was drawn" measure.
double PixelVariance(const Image& image);

// Writes an 8-bit RGB PNG. Throws std::runtime_error naming the file when it cannot be written.
void WritePng(const Image& image, const std::filesystem::path& path);

// `count` indices of [0, n) evenly spaced, the first and the last included (fewer when n is
// smaller): which frames of an episode a contact sheet shows.
std::vector<size_t> EvenlySpaced(int count, size_t n);

// Tiles `frames` (all of one size) into a grid of `columns`, each scaled down (box filter) to
// `tile_width` pixels wide keeping its aspect, with a 2-pixel white gutter. Throws
// std::invalid_argument for no frames or frames of different sizes.
Image ContactSheet(std::span<const Image> frames, int columns, int tile_width);

}  // namespace flam::render
