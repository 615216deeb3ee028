#include "bench/learning/learning_curves.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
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
  const int s = RequireColumn(t, "step", source);
  const int len = RequireColumn(t, "length", source);
  const int v = RequireColumn(t, column, source);
  double sum = 0, steps = 0;
  for (const auto& row : t.rows) {
    if (row[s] <= from_step || row[s] > to_step || !std::isfinite(row[v])) continue;
    sum += row[v];
    steps += row[len];
  }
  return steps > 0 ? sum / steps : std::nan("");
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

}  // namespace flam::bench
