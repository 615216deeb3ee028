#include "common/plot.h"

#include <fmt/format.h>
#include <png.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <stdexcept>
#include <system_error>

#include "common/atomic_file.h"
#include "common/font.h"

namespace flam::common {
namespace {

constexpr int kMinImageSide = 64;
constexpr int kMaxImageSide = 8192;
constexpr int kMinPlotSide = 16;
constexpr int kMaxLineWidth = 16;
constexpr double kMaxMagnitude = 1e100;
constexpr Rgb kWhite = {255, 255, 255};
constexpr Rgb kInk = {30, 30, 30};
constexpr Rgb kGrid = {225, 225, 225};

bool Present(double v) { return std::isfinite(v) && std::abs(v) <= kMaxMagnitude; }
constexpr const char* kNotPlottable = "is not a finite value within +-1e100";

// Pixel sizes derived from the text scale.
struct Metrics {
  explicit Metrics(int s)
      : scale(s), char_w(kGlyphCellWidth * s), char_h(kGlyphCellHeight * s), pad(4 * s) {}
  int TextWidth(const std::string& text) const { return static_cast<int>(text.size()) * char_w; }
  // Rows from the top of a text line to the middle of its capitals (glyph rows 1-7).
  int CapMiddle() const { return 9 * scale / 2; }
  int scale, char_w, char_h, pad;
  int tick = pad;           // tick mark length
  int swatch = 4 * char_w;  // legend sample length
  int entry_gap = 3 * char_w;
};

std::string Where(int row, int col, const char* kind, size_t index, const std::string& label) {
  return fmt::format("plot: panel ({}, {}) {} {}{}", row, col, kind, index,
                     label.empty() ? "" : " \"" + label + "\"");
}

void CheckWidth(int width, const std::string& where) {
  if (width < 2 || width > kMaxLineWidth) {
    throw std::invalid_argument(
        fmt::format("{}: line width {} is outside 2..{} px", where, width, kMaxLineWidth));
  }
}

void CheckRange(const AxisRange& range, int row, int col, const char* axis) {
  const auto bad = [&](const std::string& what) {
    return std::invalid_argument(
        fmt::format("plot: panel ({}, {}) {} range: {}", row, col, axis, what));
  };
  if (range.min && !Present(*range.min))
    throw bad(fmt::format("min {} {}", *range.min, kNotPlottable));
  if (range.max && !Present(*range.max))
    throw bad(fmt::format("max {} {}", *range.max, kNotPlottable));
  if (range.min && range.max && *range.min >= *range.max) {
    throw bad(fmt::format("min {} is not below max {}", *range.min, *range.max));
  }
}

void Validate(const Figure& figure) {
  for (int r = 0; r < figure.rows(); ++r) {
    for (int c = 0; c < figure.cols(); ++c) {
      const Panel& p = figure.panel(r, c);
      CheckRange(p.x_range, r, c, "x");
      CheckRange(p.y_range, r, c, "y");
      for (size_t i = 0; i < p.series.size(); ++i) {
        const Series& s = p.series[i];
        const std::string where = Where(r, c, "series", i, s.label);
        if (s.x.size() != s.y.size()) {
          throw std::invalid_argument(
              fmt::format("{}: x has {} values but y has {}", where, s.x.size(), s.y.size()));
        }
        CheckWidth(s.width, where);
      }
      for (size_t i = 0; i < p.bands.size(); ++i) {
        const Band& b = p.bands[i];
        const std::string where = Where(r, c, "band", i, b.label);
        if (b.lo.size() != b.x.size() || b.hi.size() != b.x.size()) {
          throw std::invalid_argument(fmt::format("{}: x, lo and hi have {}, {} and {} values",
                                                  where, b.x.size(), b.lo.size(), b.hi.size()));
        }
        if (!(b.opacity >= 0 && b.opacity <= 1)) {
          throw std::invalid_argument(
              fmt::format("{}: opacity {} is outside 0..1", where, b.opacity));
        }
      }
      for (size_t i = 0; i < p.ref_lines.size(); ++i) {
        const RefLine& l = p.ref_lines[i];
        const std::string where = Where(r, c, "reference line", i, l.label);
        if (!Present(l.y)) {
          throw std::invalid_argument(fmt::format("{}: y {} {}", where, l.y, kNotPlottable));
        }
        CheckWidth(l.width, where);
      }
    }
  }
}

// Colours of every series and band, [panel][element], by the rule documented on Figure.
struct FigureColors {
  std::vector<std::vector<Rgb>> series, bands;
};

FigureColors AssignColors(const Figure& figure) {
  FigureColors colors;
  std::map<std::string, Rgb> by_label;
  int next = 0;
  const auto pick = [&](const std::string& label, const std::optional<Rgb>& color) {
    if (label.empty()) return color ? *color : PaletteColor(next++);
    const auto [it, inserted] = by_label.try_emplace(label);
    if (inserted) it->second = color ? *color : PaletteColor(next++);
    return color ? *color : it->second;
  };
  for (int r = 0; r < figure.rows(); ++r) {
    for (int c = 0; c < figure.cols(); ++c) {
      const Panel& p = figure.panel(r, c);
      auto& series = colors.series.emplace_back();
      for (const Series& s : p.series) series.push_back(pick(s.label, s.color));
      auto& bands = colors.bands.emplace_back();
      for (const Band& b : p.bands) bands.push_back(pick(b.label, b.color));
    }
  }
  return colors;
}

struct LegendEntry {
  std::string label;
  Rgb color;
  int width = 0;  // line width; 0 for a band
  double opacity = 1;
};

std::vector<LegendEntry> LegendEntries(const Figure& figure, const FigureColors& colors) {
  std::vector<LegendEntry> entries;
  const auto known = [&](const std::string& label) {
    return std::any_of(entries.begin(), entries.end(),
                       [&](const LegendEntry& e) { return e.label == label; });
  };
  const int panels = figure.rows() * figure.cols();
  for (int i = 0; i < panels; ++i) {
    const Panel& p = figure.panel(i / figure.cols(), i % figure.cols());
    for (size_t k = 0; k < p.series.size(); ++k) {
      const Series& s = p.series[k];
      if (!s.label.empty() && !known(s.label)) {
        entries.push_back({s.label, colors.series[i][k], s.width});
      }
    }
  }
  for (int i = 0; i < panels; ++i) {
    const Panel& p = figure.panel(i / figure.cols(), i % figure.cols());
    for (size_t k = 0; k < p.bands.size(); ++k) {
      const Band& b = p.bands[k];
      if (!b.label.empty() && !known(b.label)) {
        entries.push_back({b.label, colors.bands[i][k], 0, b.opacity});
      }
    }
  }
  return entries;
}

// Entries wrapped into centred rows that fit `width`: per row, the entry indices and the row width.
struct LegendRow {
  std::vector<size_t> entries;
  int width = 0;
};

std::vector<LegendRow> LegendRows(const std::vector<LegendEntry>& entries, int width,
                                  const Metrics& m) {
  std::vector<LegendRow> rows;
  for (size_t i = 0; i < entries.size(); ++i) {
    const int w = m.swatch + m.char_w + m.TextWidth(entries[i].label);
    if (rows.empty() || rows.back().width + m.entry_gap + w > width - 2 * m.pad) {
      rows.push_back({{i}, w});
    } else {
      rows.back().entries.push_back(i);
      rows.back().width += m.entry_gap + w;
    }
  }
  return rows;
}

// Figure-level layout: text scale, title band on top, legend band at the bottom, grid between.
struct FrameLayout {
  Metrics metrics;
  int grid_top, grid_bottom;  // grid_bottom exclusive
  std::vector<LegendRow> legend_rows;
};

FrameLayout LayoutFrame(const Figure& figure, const std::vector<LegendEntry>& legend, int width,
                        int height) {
  if (width < kMinImageSide || width > kMaxImageSide || height < kMinImageSide ||
      height > kMaxImageSide) {
    throw std::invalid_argument(fmt::format("plot: image size {}x{} is outside {}..{} px", width,
                                            height, kMinImageSide, kMaxImageSide));
  }
  const int scale = figure.text_scale() ? figure.text_scale() : 1 + std::min(width, height) / 1000;
  FrameLayout f{Metrics(scale), 0, height, {}};
  const Metrics& m = f.metrics;
  if (!figure.title().empty()) f.grid_top = m.char_h + 2 * m.pad;
  f.legend_rows = LegendRows(legend, width, m);
  if (!f.legend_rows.empty()) {
    f.grid_bottom -= static_cast<int>(f.legend_rows.size()) * (m.char_h + m.pad) + m.pad;
  }
  return f;
}

// Extent of the present values, lo > hi when there are none.
struct Extent {
  double lo = INFINITY, hi = -INFINITY;
  void Add(double v) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
};

double Pad(double v) { return v != 0 ? 0.1 * std::abs(v) : 1; }

AxisLayout ResolveAxis(const AxisRange& fixed, Extent data, int max_intervals) {
  double lo = fixed.min.value_or(data.lo);
  double hi = fixed.max.value_or(data.hi);
  if (fixed.min && fixed.max) {
    return {lo, hi, NiceTicks(lo, hi, max_intervals)};
  }
  if (!(lo < hi)) {  // no data, constant data, or data beyond the one fixed end
    if (fixed.min) {
      hi = lo + Pad(lo);
    } else if (fixed.max) {
      lo = hi - Pad(hi);
    } else if (data.lo > data.hi) {
      lo = 0;
      hi = 1;
    } else {
      const double p = Pad(lo);
      hi = lo + p;
      lo -= p;
    }
  }
  const double step = NiceTicks(lo, hi, max_intervals).step;
  if (!fixed.min) lo = std::floor(lo / step + 1e-9) * step;
  if (!fixed.max) hi = std::ceil(hi / step - 1e-9) * step;
  return {lo, hi, NiceTicks(lo, hi, max_intervals + 2)};
}

std::pair<Extent, Extent> DataExtents(const Panel& p) {
  Extent x, y;
  for (const Series& s : p.series) {
    for (size_t i = 0; i < s.x.size(); ++i) {
      if (Present(s.x[i]) && Present(s.y[i])) {
        x.Add(s.x[i]);
        y.Add(s.y[i]);
      }
    }
  }
  for (const Band& b : p.bands) {
    for (size_t i = 0; i < b.x.size(); ++i) {
      if (Present(b.x[i]) && Present(b.lo[i]) && Present(b.hi[i])) {
        x.Add(b.x[i]);
        y.Add(b.lo[i]);
        y.Add(b.hi[i]);
      }
    }
  }
  for (const RefLine& l : p.ref_lines) y.Add(l.y);
  return {x, y};
}

int MaxLabelWidth(const Ticks& ticks, const Metrics& m) {
  int w = 0;
  for (double v : ticks.values) w = std::max(w, m.TextWidth(FormatTick(v, ticks.step)));
  return w;
}

PanelLayout LayoutPlot(const Figure& figure, const FrameLayout& f, int width, int row, int col) {
  const Panel& p = figure.panel(row, col);
  const Metrics& m = f.metrics;
  const int grid_h = f.grid_bottom - f.grid_top;
  const int x0 = col * width / figure.cols(), x1 = (col + 1) * width / figure.cols();
  const int y0 = f.grid_top + row * grid_h / figure.rows();
  const int y1 = f.grid_top + (row + 1) * grid_h / figure.rows();

  PanelLayout l;
  l.top = y0 + m.pad + (p.title.empty() ? 0 : m.char_h + m.pad);
  l.bottom = y1 - 1 - (1 + m.tick + m.pad / 2 + m.char_h + m.pad) -
             (p.x_label.empty() ? 0 : m.char_h + m.pad);
  const auto [x_data, y_data] = DataExtents(p);
  const int plot_h = l.bottom - l.top;
  if (plot_h >= kMinPlotSide) {
    l.y = ResolveAxis(p.y_range, y_data, std::max(1, plot_h / (3 * m.char_h)));
  }
  l.left = x0 + m.pad + (p.y_label.empty() ? 0 : m.char_h + m.pad) + MaxLabelWidth(l.y.ticks, m) +
           m.pad / 2 + m.tick + 1;
  l.right = x1 - 1 - m.pad - 3 * m.char_w;
  const int plot_w = l.right - l.left;
  if (plot_w < kMinPlotSide || plot_h < kMinPlotSide) {
    throw std::invalid_argument(fmt::format(
        "plot: panel ({}, {}) gets a {}x{} px plot area, below {} px; use a larger image, fewer "
        "panels or a smaller text scale",
        row, col, plot_w, plot_h, kMinPlotSide));
  }
  l.x = ResolveAxis(p.x_range, x_data, std::max(1, plot_w / (10 * m.char_w)));
  return l;
}

class Canvas {
 public:
  Canvas(int width, int height)
      : image_{width, height,
               std::vector<std::uint8_t>(static_cast<size_t>(width) * height * 3, 255)} {
    Unclip();
  }
  void Clip(int x0, int y0, int x1, int y1) {
    clip_ = {std::max(0, x0), std::max(0, y0), std::min(image_.width - 1, x1),
             std::min(image_.height - 1, y1)};
  }
  void Unclip() { clip_ = {0, 0, image_.width - 1, image_.height - 1}; }
  // Fills the inclusive rectangle, blending `color` over what is there at `alpha`.
  void Fill(int x0, int y0, int x1, int y1, Rgb color, double alpha = 1) {
    const int rgb[3] = {color.r, color.g, color.b};
    for (int y = std::max(y0, clip_[1]); y <= std::min(y1, clip_[3]); ++y) {
      for (int x = std::max(x0, clip_[0]); x <= std::min(x1, clip_[2]); ++x) {
        std::uint8_t* px = &image_.pixels[(static_cast<size_t>(y) * image_.width + x) * 3];
        for (int k = 0; k < 3; ++k) {
          px[k] = static_cast<std::uint8_t>(std::lround(px[k] + (rgb[k] - px[k]) * alpha));
        }
      }
    }
  }
  void Dot(int x, int y, int width, Rgb color) {
    const int x0 = x - width / 2, y0 = y - width / 2;
    Fill(x0, y0, x0 + width - 1, y0 + width - 1, color);
  }
  // A straight line of `width` px between two pixel positions (Bresenham, square brush).
  void Line(int x0, int y0, int x1, int y1, int width, Rgb color) {
    const int dx = std::abs(x1 - x0), dy = -std::abs(y1 - y0);
    const int sx = x0 < x1 ? 1 : -1, sy = y0 < y1 ? 1 : -1;
    for (int err = dx + dy;;) {
      Dot(x0, y0, width, color);
      if (x0 == x1 && y0 == y1) break;
      const int e2 = 2 * err;
      if (e2 >= dy) err += dy, x0 += sx;
      if (e2 <= dx) err += dx, y0 += sy;
    }
  }
  // Text with its bounding box's top-left at (x, y); `vertical` turns it to read bottom to top.
  void Text(int x, int y, const std::string& text, const Metrics& m, Rgb color,
            bool vertical = false) {
    const int s = m.scale, length = m.TextWidth(text);
    for (size_t k = 0; k < text.size(); ++k) {
      const auto& glyph = Glyph(text[k]);
      for (int gy = 0; gy < kGlyphCellHeight; ++gy) {
        for (int gx = 0; gx < kGlyphCellWidth - 1; ++gx) {
          if (!(glyph[gy] >> (kGlyphCellWidth - 2 - gx) & 1)) continue;
          const int u = (static_cast<int>(k) * kGlyphCellWidth + gx) * s, v = gy * s;
          const int px = vertical ? x + v : x + u, py = vertical ? y + length - u - s : y + v;
          Fill(px, py, px + s - 1, py + s - 1, color);
        }
      }
    }
  }
  RgbImage Take() { return std::move(image_); }

