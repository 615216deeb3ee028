#include "reward_service/prior/diffusion.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace flam::reward_service {

std::vector<double> CosineAlphaBar(int steps) {
  auto f = [&](double t) {
    const double x = (t / steps + 0.008) / 1.008 * std::numbers::pi / 2;
    return std::cos(x) * std::cos(x);
  };
  std::vector<double> alpha_bar(steps);
  double prod = 1;
  for (int t = 0; t < steps; ++t) {
    const double beta = std::min(1 - f(t + 1) / f(t), 0.999);
    prod *= 1 - beta;
    alpha_bar[t] = prod;
  }
  return alpha_bar;
}

std::vector<int> DdimTimesteps(int steps, int count) {
  count = std::clamp(count, 1, steps);
  std::vector<int> ts;
  for (int i = count - 1; i >= 0; --i) {
    ts.push_back(static_cast<int>(std::lround((static_cast<double>(i) + 1) * steps / count)) - 1);
  }
  return ts;
}

}  // namespace flam::reward_service
