#include "bench/learning/learning_curves.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <stdexcept>

#include "common/csv.h"

namespace flam::bench {
namespace {

int RequireColumn(const common::CsvTable& t, const std::string& name,
                  const std::filesystem::path& path) {
  const int c = t.Column(name);
  if (c < 0) throw std::runtime_error(path.string() + ": no column '" + name + "'");
  return c;
}

// A train.csv column summed over the episodes that ended in (from, to] and have a value, with
// their count and, when `length` is a column index, their summed lengths.
struct IntervalSums {
  double sum = 0, steps = 0;
  int episodes = 0;
};
IntervalSums SumInterval(const common::CsvTable& t, const std::string& column, int length,
                         double from_step, double to_step, const std::filesystem::path& source) {
  const int s = RequireColumn(t, "step", source);
  const int v = RequireColumn(t, column, source);
  IntervalSums out;
  for (const auto& row : t.rows) {
    if (row[s] <= from_step || row[s] > to_step || !std::isfinite(row[v])) continue;
    out.sum += row[v];
    if (length >= 0) out.steps += row[length];
    ++out.episodes;
  }
  return out;
}

}  // namespace

Curve ReadEvalCurve(const std::filesystem::path& eval_csv) {
  if (!std::filesystem::exists(eval_csv)) {
    throw std::runtime_error(eval_csv.string() + ": no evaluation log (did the run start?)");
  }
  const common::CsvTable t = common::ReadCsv(eval_csv);
  const int s = RequireColumn(t, "step", eval_csv);
  const int r = RequireColumn(t, "mean_return", eval_csv);
  Curve c;
  for (const auto& row : t.rows) {
    if (!std::isfinite(row[s]) || !std::isfinite(row[r])) continue;
    // A resumed run may log an evaluation twice; keep the last one of each step.
    if (!c.step.empty() && row[s] <= c.step.back()) {
      while (!c.step.empty() && c.step.back() >= row[s]) {
        c.step.pop_back();
        c.value.pop_back();
      }
    }
    c.step.push_back(row[s]);
    c.value.push_back(row[r]);
  }
  return c;
}

Curve SnapToGrid(const Curve& c, double grid) {
  if (grid <= 0) return c;
  Curve out;
  for (size_t i = 0; i < c.step.size(); ++i) {
    const double x = std::floor(c.step[i] / grid) * grid;
    if (!out.step.empty() && out.step.back() == x) {
      out.value.back() = c.value[i];
      continue;
    }
    out.step.push_back(x);
    out.value.push_back(c.value[i]);
  }
  return out;
}

double PerStepMean(const std::filesystem::path& train_csv, const std::string& column,
                   double from_step, double to_step) {
  return PerStepMean(common::ReadCsv(train_csv), column, from_step, to_step, train_csv);
}

double PerStepMean(const common::CsvTable& t, const std::string& column, double from_step,
                   double to_step, const std::filesystem::path& source) {
  const IntervalSums i =
      SumInterval(t, column, RequireColumn(t, "length", source), from_step, to_step, source);
  return i.steps > 0 ? i.sum / i.steps : std::nan("");
}

EpisodeMean MeanPerEpisode(const common::CsvTable& t, const std::string& column, double from_step,
                           double to_step, const std::filesystem::path& source) {
  const IntervalSums i = SumInterval(t, column, -1, from_step, to_step, source);
  return {i.episodes > 0 ? i.sum / i.episodes : std::nan(""), i.episodes};
}

SeedBand Aggregate(const std::vector<Curve>& curves) {
  if (curves.empty()) throw std::invalid_argument("Aggregate: no curves");
  std::set<double> common(curves[0].step.begin(), curves[0].step.end());
  for (size_t i = 1; i < curves.size(); ++i) {
    std::set<double> next;
    for (double x : curves[i].step) {
      if (common.count(x)) next.insert(x);
    }
    common = std::move(next);
  }
  SeedBand b;
  b.seeds = static_cast<int>(curves.size());
  for (double x : common) {
    double sum = 0, sq = 0, lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const Curve& c : curves) {
      const auto it = std::lower_bound(c.step.begin(), c.step.end(), x);
      const double y = c.value[static_cast<size_t>(it - c.step.begin())];
      sum += y;
      sq += y * y;
      lo = std::min(lo, y);
      hi = std::max(hi, y);
    }
    const double n = static_cast<double>(curves.size());
    const double mean = sum / n;
    b.step.push_back(x);
    b.mean.push_back(mean);
    b.min.push_back(lo);
    b.max.push_back(hi);
    // Sample standard deviation over seeds (0 for one seed).
    b.stddev.push_back(n > 1 ? std::sqrt(std::max(0.0, (sq - n * mean * mean) / (n - 1))) : 0.0);
  }
  return b;
}

double ValueAt(const Curve& c, double step) {
  if (c.step.empty()) return std::nan("");
  if (step <= c.step.front()) return c.value.front();
  if (step >= c.step.back()) return c.value.back();
  const auto it = std::lower_bound(c.step.begin(), c.step.end(), step);
  const auto i = static_cast<size_t>(it - c.step.begin());
  const double f = (step - c.step[i - 1]) / (c.step[i] - c.step[i - 1]);
  return c.value[i - 1] + f * (c.value[i] - c.value[i - 1]);
}

