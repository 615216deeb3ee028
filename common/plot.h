// PNG plots: a grid of panels with line series, shaded bands (e.g. spread over seeds) and
// horizontal reference lines (e.g. a task's success bar). The processes describe the figure here;
// matplotlib draws it (common/plot_figure.py, run with python3): SavePng writes the figure as JSON
// and hands it to the script. Without python3 or matplotlib there is no PNG, and SavePng says so
// (PlotUnavailable); the data the figure shows are in the CSVs beside it.
//
// Data values that are NaN, infinite or beyond +-1e100 count as missing: they break a line or band
// and are left out of automatic axis ranges. Every member of the element structs has an initializer
// so that designated initializers may leave any of them out (GCC 12 warns otherwise).
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace flam::common {

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
  bool operator==(const Rgb&) const = default;
};

// Colour `i` of the default palette: ten clearly distinct colours, repeating after the tenth.
Rgb PaletteColor(int i);

// A polyline through (x[i], y[i]); a missing value breaks it; a point with no neighbour on either
// side is drawn as a dot.
struct Series {
  std::string label{};  // legend entry; empty: none
  std::vector<double> x{}, y{};
  std::optional<Rgb> color{};  // unset: the figure's colour for `label` (see Figure)
  int width = 2;               // px, 2..16
};

// The area between lo[i] and hi[i] over x[i], filled with `color` at `opacity`.
struct Band {
  std::string label{};  // a series with the same label lends its colour and legend entry
  std::vector<double> x{}, lo{}, hi{};
  std::optional<Rgb> color{};
  double opacity = 0.25;  // 0..1
};

// A horizontal line across the whole plot at `y`, labelled above its right end.
struct RefLine {
  std::string label{};
  double y = 0;
  Rgb color = {0, 0, 0};
  bool dashed = true;
  int width = 2;  // px, 2..16
};

// An axis range; an unset end is chosen from the data and rounded outwards to a tick.
struct AxisRange {
  std::optional<double> min{}, max{};
};

struct Panel {
  std::string title, x_label, y_label;
  AxisRange x_range, y_range;
  std::vector<Series> series;
  std::vector<Band> bands;
  std::vector<RefLine> ref_lines;
};

// `rows` x `cols` panels, an optional title on top and one legend under the grid listing every
// labelled series, then every labelled band that shares no series' label. An element without an
// explicit colour gets its label's colour: one per label for the whole figure, taken from the
// palette in order of first appearance (panels row by row, series before bands), so a method has
// the same colour in every panel and its band matches its mean line.
class Figure {
 public:
  // Throws std::invalid_argument unless 1 <= rows, cols <= 16.
  explicit Figure(int rows = 1, int cols = 1);

  // Throws std::out_of_range for a panel outside the grid.
  Panel& panel(int row = 0, int col = 0);
  const Panel& panel(int row = 0, int col = 0) const;

  int rows() const { return rows_; }
  int cols() const { return cols_; }
  const std::string& title() const { return title_; }
  void set_title(std::string title) { title_ = std::move(title); }

 private:
  int rows_, cols_;
  std::vector<Panel> panels_;  // row-major
  std::string title_;
};

// Throws std::invalid_argument for an inconsistent figure (mismatched vector sizes, bad widths,
// opacity or fixed ranges), naming the panel and element.
void ValidateFigure(const Figure& figure);

// The figure as the plotting script reads it: JSON with every element's colour resolved (the rule
// documented on Figure), missing values as null, the legend's entries in order. Throws as
// ValidateFigure.
std::string FigureJson(const Figure& figure, int width, int height);

// No PNG can be drawn on this host: python3 or its matplotlib is missing.
class PlotUnavailable : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Draws `figure` (width x height px) with matplotlib and writes the PNG at `path`, atomically: the
// image goes to a temporary file in the same directory that is renamed over `path`, so a reader
// sees the old file or the whole new one. The interpreter is $FLAM_PYTHON, else /usr/bin/python3,
// else python3 on the PATH. Throws PlotUnavailable (naming python3-matplotlib) when it or
// matplotlib is missing, std::runtime_error naming the path when the script fails or the file
// cannot be written, and std::invalid_argument for a bad figure or a size outside 64..8192 px.
void SavePng(const Figure& figure, const std::filesystem::path& path, int width, int height);

}  // namespace flam::common
