#include "render/image.h"

#include <png.h>

#include <algorithm>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>

namespace flam::render {

double PixelVariance(const Image& image) {
  if (image.rgb.empty()) return 0;
  double sum = 0, sum2 = 0;
  for (const uint8_t v : image.rgb) {
    sum += v;
    sum2 += double(v) * v;
  }
  const double n = static_cast<double>(image.rgb.size());
  return sum2 / n - (sum / n) * (sum / n);
}

void WritePng(const Image& image, const std::filesystem::path& path) {
  auto fail = [&](const std::string& why) {
    throw std::runtime_error("cannot write PNG " + path.string() + ": " + why);
  };
  if (image.width <= 0 || image.height <= 0 ||
      image.rgb.size() != size_t(image.width) * image.height * 3) {
    fail("the image is empty or its pixels do not match its size");
  }
  std::unique_ptr<FILE, int (*)(FILE*)> file(std::fopen(path.c_str(), "wb"), &std::fclose);
  if (!file) fail("cannot open it for writing");
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (info == nullptr) {
    png_destroy_write_struct(&png, nullptr);
    fail("libpng could not start");
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    fail("libpng failed while writing");
  }
  png_init_io(png, file.get());
  png_set_IHDR(png, info, image.width, image.height, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int y = 0; y < image.height; ++y) {
    png_write_row(png, const_cast<png_bytep>(image.Pixel(0, y)));
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  if (std::fflush(file.get()) != 0) fail("the disk refused the data");
}

std::vector<size_t> EvenlySpaced(int count, size_t n) {
  std::vector<size_t> out;
  const size_t k = std::min<size_t>(static_cast<size_t>(std::max(count, 1)), n);
  out.reserve(k);
  for (size_t i = 0; i < k; ++i) out.push_back(k == 1 ? 0 : i * (n - 1) / (k - 1));
  return out;
}

Image ContactSheet(std::span<const Image> frames, int columns, int tile_width) {
  if (frames.empty()) throw std::invalid_argument("a contact sheet needs at least one frame");
  const int w = frames[0].width, h = frames[0].height;
  for (const Image& f : frames) {
    if (f.width != w || f.height != h) {
      throw std::invalid_argument("contact sheet frames differ in size");
    }
  }
  columns = std::clamp(columns, 1, static_cast<int>(frames.size()));
  tile_width = std::clamp(tile_width, 1, w);
  const int tile_height = std::max(1, h * tile_width / w);
  const int rows = (static_cast<int>(frames.size()) + columns - 1) / columns;
  constexpr int kGutter = 2;
  Image sheet(columns * tile_width + (columns + 1) * kGutter,
              rows * tile_height + (rows + 1) * kGutter, 255);
  for (size_t i = 0; i < frames.size(); ++i) {
    const int ox = kGutter + static_cast<int>(i % columns) * (tile_width + kGutter);
    const int oy = kGutter + static_cast<int>(i / columns) * (tile_height + kGutter);
    for (int ty = 0; ty < tile_height; ++ty) {
      const int y0 = ty * h / tile_height, y1 = std::max(y0 + 1, (ty + 1) * h / tile_height);
      for (int tx = 0; tx < tile_width; ++tx) {
        const int x0 = tx * w / tile_width, x1 = std::max(x0 + 1, (tx + 1) * w / tile_width);
        int sum[3] = {0, 0, 0};
        for (int y = y0; y < y1; ++y) {
          for (int x = x0; x < x1; ++x) {
            const uint8_t* p = frames[i].Pixel(x, y);
            for (int c = 0; c < 3; ++c) sum[c] += p[c];
          }
        }
        const int n = (y1 - y0) * (x1 - x0);
        uint8_t* out = sheet.Pixel(ox + tx, oy + ty);
        for (int c = 0; c < 3; ++c) out[c] = static_cast<uint8_t>((sum[c] + n / 2) / n);
      }
    }
  }
  return sheet;
}

}  // namespace flam::render
