// dm_control's rewards.tolerance against values computed by hand from its definition
// (docs/humanoid_bench.md §9; dm_control/utils/rewards.py).
#include "actors/sim/tolerance.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace flam::sim {
namespace {

constexpr double kEps = 1e-12;

TEST(ToleranceTest, IsOneInsideTheBoundsWhateverTheSigmoid) {
  for (Sigmoid s :
       {Sigmoid::kGaussian, Sigmoid::kLinear, Sigmoid::kQuadratic, Sigmoid::kLongTail}) {
    const Tolerance tol({-1, 2, 0.5, s, 0.1});
    EXPECT_EQ(tol(-1), 1.0);
    EXPECT_EQ(tol(0.3), 1.0);
    EXPECT_EQ(tol(2), 1.0);
  }
}

TEST(ToleranceTest, ZeroMarginIsAHardIndicator) {
  const Tolerance tol({-1, 1, 0});
  EXPECT_EQ(tol(0.999), 1.0);
  EXPECT_EQ(tol(1.001), 0.0);
  EXPECT_EQ(tol(-1.5), 0.0);
}

TEST(ToleranceTest, GaussianIsValueAtMarginToTheSquaredDistance) {
  // docs/humanoid_bench.md §9: gaussian S(x, v) = v^(x^2); with v = 0.1 one margin away gives
  // 0.1, two give 1e-4.
  const Tolerance tol({0, 0, 2});
  EXPECT_NEAR(tol(2), 0.1, kEps);
  EXPECT_NEAR(tol(-4), 1e-4, kEps);
  EXPECT_NEAR(tol(1), std::pow(0.1, 0.25), kEps);
}

TEST(ToleranceTest, DistanceIsMeasuredFromTheNearestBound) {
  const Tolerance tol({1, 3, 1});
  EXPECT_NEAR(tol(0.5), std::pow(0.1, 0.25), kEps);  // 0.5 below lo
  EXPECT_NEAR(tol(3.5), std::pow(0.1, 0.25), kEps);  // 0.5 above hi
}

TEST(ToleranceTest, LinearFallsToValueAtMarginAndIsZeroBeyondItsSupport) {
  // docs/humanoid_bench.md §9: linear, s = 1 - v: 1 - x s for |x s| < 1.
  const Tolerance upright({0.9, kInf, 1.9, Sigmoid::kLinear, 0});  // HB torso upright
  EXPECT_NEAR(upright(0.0), 1 - 0.9 / 1.9, kEps);
  EXPECT_NEAR(upright(-1.0), 0.0, kEps);  // (1 + zz) / 1.9 = 0
  const Tolerance half({0, 0, 1, Sigmoid::kLinear, 0.5});
  EXPECT_NEAR(half(1), 0.5, kEps);
  EXPECT_NEAR(half(0.5), 0.75, kEps);
  EXPECT_EQ(half(3), 0.0);
}

TEST(ToleranceTest, QuadraticIsOneMinusTheScaledSquare) {
  // docs/humanoid_bench.md §9: quadratic, s = sqrt(1 - v): 1 - (x s)^2 for |x s| < 1 (HB's
  // small_control with v = 0).
  const Tolerance tol({0, 0, 10, Sigmoid::kQuadratic, 0});
  EXPECT_NEAR(tol(3), 1 - 0.09, kEps);
  EXPECT_NEAR(tol(-5), 0.75, kEps);
  EXPECT_EQ(tol(10), 0.0);
  EXPECT_EQ(tol(12), 0.0);
}

TEST(ToleranceTest, EveryOtherSigmoidMatchesItsFormulaAtHalfAMargin) {
  const double v = 0.2, x = 0.5;
  struct Case {
    Sigmoid s;
    double expected;
  } cases[] = {
      {Sigmoid::kHyperbolic, 1 / std::cosh(x * std::acosh(1 / v))},
      {Sigmoid::kLongTail, 1 / (std::pow(x * std::sqrt(1 / v - 1), 2) + 1)},
      {Sigmoid::kReciprocal, 1 / (x * (1 / v - 1) + 1)},
      {Sigmoid::kCosine,
       (1 + std::cos(std::numbers::pi * x * std::acos(2 * v - 1) / std::numbers::pi)) / 2},
      {Sigmoid::kTanhSquared, 1 - std::pow(std::tanh(x * std::atanh(std::sqrt(1 - v))), 2)},
  };
  for (const auto& c : cases) {
    const Tolerance tol({0, 0, 1, c.s, v});
    EXPECT_NEAR(tol(x), c.expected, kEps) << SigmoidName(c.s);
    EXPECT_NEAR(tol(1), v, 1e-12) << SigmoidName(c.s) << " at one margin";
  }
}

TEST(ToleranceTest, RejectsParametersDmControlRejects) {
  EXPECT_THROW(Tolerance({1, 0, 1}), std::invalid_argument);                         // lo > hi
  EXPECT_THROW(Tolerance({0, 0, -1}), std::invalid_argument);                        // margin < 0
  EXPECT_THROW(Tolerance({0, 0, 1, Sigmoid::kGaussian, 0}), std::invalid_argument);  // v = 0
  EXPECT_THROW(Tolerance({0, 0, 1, Sigmoid::kLinear, 1}), std::invalid_argument);    // v = 1
  EXPECT_NO_THROW(Tolerance({0, 0, 1, Sigmoid::kQuadratic, 0}));
}

}  // namespace
}  // namespace flam::sim
