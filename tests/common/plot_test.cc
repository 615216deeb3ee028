#include "common/plot.h"

#include <gtest/gtest.h>
#include <png.h>
#include <stdlib.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace flam::common {
namespace {

using Json = nlohmann::json;

std::string ErrorOf(const Figure& figure) {
  try {
    ValidateFigure(figure);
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

std::vector<std::filesystem::path> FilesIn(const std::filesystem::path& dir) {
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) files.push_back(entry.path());
  return files;
}

// matplotlib draws the PNG; a host without it cannot run the drawing tests.
bool HaveMatplotlib() {
  return std::system("/usr/bin/python3 -c 'import matplotlib' > /dev/null 2>&1") == 0;
}

TEST(PlotTest, TheSpecResolvesColoursByLabelAndMarksMissingValues) {
  Figure figure(1, 2);
  figure.set_title("returns");
  figure.panel(0, 0).series.push_back({.label = "FLAM", .x = {0, 1, 2}, .y = {1, NAN, 1e101}});
  figure.panel(0, 0).series.push_back({.label = "TD-MPC2", .x = {0, 10}, .y = {4, 4}});
  figure.panel(0, 1).series.push_back({.label = "TD-MPC2", .x = {0, 10}, .y = {4, 4}});
  figure.panel(0, 1).bands.push_back(
      {.label = "TD-MPC2", .x = {0, 10}, .lo = {3, 3}, .hi = {5, 5}, .opacity = 0.3});
  figure.panel(0, 1).bands.push_back({.label = "reference", .x = {0}, .lo = {1}, .hi = {2}});
  figure.panel(0, 1).ref_lines.push_back({.label = "success", .y = 700});
  figure.panel(0, 1).y_range = {0.0, {}};
  const Json j = Json::parse(FigureJson(figure, 640, 480));
  EXPECT_EQ(j["format"], "flam-figure");
  EXPECT_EQ(j["width"], 640);
  EXPECT_EQ(j["title"], "returns");
  ASSERT_EQ(j["panels"].size(), 2u);
  const Json& left = j["panels"][0];
  const Json& right = j["panels"][1];
  // NaN and values beyond +-1e100 are missing.
  EXPECT_EQ(left["series"][0]["y"], Json::parse("[1, null, null]"));
  // One colour per label across panels, series and bands alike, from the palette in order.
  EXPECT_EQ(left["series"][0]["color"], "#1f77b4");   // PaletteColor(0)
  EXPECT_EQ(left["series"][1]["color"], "#ff7f0e");   // PaletteColor(1)
  EXPECT_EQ(right["series"][0]["color"], "#ff7f0e");  // the same label
  EXPECT_EQ(right["bands"][0]["color"], "#ff7f0e");
  EXPECT_EQ(right["bands"][1]["color"], "#2ca02c");
  EXPECT_EQ(right["y_range"]["min"], 0.0);
  EXPECT_TRUE(right["y_range"]["max"].is_null());
  EXPECT_EQ(right["ref_lines"][0]["y"], 700.0);
  // The legend: labelled series first, then bands that share no series' label.
  ASSERT_EQ(j["legend"].size(), 3u);
  EXPECT_EQ(j["legend"][0]["label"], "FLAM");
  EXPECT_EQ(j["legend"][1]["label"], "TD-MPC2");
  EXPECT_EQ(j["legend"][2]["label"], "reference");
  EXPECT_EQ(j["legend"][2]["width"], 0);  // a band's entry
}

TEST(PlotTest, BadFiguresAreRejectedWithTheReason) {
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
  EXPECT_THROW(SavePng(figure, "/tmp/never.png", 10, 300), std::invalid_argument);
  EXPECT_THROW(Figure(0, 1), std::invalid_argument);
  EXPECT_THROW(figure.panel(1, 0), std::out_of_range);
}

TEST(PlotTest, SavePngDrawsThePngOfTheRequestedSizeAndLeavesNoTemporaryFile) {
  if (!HaveMatplotlib()) GTEST_SKIP() << "python3-matplotlib is not installed (install-deps.sh)";
  const auto dir = TempDir("flam_plot_png");
  const auto path = dir / "curve.png";
  Figure figure(2, 1);
  figure.set_title("curve");
  figure.panel(0, 0).series.push_back({.label = "return", .x = {0, 1, 2, 3}, .y = {0, 4, NAN, 3}});
  figure.panel(0, 0).bands.push_back({.label = "return", .x = {0, 1}, .lo = {0, 3}, .hi = {1, 5}});
  figure.panel(0, 0).ref_lines.push_back({.label = "success", .y = 4.5});
  figure.panel(1, 0).x_range = {0.0, 10.0};  // an empty panel with a fixed range
  SavePng(Figure(), path, 120, 90);          // replaced below: the rename overwrites
  SavePng(figure, path, 321, 223);
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  ASSERT_TRUE(png_image_begin_read_from_file(&png, path.c_str())) << png.message;
  EXPECT_EQ(png.width, 321u);
  EXPECT_EQ(png.height, 223u);
  png_image_free(&png);
  EXPECT_EQ(FilesIn(dir), std::vector<std::filesystem::path>{path});
  std::filesystem::remove_all(dir);
}

TEST(PlotTest, WithoutPythonThereIsNoPngAndTheErrorNamesThePackage) {
  const auto dir = TempDir("flam_plot_nopython");
  const auto path = dir / "curve.png";
  setenv("FLAM_PYTHON", (dir / "no-python").c_str(), 1);
  try {
    SavePng(Figure(), path, 200, 100);
    FAIL() << "a PNG was drawn without python";
  } catch (const PlotUnavailable& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("python3-matplotlib"), std::string::npos) << what;
    EXPECT_NE(what.find(path.string()), std::string::npos) << what;
  }
  unsetenv("FLAM_PYTHON");
  EXPECT_TRUE(FilesIn(dir).empty());
  std::filesystem::remove_all(dir);
}

TEST(PlotTest, SavePngNamesThePathWhenItCannotWrite) {
  if (!HaveMatplotlib()) GTEST_SKIP() << "python3-matplotlib is not installed (install-deps.sh)";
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