 private:
  RgbImage image_;
  std::array<int, 4> clip_;  // x0, y0, x1, y1 inclusive
};

// Data value at a (fractional) pixel position: the inverse of PanelLayout::PixelX / PixelY.
double DataX(const PanelLayout& l, double px) {
  return l.x.min + (px - l.left) / (l.right - l.left) * (l.x.max - l.x.min);
}
double DataY(const PanelLayout& l, double py) {
  return l.y.min + (l.bottom - py) / (l.bottom - l.top) * (l.y.max - l.y.min);
}

// Cohen-Sutherland: shortens the segment (in data units) to the box; false when it misses the box.
// A clipped end is put exactly on the boundary it crosses, so long vertical or horizontal segments
// with ends far outside (|value| up to 1e100) keep their position; the products stay below 1e201.
bool ClipSegment(double& x0, double& y0, double& x1, double& y1, double xmin, double ymin,
                 double xmax, double ymax) {
  const auto outcode = [&](double x, double y) {
    return (x < xmin) | (x > xmax) << 1 | (y < ymin) << 2 | (y > ymax) << 3;
  };
  for (int moves = 0; moves < 8; ++moves) {  // each end crosses at most two boundaries
    const int c0 = outcode(x0, y0), c1 = outcode(x1, y1);
    if (!(c0 | c1)) return true;
    if (c0 & c1) return false;
    const int c = c0 ? c0 : c1;
    double x, y;
    if (c & 12) {
      y = c & 8 ? ymax : ymin;
      x = x0 + (x1 - x0) * (y - y0) / (y1 - y0);
    } else {
      x = c & 2 ? xmax : xmin;
      y = y0 + (y1 - y0) * (x - x0) / (x1 - x0);
    }
    (c == c0 ? x0 : x1) = x;
    (c == c0 ? y0 : y1) = y;
  }
  return false;
}

void DrawSeries(Canvas& canvas, const PanelLayout& l, const Series& s, Rgb color) {
  // Box a line width beyond the plot, in data units, so clipped ends still reach the edge.
  const double xmin = DataX(l, l.left - s.width), xmax = DataX(l, l.right + s.width);
  const double ymin = DataY(l, l.bottom + s.width), ymax = DataY(l, l.top - s.width);
  const auto present = [&](size_t i) {
    return i < s.x.size() && Present(s.x[i]) && Present(s.y[i]);
  };
  for (size_t i = 0; i < s.x.size(); ++i) {
    if (!present(i)) continue;
    if (present(i + 1)) {
      double ax = s.x[i], ay = s.y[i], bx = s.x[i + 1], by = s.y[i + 1];
      if (!ClipSegment(ax, ay, bx, by, xmin, ymin, xmax, ymax)) continue;
      canvas.Line(std::lround(l.PixelX(ax)), std::lround(l.PixelY(ay)), std::lround(l.PixelX(bx)),
                  std::lround(l.PixelY(by)), s.width, color);
    } else if (i == 0 || !present(i - 1)) {
      const double x = s.x[i], y = s.y[i];
      if (x >= xmin && x <= xmax && y >= ymin && y <= ymax) {
        canvas.Dot(std::lround(l.PixelX(x)), std::lround(l.PixelY(y)), s.width, color);
      }
    }
  }
}

// Marks the band's pixels in a mask first so that each pixel is blended once.
void DrawBand(Canvas& canvas, const PanelLayout& l, const Band& b, Rgb color) {
  const int w = l.right - l.left + 1, h = l.bottom - l.top + 1;
  std::vector<std::uint8_t> mask(static_cast<size_t>(w) * h, 0);
  const auto clamp_row = [&](double py) {
    return static_cast<int>(std::lround(std::clamp(py, l.top - 1.0, l.bottom + 1.0)));
  };
  const auto mark_column = [&](int c, double lo, double hi) {
    const int r0 = std::max(l.top, clamp_row(l.PixelY(std::max(lo, hi))));
    const int r1 = std::min(l.bottom, clamp_row(l.PixelY(std::min(lo, hi))));
    for (int r = r0; r <= r1; ++r) mask[static_cast<size_t>(r - l.top) * w + (c - l.left)] = 1;
  };
  const auto present = [&](size_t i) {
    return i < b.x.size() && Present(b.x[i]) && Present(b.lo[i]) && Present(b.hi[i]);
  };
  const auto fill_segment = [&](size_t a, size_t z) {
    if (b.x[a] > b.x[z]) std::swap(a, z);
    const double span = b.x[z] - b.x[a];
    const double first = std::clamp(std::ceil(l.PixelX(b.x[a])), l.left * 1.0, l.right + 1.0);
    const double last = std::clamp(std::floor(l.PixelX(b.x[z])), l.left - 1.0, l.right * 1.0);
    for (int c = static_cast<int>(first); c <= static_cast<int>(last); ++c) {
      if (span > 0) {
        const double t = std::clamp((DataX(l, c) - b.x[a]) / span, 0.0, 1.0);
        mark_column(c, b.lo[a] + t * (b.lo[z] - b.lo[a]), b.hi[a] + t * (b.hi[z] - b.hi[a]));
      } else {  // a vertical step
        mark_column(c, std::min(b.lo[a], b.lo[z]), std::max(b.hi[a], b.hi[z]));
      }
    }
  };
  for (size_t i = 0; i < b.x.size(); ++i) {
    if (!present(i)) continue;
    if (present(i + 1)) {
      fill_segment(i, i + 1);
    } else if (i == 0 || !present(i - 1)) {  // a lone point fills its nearest column
      const double px = std::clamp(l.PixelX(b.x[i]), l.left - 1.0, l.right + 1.0);
      const int c = static_cast<int>(std::lround(px));
      if (c >= l.left && c <= l.right) mark_column(c, b.lo[i], b.hi[i]);
    }
  }
  for (int r = 0; r < h; ++r) {
    for (int c = 0; c < w; ++c) {
      if (mask[static_cast<size_t>(r) * w + c]) {
        canvas.Fill(l.left + c, l.top + r, l.left + c, l.top + r, color, b.opacity);
      }
    }
  }
}

int RefLineRow(const PanelLayout& l, const RefLine& line) {
  return static_cast<int>(std::lround(std::clamp(l.PixelY(line.y), -1e6, 1e6))) - line.width / 2;
}

// Dashes of 5 widths with gaps of 3, starting at the plot's left edge.
void DrawRefLine(Canvas& canvas, const PanelLayout& l, const RefLine& line) {
  const int y0 = RefLineRow(l, line), dash = 5 * line.width, period = dash + 3 * line.width;
  for (int x = l.left; x <= l.right; ++x) {
    if (!line.dashed || (x - l.left) % period < dash) {
      canvas.Fill(x, y0, x, y0 + line.width - 1, line.color);
    }
  }
}

// Above the line's right end (below when there is no room), on white so that curves do not hide it.
void DrawRefLabel(Canvas& canvas, const PanelLayout& l, const RefLine& line, const Metrics& m) {
  const int y0 = RefLineRow(l, line);
  if (line.label.empty() || y0 + line.width <= l.top || y0 > l.bottom) return;
  const int x = l.right - m.pad - m.TextWidth(line.label);
  const int above = y0 - m.scale - m.char_h;
  const int y = above >= l.top ? above : y0 + line.width + m.scale;
  canvas.Fill(x - m.scale, y, x + m.TextWidth(line.label) - 1, y + m.char_h - 1, kWhite);
  canvas.Text(x, y, line.label, m, line.color);
}

void DrawGrid(Canvas& canvas, const PanelLayout& l) {
  for (double v : l.x.ticks.values) {
    const int x = static_cast<int>(std::lround(l.PixelX(v)));
    canvas.Fill(x, l.top, x, l.bottom, kGrid);
  }
  for (double v : l.y.ticks.values) {
    const int y = static_cast<int>(std::lround(l.PixelY(v)));
    canvas.Fill(l.left, y, l.right, y, kGrid);
  }
}

void DrawFrameAndLabels(Canvas& canvas, const PanelLayout& l, const Panel& p, const Metrics& m) {
  const int s = m.scale;
  canvas.Fill(l.left - s, l.top - s, l.right + s, l.top - 1, kInk);
  canvas.Fill(l.left - s, l.bottom + 1, l.right + s, l.bottom + s, kInk);
  canvas.Fill(l.left - s, l.top, l.left - 1, l.bottom, kInk);
  canvas.Fill(l.right + 1, l.top, l.right + s, l.bottom, kInk);
  const int label_top = l.bottom + 1 + m.tick + m.pad / 2;
  for (double v : l.x.ticks.values) {
    const int x = static_cast<int>(std::lround(l.PixelX(v)));
    canvas.Fill(x - (s - 1) / 2, l.bottom + 1, x + s / 2, l.bottom + m.tick, kInk);
    const std::string text = FormatTick(v, l.x.ticks.step);
    canvas.Text(x - (m.TextWidth(text) - s) / 2, label_top, text, m, kInk);
  }
  for (double v : l.y.ticks.values) {
    const int y = static_cast<int>(std::lround(l.PixelY(v)));
    canvas.Fill(l.left - m.tick, y - (s - 1) / 2, l.left - 1, y + s / 2, kInk);
    const std::string text = FormatTick(v, l.y.ticks.step);
    canvas.Text(l.left - 1 - m.tick - m.pad / 2 - m.TextWidth(text), y - m.CapMiddle(), text, m,
                kInk);
  }
  const int mid_x = (l.left + l.right) / 2, mid_y = (l.top + l.bottom) / 2;
  if (!p.x_label.empty()) {
    canvas.Text(mid_x - m.TextWidth(p.x_label) / 2, label_top + m.char_h + m.pad, p.x_label, m,
                kInk);
  }
  if (!p.y_label.empty()) {
    const int x = l.left - 1 - m.tick - m.pad / 2 - MaxLabelWidth(l.y.ticks, m) - m.pad - m.char_h;
    canvas.Text(x, mid_y - m.TextWidth(p.y_label) / 2, p.y_label, m, kInk, /*vertical=*/true);
  }
  if (!p.title.empty()) {
    canvas.Text(mid_x - m.TextWidth(p.title) / 2, l.top - m.pad - m.char_h, p.title, m, kInk);
  }
}

void DrawLegend(Canvas& canvas, const FrameLayout& f, const std::vector<LegendEntry>& entries,
                int width) {
  const Metrics& m = f.metrics;
  int y = f.grid_bottom + m.pad;
  for (const LegendRow& row : f.legend_rows) {
    int x = (width - row.width) / 2;
    for (size_t i : row.entries) {
      const LegendEntry& e = entries[i];
      const int mid = y + m.CapMiddle();
      if (e.width > 0) {
        canvas.Line(x, mid, x + m.swatch - 1, mid, e.width, e.color);
      } else {
        canvas.Fill(x, y + m.scale, x + m.swatch - 1, y + 8 * m.scale, e.color, e.opacity);
      }
      canvas.Text(x + m.swatch + m.char_w, y, e.label, m, kInk);
      x += m.swatch + m.char_w + m.TextWidth(e.label) + m.entry_gap;
    }
    y += m.char_h + m.pad;
  }
}

}  // namespace

Rgb PaletteColor(int i) {
  // Tableau 10: ten hues that stay distinct on white and for common colour-vision deficiencies.
  static constexpr Rgb kPalette[] = {
      {31, 119, 180}, {255, 127, 14},  {44, 160, 44},   {214, 39, 40},  {148, 103, 189},
      {140, 86, 75},  {227, 119, 194}, {127, 127, 127}, {188, 189, 34}, {23, 190, 207}};
  constexpr int kCount = sizeof(kPalette) / sizeof(kPalette[0]);
  return kPalette[((i % kCount) + kCount) % kCount];
}

Figure::Figure(int rows, int cols) : rows_(rows), cols_(cols) {
  if (rows < 1 || rows > 16 || cols < 1 || cols > 16) {
    throw std::invalid_argument(
        fmt::format("plot: a {}x{} panel grid is outside 1..16 x 1..16", rows, cols));
  }
  panels_.resize(static_cast<size_t>(rows) * cols);
}

Panel& Figure::panel(int row, int col) {
  return const_cast<Panel&>(static_cast<const Figure&>(*this).panel(row, col));
}

const Panel& Figure::panel(int row, int col) const {
  if (row < 0 || row >= rows_ || col < 0 || col >= cols_) {
    throw std::out_of_range(
        fmt::format("plot: panel ({}, {}) is outside the {}x{} grid", row, col, rows_, cols_));
  }
  return panels_[static_cast<size_t>(row) * cols_ + col];
}

void Figure::set_text_scale(int scale) {
  if (scale < 0 || scale > 8) {
    throw std::invalid_argument(
        fmt::format("plot: text scale {} is outside 0..8 (0: automatic)", scale));
  }
  text_scale_ = scale;
}

Ticks NiceTicks(double lo, double hi, int max_intervals) {
  if (!(std::isfinite(lo) && std::isfinite(hi) && lo < hi) || max_intervals < 1) {
    throw std::invalid_argument(
        fmt::format("plot: no ticks for [{}, {}] in {} intervals", lo, hi, max_intervals));
  }
  const double raw = (hi - lo) / max_intervals;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  const double norm = raw / magnitude;
  Ticks ticks;
  ticks.step = (norm <= 1 + 1e-9   ? 1
                : norm <= 2 + 1e-9 ? 2
                : norm <= 5 + 1e-9 ? 5
                                   : 10) *
               magnitude;
  const double first = std::ceil(lo / ticks.step - 1e-9), last = std::floor(hi / ticks.step + 1e-9);
  // Bounded by max_intervals + 1 in exact arithmetic; the cap guards against rounding at huge lo.
  for (double k = first; k <= last && ticks.values.size() <= static_cast<size_t>(max_intervals);
       ++k) {
    const double v = k * ticks.step;
    ticks.values.push_back(std::abs(v) < ticks.step * 1e-9 ? 0.0 : v);
  }
  return ticks;
}

std::string FormatTick(double value, double step) {
  step = std::abs(step);
  if (std::abs(value) < step * 1e-6) value = 0;
  static constexpr struct {
    double scale;
    const char* suffix;
  } kUnits[] = {{1e12, "T"}, {1e9, "G"}, {1e6, "M"}, {1e3, "k"}};
  double scale = 1;
  const char* suffix = "";
  for (const auto& unit : kUnits) {
    if (std::abs(value) >= unit.scale) {
      scale = unit.scale;
      suffix = unit.suffix;
      break;
    }
  }
  const double scaled_step = step / scale;
  if (std::abs(value) >= 1e15 || (value != 0 && scaled_step < 1e-4) ||
      !std::isfinite(scaled_step)) {
    return fmt::format("{:.3g}", value);
  }
  int decimals = 0;
  while (decimals < 6) {
    const double shifted = scaled_step * std::pow(10.0, decimals);
    if (std::abs(shifted - std::round(shifted)) < 1e-6 * std::max(1.0, shifted)) break;
    ++decimals;
  }
  std::string text = fmt::format("{:.{}f}", value / scale, decimals);
  if (text.find('.') != std::string::npos) {
    text.erase(text.find_last_not_of('0') + 1);
    if (text.back() == '.') text.pop_back();
  }
  return text + suffix;
}

double PanelLayout::PixelX(double v) const {
  return left + (v - x.min) / (x.max - x.min) * (right - left);
}

double PanelLayout::PixelY(double v) const {
  return bottom - (v - y.min) / (y.max - y.min) * (bottom - top);
}

Rgb RgbImage::At(int x, int y) const {
  const size_t i = (static_cast<size_t>(y) * width + x) * 3;
  return {pixels[i], pixels[i + 1], pixels[i + 2]};
}

PanelLayout LayoutPanel(const Figure& figure, int width, int height, int row, int col) {
  figure.panel(row, col);  // throws std::out_of_range outside the grid
  Validate(figure);
  const FrameLayout frame =
      LayoutFrame(figure, LegendEntries(figure, AssignColors(figure)), width, height);
  return LayoutPlot(figure, frame, width, row, col);
}

RgbImage Render(const Figure& figure, int width, int height) {
  Validate(figure);
  const FigureColors colors = AssignColors(figure);
  const std::vector<LegendEntry> legend = LegendEntries(figure, colors);
  const FrameLayout frame = LayoutFrame(figure, legend, width, height);
  const Metrics& m = frame.metrics;
  Canvas canvas(width, height);
  if (!figure.title().empty()) {
    canvas.Text((width - m.TextWidth(figure.title())) / 2, m.pad, figure.title(), m, kInk);
  }
  for (int r = 0; r < figure.rows(); ++r) {
    for (int c = 0; c < figure.cols(); ++c) {
      const Panel& p = figure.panel(r, c);
      const size_t index = static_cast<size_t>(r) * figure.cols() + c;
      const PanelLayout l = LayoutPlot(figure, frame, width, r, c);
      canvas.Clip(l.left, l.top, l.right, l.bottom);
      DrawGrid(canvas, l);
      for (size_t i = 0; i < p.bands.size(); ++i) {
        DrawBand(canvas, l, p.bands[i], colors.bands[index][i]);
      }
      for (const RefLine& line : p.ref_lines) DrawRefLine(canvas, l, line);
      for (size_t i = 0; i < p.series.size(); ++i) {
        DrawSeries(canvas, l, p.series[i], colors.series[index][i]);
      }
      for (const RefLine& line : p.ref_lines) DrawRefLabel(canvas, l, line, m);
      canvas.Clip(c * width / figure.cols(), frame.grid_top, (c + 1) * width / figure.cols() - 1,
                  frame.grid_bottom - 1);
      DrawFrameAndLabels(canvas, l, p, m);
    }
  }
  canvas.Unclip();
  DrawLegend(canvas, frame, legend, width);
  return canvas.Take();
}

void SavePng(const Figure& figure, const std::filesystem::path& path, int width, int height) {
  const RgbImage image = Render(figure, width, height);
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  png.width = image.width;
  png.height = image.height;
  png.format = PNG_FORMAT_RGB;
  png_alloc_size_t size = 0;
  // The first call sizes the encoded image, the second encodes it.
  std::string bytes;
  if (png_image_write_to_memory(&png, nullptr, &size, 0, image.pixels.data(), 0, nullptr)) {
    bytes.resize(size);
    if (!png_image_write_to_memory(&png, bytes.data(), &size, 0, image.pixels.data(), 0, nullptr)) {
      size = 0;
    }
  }
  const std::string error = png.message;
  png_image_free(&png);
  if (size == 0) {
    throw std::runtime_error(fmt::format("plot: cannot encode {}: {}", path.string(), error));
  }
  bytes.resize(size);
  try {
    WriteFileAtomically(path, bytes);
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string("plot: ") + e.what());
  }
}

}  // namespace flam::common
