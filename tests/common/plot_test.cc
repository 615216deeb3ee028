#include "common/plot.h"

#include <gtest/gtest.h>
#include <png.h>

#include <bitset>
#include <cmath>
#include <filesystem>
#include <set>
#include <stdexcept>

#include "common/font.h"

namespace flam::common {
namespace {

constexpr Rgb kWhite = {255, 255, 255};
constexpr Rgb kRed = {200, 0, 40};

Rgb PixelAt(const RgbImage& image, double x, double y) {
  return image.At(static_cast<int>(std::lround(x)), static_cast<int>(std::lround(y)));
}

// A 1x1 figure whose panel spans [0, 10] on both axes.
Figure TenByTen() {
  Figure figure;
  figure.panel().x_range = {0.0, 10.0};
  figure.panel().y_range = {0.0, 10.0};
  return figure;
}

std::string ErrorOf(const Figure& figure, int width = 400, int height = 300) {
  try {
    Render(figure, width, height);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

std::filesystem::path TempDir(const std::string& name) {
  auto dir = std::filesystem::temp_directory_path() /
             (name + "_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

TEST(FontTest, EveryPrintableCharacterHasItsOwnGlyphAndOthersShowAQuestionMark) {
  std::set<std::array<std::uint8_t, kGlyphCellHeight>> seen;
  for (char c = ' '; c <= '~'; ++c) {
    const auto& glyph = Glyph(c);
    for (std::uint8_t row : glyph)
      EXPECT_LT(row, 1 << (kGlyphCellWidth - 1)) << c;  // column 6 blank
    EXPECT_EQ(glyph[0], 0) << c;                        // row 0 is spacing
    seen.insert(glyph);
  }
  EXPECT_EQ(seen.size(), 95u);
  EXPECT_EQ(Glyph('\x7f'), Glyph('?'));
  EXPECT_EQ(Glyph('\n'), Glyph('?'));
  EXPECT_EQ(Glyph(' '), (std::array<std::uint8_t, kGlyphCellHeight>{}));
}

TEST(PlotTest, NiceTicksUseOneTwoFiveStepsInsideTheRange) {
  const Ticks steps = NiceTicks(0, 2e6, 5);
  EXPECT_DOUBLE_EQ(steps.step, 5e5);
  EXPECT_EQ(steps.values, (std::vector<double>{0, 5e5, 1e6, 1.5e6, 2e6}));
  const Ticks fractions = NiceTicks(0.13, 0.91, 4);  // 0.195 per interval rounds up to 0.2
  EXPECT_DOUBLE_EQ(fractions.step, 0.2);
  ASSERT_EQ(fractions.values.size(), 4u);
  EXPECT_DOUBLE_EQ(fractions.values.front(), 0.2);
  EXPECT_DOUBLE_EQ(fractions.values.back(), 0.8);
  EXPECT_DOUBLE_EQ(NiceTicks(-3, 7, 10).step, 1);
  EXPECT_DOUBLE_EQ(NiceTicks(0, 30, 10).step, 5);     // 3 per interval rounds up to 5
  EXPECT_EQ(NiceTicks(-0.3, 0.3, 6).values[3], 0.0);  // exactly zero, not 5.5e-17
  EXPECT_THROW(NiceTicks(1, 1, 5), std::invalid_argument);
  EXPECT_THROW(NiceTicks(0, NAN, 5), std::invalid_argument);
}

TEST(PlotTest, TickLabelsAreCompact) {
  EXPECT_EQ(FormatTick(1500, 500), "1.5k");
  EXPECT_EQ(FormatTick(2000, 500), "2k");
  EXPECT_EQ(FormatTick(2e6, 5e5), "2M");
  EXPECT_EQ(FormatTick(1.5e6, 5e5), "1.5M");
  EXPECT_EQ(FormatTick(3e9, 1e9), "3G");
  EXPECT_EQ(FormatTick(0.25, 0.05), "0.25");
  EXPECT_EQ(FormatTick(900, 100), "900");
  EXPECT_EQ(FormatTick(-200, 100), "-200");
  EXPECT_EQ(FormatTick(1e-17, 0.1), "0");
  EXPECT_EQ(FormatTick(-1e-17, 0.1), "0");
  EXPECT_EQ(FormatTick(1001000, 1000), "1.001M");
  EXPECT_EQ(FormatTick(2e-6, 1e-6), "2e-06");
}

TEST(PlotTest, ASeriesIsDrawnInItsColourThroughItsPoints) {
  Figure figure = TenByTen();
  const std::vector<double> x = {1, 3, 6, 9}, y = {2, 8, 5, 7};
  figure.panel().series.push_back({.label = "s", .x = x, .y = y, .color = kRed});
  const RgbImage image = Render(figure, 400, 300);
  const PanelLayout l = LayoutPanel(figure, 400, 300, 0, 0);
  for (size_t i = 0; i < x.size(); ++i) {
    EXPECT_EQ(PixelAt(image, l.PixelX(x[i]), l.PixelY(y[i])), kRed) << "point " << i;
  }
  EXPECT_EQ(PixelAt(image, l.PixelX(2), l.PixelY(5)), kRed);    // midway between points 0 and 1
  EXPECT_NE(PixelAt(image, l.PixelX(2), l.PixelY(8.5)), kRed);  // well off the line
  EXPECT_NE(PixelAt(image, l.PixelX(9.7), l.PixelY(7)), kRed);  // beyond the last point
  EXPECT_EQ(l.x.min, 0);
  EXPECT_EQ(l.x.max, 10);
  EXPECT_GT(l.right - l.left, 200);  // most of the 400 px width is plot
}

TEST(PlotTest, NanBreaksTheLineAndALonePointIsADot) {
  Figure figure = TenByTen();
  figure.panel().series.push_back(
      {.x = {1, 3, 5, 7, 8, 9}, .y = {1, 3, NAN, 7, INFINITY, 9}, .color = kRed});
  const RgbImage image = Render(figure, 400, 300);
  const PanelLayout l = LayoutPanel(figure, 400, 300, 0, 0);
  EXPECT_EQ(PixelAt(image, l.PixelX(2), l.PixelY(2)), kRed);
  EXPECT_NE(PixelAt(image, l.PixelX(5), l.PixelY(5)), kRed);  // 3 -> 7 would pass here
  EXPECT_EQ(PixelAt(image, l.PixelX(7), l.PixelY(7)), kRed);  // isolated by NaN and infinity
  EXPECT_NE(PixelAt(image, l.PixelX(7.5), l.PixelY(7.5)), kRed);
  EXPECT_EQ(PixelAt(image, l.PixelX(9), l.PixelY(9)), kRed);
}

TEST(PlotTest, LinesAreAtLeastTwoPixelsWide) {
  Figure figure = TenByTen();
  figure.panel().series.push_back({.x = {0, 10}, .y = {5, 5}, .color = kRed});
  const RgbImage image = Render(figure, 400, 300);
  const PanelLayout l = LayoutPanel(figure, 400, 300, 0, 0);
  const int column = static_cast<int>(l.PixelX(3.3));
  int red_rows = 0;
  for (int y = l.top; y <= l.bottom; ++y) red_rows += image.At(column, y) == kRed;
  EXPECT_EQ(red_rows, 2);
}

TEST(PlotTest, DashedReferenceLineAlternatesAcrossThePlotAndSolidOneIsUnbroken) {
  constexpr Rgb kGreen = {0, 150, 0}, kBlue = {0, 0, 200};
  Figure figure = TenByTen();
  figure.panel().ref_lines.push_back({.y = 3.3, .color = kGreen});
  figure.panel().ref_lines.push_back({.y = 6.7, .color = kBlue, .dashed = false});
  const RgbImage image = Render(figure, 400, 300);
  const PanelLayout l = LayoutPanel(figure, 400, 300, 0, 0);
  const int dashed_row = static_cast<int>(std::lround(l.PixelY(3.3)));
  const int solid_row = static_cast<int>(std::lround(l.PixelY(6.7)));
  // Width 2: dashes of 10 px, gaps of 6 px, starting at the left edge; rows y-1 and y.
  for (int x = l.left; x <= l.right; ++x) {
    const bool on = (x - l.left) % 16 < 10;
    EXPECT_EQ(image.At(x, dashed_row) == kGreen, on) << "x " << x;
    EXPECT_EQ(image.At(x, dashed_row - 1) == kGreen, on) << "x " << x;
    EXPECT_NE(image.At(x, dashed_row + 1), kGreen) << "x " << x;
    EXPECT_EQ(image.At(x, solid_row), kBlue) << "x " << x;
  }
}

TEST(PlotTest, BandIsFilledBetweenLoAndHiAndBlendedOnceWhereItOverlapsItself) {
  Figure figure = TenByTen();
  Band band{.x = {}, .lo = {}, .hi = {}, .color = Rgb{0, 0, 255}, .opacity = 0.5};
  for (int k = 0; k <= 20; ++k) {  // lo = x / 2, hi = x / 2 + 2; x runs to 10 and back
    const int i = k <= 10 ? k : 20 - k;
    band.x.push_back(i);
    band.lo.push_back(i / 2.0);
    band.hi.push_back(i / 2.0 + 2);
  }
  figure.panel().bands.push_back(band);
  const RgbImage image = Render(figure, 400, 300);
  const PanelLayout l = LayoutPanel(figure, 400, 300, 0, 0);
  const Rgb half_blue = {128, 128, 255};  // white + (blue - white) * 0.5, rounded
  EXPECT_EQ(PixelAt(image, l.PixelX(5.3), l.PixelY(3.7)), half_blue);
  EXPECT_EQ(PixelAt(image, l.PixelX(3.1), l.PixelY(2.5)), half_blue);
  EXPECT_EQ(PixelAt(image, l.PixelX(5.3), l.PixelY(5.3)), kWhite);  // above hi
  EXPECT_EQ(PixelAt(image, l.PixelX(5.3), l.PixelY(1.7)), kWhite);  // below lo
  EXPECT_EQ(PixelAt(image, l.PixelX(8.7), l.PixelY(5.3)), half_blue);
}

TEST(PlotTest, DefaultColoursFollowTheLabelAcrossPanelsAndBands) {
  Figure figure(1, 2);
  for (int c = 0; c < 2; ++c) {
    figure.panel(0, c).x_range = {0.0, 10.0};
    figure.panel(0, c).y_range = {0.0, 10.0};
  }
  figure.panel(0, 0).series.push_back({.label = "FLAM", .x = {0, 10}, .y = {2.3, 2.3}});
  figure.panel(0, 0).series.push_back({.label = "TD-MPC2", .x = {0, 10}, .y = {4.3, 4.3}});
  figure.panel(0, 1).series.push_back({.label = "TD-MPC2", .x = {0, 10}, .y = {4.3, 4.3}});
  figure.panel(0, 1).bands.push_back(
      {.label = "TD-MPC2", .x = {0, 10}, .lo = {6.3, 6.3}, .hi = {8.3, 8.3}, .opacity = 1});
  const RgbImage image = Render(figure, 600, 300);
  const PanelLayout left = LayoutPanel(figure, 600, 300, 0, 0);
  const PanelLayout right = LayoutPanel(figure, 600, 300, 0, 1);
  EXPECT_EQ(PixelAt(image, left.PixelX(5.3), left.PixelY(2.3)), PaletteColor(0));
  EXPECT_EQ(PixelAt(image, left.PixelX(5.3), left.PixelY(4.3)), PaletteColor(1));
  EXPECT_EQ(PixelAt(image, right.PixelX(5.3), right.PixelY(4.3)), PaletteColor(1));
  EXPECT_EQ(PixelAt(image, right.PixelX(5.3), right.PixelY(7.3)), PaletteColor(1));
  EXPECT_NE(PaletteColor(0), PaletteColor(1));
  EXPECT_EQ(PaletteColor(10), PaletteColor(0));
}

TEST(PlotTest, LegendUnderTheGridShowsLabelledSeriesOnly) {
  const auto legend_has = [](const Figure& figure, Rgb color) {
    const RgbImage image = Render(figure, 400, 300);
    const int below_plot = LayoutPanel(figure, 400, 300, 0, 0).bottom + 1;
    for (int y = below_plot; y < image.height; ++y) {
      for (int x = 0; x < image.width; ++x) {
        if (image.At(x, y) == color) return true;
      }
    }
    return false;
  };
  Figure figure = TenByTen();
  figure.panel().series.push_back({.x = {0, 10}, .y = {5, 5}, .color = kRed});
  EXPECT_FALSE(legend_has(figure, kRed));
  figure.panel().series[0].label = "return";
  EXPECT_TRUE(legend_has(figure, kRed));
}

TEST(PlotTest, TitleIsDrawnInTheFont) {
  const auto ink_in_title_band = [](const Figure& figure) {
    const RgbImage image = Render(figure, 400, 300);
    int ink = 0;
    // Above the plot, less the half glyph that the top y tick label rises over its edge.
    const int title_band = LayoutPanel(figure, 400, 300, 0, 0).top - 2 * kGlyphCellHeight;
    for (int y = 0; y < title_band; ++y) {
      for (int x = 0; x < image.width; ++x) ink += image.At(x, y) != kWhite;
    }
    return ink;
  };
  Figure figure;
  figure.set_text_scale(2);
  figure.set_title("H");
  int bits = 0;
  for (std::uint8_t row : Glyph('H')) bits += static_cast<int>(std::bitset<8>(row).count());
  EXPECT_EQ(ink_in_title_band(figure), bits * 2 * 2);  // each font pixel is a 2x2 block
}

TEST(PlotTest, EmptyNanAndConstantDataGetSensibleRanges) {
  Figure figure(2, 3);
  figure.panel(0, 1).series.push_back({.x = {1, 2}, .y = {NAN, NAN}});
  figure.panel(0, 2).series.push_back({.x = {0, 1, 2, 3}, .y = {5, 5, 5, 5}});
  figure.panel(1, 0).series.push_back({.x = {7}, .y = {0}});
  figure.panel(1, 1).ref_lines.push_back({.label = "success", .y = 800});
  figure.panel(1, 2).series.push_back({.x = {0, 1.9e6}, .y = {-40, 830}});
  figure.panel(1, 2).y_range.min = 0;
  ASSERT_NO_THROW(Render(figure, 900, 600));
  for (int c = 0; c < 2; ++c) {  // empty, all NaN
    const PanelLayout l = LayoutPanel(figure, 900, 600, 0, c);
    EXPECT_EQ(l.x.min, 0);
    EXPECT_EQ(l.x.max, 1);
    EXPECT_EQ(l.y.min, 0);
    EXPECT_EQ(l.y.max, 1);
  }
  const PanelLayout constant = LayoutPanel(figure, 900, 600, 0, 2);  // 5 +- 10%, on ticks
  EXPECT_LE(constant.y.min, 4.5);
  EXPECT_GE(constant.y.min, 4);
  EXPECT_GE(constant.y.max, 5.5);
  EXPECT_LE(constant.y.max, 6);
  EXPECT_EQ(constant.x.min, 0);
  EXPECT_EQ(constant.x.max, 3);
  const PanelLayout point = LayoutPanel(figure, 900, 600, 1, 0);  // 7 +- 10%, 0 +- 1
  EXPECT_LT(point.x.min, 7);
  EXPECT_GT(point.x.max, 7);
  EXPECT_LE(point.y.min, -1);
  EXPECT_GE(point.y.max, 1);
  const PanelLayout bar = LayoutPanel(figure, 900, 600, 1, 1);
  EXPECT_LT(bar.y.min, 800);
  EXPECT_GT(bar.y.max, 800);
  const PanelLayout curve = LayoutPanel(figure, 900, 600, 1, 2);
  EXPECT_EQ(curve.x.min, 0);
  EXPECT_EQ(curve.x.max, 2e6);  // rounded out to a tick
  EXPECT_EQ(curve.y.min, 0);    // fixed, although data goes below
  EXPECT_EQ(std::fmod(curve.y.max, curve.y.ticks.step), 0);
  EXPECT_GE(curve.y.max, 830);
  EXPECT_EQ(curve.y.ticks.values.back(), curve.y.max);
}

TEST(PlotTest, DataOutsideAFixedRangeIsClippedToThePlot) {
  Figure figure = TenByTen();
  figure.panel().series.push_back({.x = {-1e9, 1e9}, .y = {5, 5}, .color = kRed});
  figure.panel().series.push_back({.x = {5, 5}, .y = {-1e99, 1e99}, .color = kRed});
  const RgbImage image = Render(figure, 400, 300);
  const PanelLayout l = LayoutPanel(figure, 400, 300, 0, 0);
  EXPECT_EQ(PixelAt(image, l.PixelX(0.3), l.PixelY(5)), kRed);
  EXPECT_EQ(PixelAt(image, l.PixelX(5), l.PixelY(9.7)), kRed);
  for (int x = 0; x < image.width; ++x) {
    for (int y = 0; y < image.height; ++y) {
      const bool inside = x >= l.left && x <= l.right && y >= l.top && y <= l.bottom;
      if (!inside) {
        ASSERT_NE(image.At(x, y), kRed) << x << "," << y;
      }
    }
  }
}

TEST(PlotTest, BadFiguresAndSizesAreRejectedWithTheReason) {
  Figure figure(1, 2);
  figure.panel(0, 1).series.push_back({.label = "FLAM", .x = {1, 2, 3}, .y = {1, 2}});
  EXPECT_EQ(ErrorOf(figure), "plot: panel (0, 1) series 0 \"FLAM\": x has 3 values but y has 2");
  figure.panel(0, 1).series[0].y.push_back(3);
  figure.panel(0, 1).series[0].width = 1;
  EXPECT_NE(ErrorOf(figure).find("line width 1 is outside 2..16 px"), std::string::npos);
  figure.panel(0, 1).series[0].width = 2;
  figure.panel(0, 0).bands.push_back({.x = {1}, .lo = {1}, .hi = {2}, .opacity = 1.5});
  EXPECT_NE(ErrorOf(figure).find("band 0: opacity 1.5 is outside 0..1"), std::string::npos);
  figure.panel(0, 0).bands[0].opacity = 0.5;
  figure.panel(0, 0).y_range = {2.0, 1.0};
  EXPECT_EQ(ErrorOf(figure), "plot: panel (0, 0) y range: min 2 is not below max 1");
  figure.panel(0, 0).y_range = {0.0, 1e101};
  EXPECT_EQ(ErrorOf(figure),
            "plot: panel (0, 0) y range: max 1e+101 is not a finite value within +-1e100");
  figure.panel(0, 0).y_range = {};
  figure.panel(0, 0).ref_lines.push_back({.label = "bar", .y = NAN});
  EXPECT_NE(
      ErrorOf(figure).find("reference line 0 \"bar\": y nan is not a finite value within +-1e100"),
      std::string::npos);
  figure.panel(0, 0).ref_lines.clear();
  EXPECT_EQ(ErrorOf(figure), "");
  EXPECT_NE(ErrorOf(figure, 10, 300).find("image size 10x300"), std::string::npos);
  EXPECT_NE(ErrorOf(Figure(16, 16), 200, 200).find("plot area"), std::string::npos);
  EXPECT_THROW(Figure(0, 1), std::invalid_argument);
  EXPECT_THROW(figure.panel(1, 0), std::out_of_range);
  EXPECT_THROW(figure.set_text_scale(9), std::invalid_argument);
}

TEST(PlotTest, SavePngRoundTripsThroughLibpngAndLeavesNoTemporaryFile) {
  const auto dir = TempDir("flam_plot_png");
  const auto path = dir / "curve.png";
  Figure figure;
  figure.panel().title = "curve";
  figure.panel().series.push_back({.label = "return", .x = {0, 1, 2}, .y = {0, 4, 3}});
  SavePng(Figure(), path, 120, 90);  // replaced below: the rename overwrites
  SavePng(figure, path, 321, 123);

  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  ASSERT_TRUE(png_image_begin_read_from_file(&png, path.c_str())) << png.message;
  png.format = PNG_FORMAT_RGB;
  EXPECT_EQ(png.width, 321u);
  EXPECT_EQ(png.height, 123u);
  std::vector<std::uint8_t> pixels(PNG_IMAGE_SIZE(png));
  ASSERT_TRUE(png_image_finish_read(&png, nullptr, pixels.data(), 0, nullptr)) << png.message;
  EXPECT_EQ(pixels, Render(figure, 321, 123).pixels);

  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) files.push_back(entry.path());
  EXPECT_EQ(files, std::vector<std::filesystem::path>{path});
  std::filesystem::remove_all(dir);
}

TEST(PlotTest, SavePngNamesThePathWhenItCannotWrite) {
  const auto dir = TempDir("flam_plot_missing");
  const auto path = dir / "no_such_dir" / "plot.png";
  try {
    SavePng(Figure(), path, 100, 100);
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(path));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace flam::common