double NormalisedArea(const Curve& c) {
  if (c.step.empty()) return std::nan("");
  if (c.step.size() == 1) return c.value[0];
  double area = 0;
  for (size_t i = 1; i < c.step.size(); ++i) {
    area += 0.5 * (c.value[i] + c.value[i - 1]) * (c.step[i] - c.step[i - 1]);
  }
  return area / (c.step.back() - c.step.front());
}

std::optional<double> StepsToReach(const Curve& c, double threshold) {
  for (size_t i = 0; i < c.step.size(); ++i) {
    if (c.value[i] >= threshold) return c.step[i];
  }
  return std::nullopt;
}

namespace {

ReferenceBand BandOf(const std::vector<Curve>& curves) {
  const SeedBand b = Aggregate(curves);
  return {b.step, b.mean, b.min, b.max, b.seeds};
}

std::vector<std::string> SplitCells(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream ss(line);
  for (std::string c; std::getline(ss, c, ',');) {
    if (!c.empty() && c.back() == '\r') c.pop_back();
    cells.push_back(c);
  }
  return cells;
}

}  // namespace

ReferenceBand ReferenceBand::Until(double max_step) const {
  ReferenceBand out;
  out.seeds = seeds;
  for (size_t i = 0; i < step.size(); ++i) {
    out.step.push_back(step[i]);
    out.mean.push_back(mean[i]);
    out.min.push_back(min[i]);
    out.max.push_back(max[i]);
    if (step[i] > max_step) break;
  }
  return out;
}

ReferenceBand ReadReference(const std::filesystem::path& path, const std::string& selector) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path.string() + ": cannot open the reference curve");
  const std::string task = selector.substr(0, selector.find('/'));
  const std::string method =
      selector.find('/') == std::string::npos ? "" : selector.substr(selector.find('/') + 1);
  if (path.extension() == ".json") {
    nlohmann::json j;
    try {
      in >> j;
    } catch (const std::exception& e) {
      throw std::runtime_error(path.string() + ": not JSON (" + e.what() + ")");
    }
    if (!j.contains(task) || !j[task].contains(method)) {
      throw std::runtime_error(path.string() + ": no curve '" + selector +
                               "' (a Humanoid-Bench log needs task/method)");
    }
    std::vector<Curve> curves;
    for (const auto& [seed, run] : j[task][method].items()) {
      Curve c;
      for (size_t i = 0; i < run.at("million_steps").size(); ++i) {
        c.step.push_back(run["million_steps"][i].get<double>() * 1e6);
        c.value.push_back(run.at("return")[i].get<double>());
      }
      // Logged steps of a seed are not always exact multiples: put them on a 10k grid.
      curves.push_back(SnapToGrid(c, 10000));
    }
    return BandOf(curves);
  }
  std::string line;
  std::getline(in, line);
  const auto header = SplitCells(line);
  auto col = [&](const std::string& name) {
    const auto it = std::find(header.begin(), header.end(), name);
    return it == header.end() ? -1 : static_cast<int>(it - header.begin());
  };
  std::vector<std::vector<std::string>> rows;
  while (std::getline(in, line)) {
    if (!line.empty()) rows.push_back(SplitCells(line));
  }
  auto number = [&](const std::vector<std::string>& row, int c) {
    try {
      return std::stod(row.at(static_cast<size_t>(c)));
    } catch (const std::exception&) {
      throw std::runtime_error(path.string() + ": a row has no number in column " +
                               header[static_cast<size_t>(c)]);
    }
  };
  if (col("step") >= 0 && col("reward") >= 0 && col("seed") >= 0) {
    std::map<std::string, Curve> by_seed;
    for (const auto& row : rows) {
      Curve& c = by_seed[row.at(static_cast<size_t>(col("seed")))];
      c.step.push_back(number(row, col("step")));
      c.value.push_back(number(row, col("reward")));
    }
    std::vector<Curve> curves;
    curves.reserve(by_seed.size());
    for (auto& [seed, c] : by_seed) curves.push_back(std::move(c));
    if (curves.empty()) throw std::runtime_error(path.string() + ": no rows");
    return BandOf(curves);
  }
  for (const char* c : {"task", "method", "step", "mean", "min", "max"}) {
    if (col(c) < 0) {
      throw std::runtime_error(path.string() + ": no column '" + c +
                               "' (expected step,reward,seed or task,method,step,mean,min,max)");
    }
  }
  ReferenceBand out;
  for (const auto& row : rows) {
    if (row.at(static_cast<size_t>(col("task"))) != task ||
        row.at(static_cast<size_t>(col("method"))) != method) {
      continue;
    }
    out.step.push_back(number(row, col("step")));
    out.mean.push_back(number(row, col("mean")));
    out.min.push_back(number(row, col("min")));
    out.max.push_back(number(row, col("max")));
  }
  if (out.step.empty())
    throw std::runtime_error(path.string() + ": no rows for '" + selector + "'");
  out.seeds = col("n_seeds") >= 0 ? static_cast<int>(number(rows[0], col("n_seeds"))) : 0;
  return out;
}

}  // namespace flam::bench
