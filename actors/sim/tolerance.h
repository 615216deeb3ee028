// dm_control's reward shaping primitive `rewards.tolerance` and its sigmoids
// (docs/humanoid_bench.md §9; dm_control/utils/rewards.py). The only implementation in the project:
// every shaped term uses it.
#pragma once

#include <limits>
#include <string_view>

namespace flam::sim {

enum class Sigmoid {
  kGaussian,
  kHyperbolic,
  kLongTail,
  kReciprocal,
  kCosine,
  kLinear,
  kQuadratic,
  kTanhSquared,
};

inline constexpr double kInf = std::numeric_limits<double>::infinity();

// The shaping parameters of one term: 1 inside [lo, hi]; outside, S(d, value_at_margin) with
// d = distance to the nearest bound / margin, so the value is `value_at_margin` at one margin away.
// margin 0 gives a hard 0/1 indicator.
struct ToleranceParams {
  double lo = 0;
  double hi = 0;
  double margin = 0;
  Sigmoid sigmoid = Sigmoid::kGaussian;
  double value_at_margin = 0.1;  // dm_control's default
};

// A validated tolerance with its sigmoid scale precomputed (evaluation does no log/sqrt).
class Tolerance {
 public:
  // Throws std::invalid_argument when lo > hi, margin < 0, or value_at_margin is outside (0, 1)
  // ([0, 1) for cosine, linear and quadratic), as dm_control does.
  explicit Tolerance(const ToleranceParams& params);

  double operator()(double x) const;
  const ToleranceParams& params() const { return p_; }

 private:
  double Sig(double d) const;

  ToleranceParams p_;
  double scale_ = 0;
};

// One-off evaluation (builds the Tolerance each call; prefer a stored Tolerance in hot code).
double ToleranceValue(double x, const ToleranceParams& params);

std::string_view SigmoidName(Sigmoid s);

}  // namespace flam::sim
