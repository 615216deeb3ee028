#include "common/statistics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace flam::common {
namespace {

TEST(StatisticsTest, MeanAndSampleStandardDeviation) {
  const std::vector<double> v = {2, 4, 4, 4, 5, 5, 7, 9};
  const MeanSd m = SampleMeanSd(v);
  EXPECT_DOUBLE_EQ(m.mean, 5);
  EXPECT_NEAR(m.sd, std::sqrt(32.0 / 7), 1e-12);  // n - 1 in the denominator
  EXPECT_EQ(SampleMeanSd(std::vector<double>{3}).sd, 0);
  EXPECT_TRUE(std::isnan(SampleMeanSd(std::vector<double>{}).mean));
}

TEST(StatisticsTest, PercentilesAreNearestRankValuesOfTheSample) {
  const std::vector<double> v = {5, 1, 4, 2, 3};  // unsorted on purpose
  EXPECT_EQ(Percentile(v, 0), 1);
  EXPECT_EQ(Percentile(v, 1), 5);
  EXPECT_EQ(Percentile(v, 0.5), 3);
  EXPECT_EQ(Percentile(v, 0.25), 2);  // rank 1.0
  EXPECT_EQ(Percentile(v, 0.99), 5);  // rank 3.96 rounds to 4
  EXPECT_EQ(Percentile(v, 7), 5);     // clamped to [0, 1]
  EXPECT_TRUE(std::isnan(Percentile({}, 0.5)));
}

TEST(StatisticsTest, MedianOfAnEvenCountIsTheUpperMiddleValue) {
  EXPECT_EQ(Median({4, 1, 3, 2}), 3);
  EXPECT_EQ(Median({7}), 7);
  EXPECT_EQ(Median({1, 2}), 2);
  EXPECT_TRUE(std::isnan(Median({})));
}

}  // namespace
}  // namespace flam::common
