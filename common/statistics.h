// Summary statistics of a few values: sample mean and standard deviation (evaluation returns,
// per-seed results), percentiles and medians (benchmark repeats, latencies). The one definition
// every process and benchmark uses.
#pragma once

#include <algorithm>
#include <cmath>
#include <span>
#include <utility>
#include <vector>

namespace flam::common {

struct MeanSd {
  double mean = NAN;  // NaN for no values
  double sd = 0;      // sample standard deviation (n - 1); 0 for fewer than two values
};

inline MeanSd SampleMeanSd(std::span<const double> values) {
  if (values.empty()) return {};
  double sum = 0, sq = 0;
  for (double v : values) sum += v, sq += v * v;
  const double n = static_cast<double>(values.size());
  const double mean = sum / n;
  return {mean, n > 1 ? std::sqrt(std::max(0.0, (sq - n * mean * mean) / (n - 1))) : 0.0};
}

// The q-quantile (0 <= q <= 1) by nearest rank: the sorted values' element round(q * (n - 1)),
// one of the values itself (no interpolation). NaN for no values.
inline double Percentile(std::vector<double> values, double q) {
  if (values.empty()) return NAN;
  std::sort(values.begin(), values.end());
  const double rank = std::clamp(q, 0.0, 1.0) * static_cast<double>(values.size() - 1);
  return values[static_cast<size_t>(std::lround(rank))];
}

// The median by the same rule: the middle value, the upper of the two middle ones for an even
// count. NaN for no values.
inline double Median(std::vector<double> values) { return Percentile(std::move(values), 0.5); }

}  // namespace flam::common
