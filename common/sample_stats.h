// Sample mean and standard deviation of a few values (evaluation returns, per-seed results).
#pragma once

#include <algorithm>
#include <cmath>
#include <span>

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

}  // namespace flam::common
