#include "common/plot.h"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <system_error>

#include "common/child_process.h"
#include "common/data_path.h"

namespace flam::common {
namespace {

constexpr int kMinImageSide = 64;
constexpr int kMaxImageSide = 8192;
constexpr int kMaxLineWidth = 16;
constexpr double kMaxMagnitude = 1e100;
// matplotlib's import and one figure take about 2 s on a slow core; a busy host gets much more.
constexpr auto kScriptTimeout = std::chrono::seconds(120);
// The exit status plot_figure.py gives when matplotlib cannot be imported.
constexpr int kNoMatplotlib = 3;

bool Present(double v) { return std::isfinite(v) && std::abs(v) <= kMaxMagnitude; }
constexpr const char* kNotPlottable = "is not a finite value within +-1e100";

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

void CheckFigure(const Figure& figure) {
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

nlohmann::json Values(const std::vector<double>& v) {
  nlohmann::json out = nlohmann::json::array();
  for (double x : v) out.push_back(Present(x) ? nlohmann::json(x) : nlohmann::json(nullptr));
  return out;
}

nlohmann::json Color(Rgb c) { return fmt::format("#{:02x}{:02x}{:02x}", c.r, c.g, c.b); }

nlohmann::json Range(const AxisRange& r) {
  return {{"min", r.min ? nlohmann::json(*r.min) : nlohmann::json(nullptr)},
          {"max", r.max ? nlohmann::json(*r.max) : nlohmann::json(nullptr)}};
}

// The interpreter: $FLAM_PYTHON, else Debian's /usr/bin/python3 (where python3-matplotlib
// installs), else python3 on the PATH; "" when there is none.
std::string FindPython() {
  if (const char* p = std::getenv("FLAM_PYTHON"); p != nullptr && *p != '\0') {
    return access(p, X_OK) == 0 ? std::string(p) : std::string();
  }
  if (access("/usr/bin/python3", X_OK) == 0) return "/usr/bin/python3";
  const char* path = std::getenv("PATH");
  std::string dirs = path != nullptr ? path : "/usr/bin:/bin";
  for (size_t start = 0; start <= dirs.size();) {
    const size_t end = std::min(dirs.find(':', start), dirs.size());
    const std::filesystem::path candidate =
        std::filesystem::path(dirs.substr(start, end - start)) / "python3";
    if (end > start && access(candidate.c_str(), X_OK) == 0) return candidate.string();
    start = end + 1;
  }
  return {};
}

std::string Unavailable(const std::filesystem::path& path, const std::string& why) {
  return fmt::format(
      "plot: {} not drawn: {} (PNG plots are drawn with matplotlib: install python3-matplotlib, "
      "as deploy/install-deps.sh does)",
      path.string(), why);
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

void ValidateFigure(const Figure& figure) { CheckFigure(figure); }

std::string FigureJson(const Figure& figure, int width, int height) {
  CheckFigure(figure);
  const FigureColors colors = AssignColors(figure);
  nlohmann::json out = {{"format", "flam-figure"},
                        {"version", 1},
                        {"width", width},
                        {"height", height},
                        {"rows", figure.rows()},
                        {"cols", figure.cols()},
                        {"title", figure.title()},
                        {"panels", nlohmann::json::array()},
                        {"legend", nlohmann::json::array()}};
  for (int r = 0; r < figure.rows(); ++r) {
    for (int c = 0; c < figure.cols(); ++c) {
      const size_t i = static_cast<size_t>(r) * figure.cols() + c;
      const Panel& p = figure.panel(r, c);
      nlohmann::json pj = {{"row", r},
                           {"col", c},
                           {"title", p.title},
                           {"x_label", p.x_label},
                           {"y_label", p.y_label},
                           {"x_range", Range(p.x_range)},
                           {"y_range", Range(p.y_range)},
                           {"series", nlohmann::json::array()},
                           {"bands", nlohmann::json::array()},
                           {"ref_lines", nlohmann::json::array()}};
      for (size_t k = 0; k < p.series.size(); ++k) {
        const Series& s = p.series[k];
        pj["series"].push_back({{"label", s.label},
                                {"x", Values(s.x)},
                                {"y", Values(s.y)},
                                {"color", Color(colors.series[i][k])},
                                {"width", s.width}});
      }
      for (size_t k = 0; k < p.bands.size(); ++k) {
        const Band& b = p.bands[k];
        pj["bands"].push_back({{"label", b.label},
                               {"x", Values(b.x)},
                               {"lo", Values(b.lo)},
                               {"hi", Values(b.hi)},
                               {"color", Color(colors.bands[i][k])},
                               {"opacity", b.opacity}});
      }
      for (const RefLine& l : p.ref_lines) {
        pj["ref_lines"].push_back({{"label", l.label},
                                   {"y", l.y},
                                   {"color", Color(l.color)},
                                   {"dashed", l.dashed},
                                   {"width", l.width}});
      }
      out["panels"].push_back(pj);
    }
  }
  for (const LegendEntry& e : LegendEntries(figure, colors)) {
    out["legend"].push_back({{"label", e.label},
                             {"color", Color(e.color)},
                             {"width", e.width},
                             {"opacity", e.opacity}});
  }
  return out.dump();
}

void SavePng(const Figure& figure, const std::filesystem::path& path, int width, int height) {
  if (width < kMinImageSide || width > kMaxImageSide || height < kMinImageSide ||
      height > kMaxImageSide) {
    throw std::invalid_argument(fmt::format("plot: a {}x{} px image is outside {}..{} px", width,
                                            height, kMinImageSide, kMaxImageSide));
  }
  const std::string spec = FigureJson(figure, width, height);
  const std::string python = FindPython();
  if (python.empty()) {
    throw PlotUnavailable(Unavailable(path, std::getenv("FLAM_PYTHON") != nullptr
                                                ? "$FLAM_PYTHON is not an executable"
                                                : "no python3 on the PATH"));
  }
  std::filesystem::path script;
  try {
    script = FindDataFile("common/plot_figure.py");
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(fmt::format("plot: {} not drawn: {}", path.string(), e.what()));
  }
  // The spec and the image go to temporary files beside `path`; the image is renamed over it.
  const std::string stem = fmt::format("{}.{}", path.string(), getpid());
  const std::filesystem::path spec_file = stem + ".json.part";
  const std::filesystem::path png_file = stem + ".png.part";
  const std::filesystem::path log_file = stem + ".log.part";
  const auto cleanup = [&] {
    std::error_code ec;
    for (const auto& f : {spec_file, png_file, log_file}) std::filesystem::remove(f, ec);
  };
  {
    std::ofstream out(spec_file, std::ios::binary | std::ios::trunc);
    out << spec;
    if (!out.flush()) {
      cleanup();
      throw std::runtime_error(fmt::format("plot: cannot write {}", spec_file.string()));
    }
  }
  std::optional<int> status;
  try {
    ChildProcess child({python, script.string(), spec_file.string(), png_file.string()}, log_file);
    status = child.Wait(kScriptTimeout);
  } catch (const std::exception& e) {
    cleanup();
    throw std::runtime_error(fmt::format("plot: {} not drawn: {}", path.string(), e.what()));
  }
  std::string log;
  {
    std::ifstream in(log_file);
    for (std::string line; std::getline(in, line);) {
      if (!line.empty()) log = line;  // the last line says why
    }
  }
  if (status != 0 || !std::filesystem::exists(png_file)) {
    cleanup();
    if (status == kNoMatplotlib) throw PlotUnavailable(Unavailable(path, log));
    throw std::runtime_error(fmt::format(
        "plot: {} not drawn: {} ({})", path.string(),
        status ? fmt::format("{} exited with status {}", script.filename().string(), *status)
               : fmt::format("{} took longer than {} s", script.filename().string(),
                             kScriptTimeout.count()),
        log.empty() ? "no message" : log));
  }
  std::error_code ec;
  std::filesystem::rename(png_file, path, ec);
  if (ec) {
    cleanup();
    throw std::runtime_error(fmt::format("plot: cannot write {}: {}", path.string(), ec.message()));
  }
  cleanup();
}

}  // namespace flam::common
