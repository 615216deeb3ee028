#include "learner/service/update_schedule.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace flam::learner {
namespace {

TEST(UpdateScheduleTest, NoUpdatesDuringTheSeedPhaseThenABurstThenOnePerStep) {
  const UpdateSchedule s(/*seed_steps=*/100, /*ratio=*/1.0);
  EXPECT_EQ(s.Allowed(0), 0);
  EXPECT_EQ(s.Allowed(99), 0);
  EXPECT_EQ(s.Allowed(100), 100) << "the burst: seed_steps updates at once";
  EXPECT_EQ(s.Allowed(101), 101);
  EXPECT_EQ(s.Allowed(250), 250);
}

TEST(UpdateScheduleTest, TheRatioScalesUpdatesPerIngestedStepAfterTheBurst) {
  const UpdateSchedule half(100, 0.5);
  EXPECT_EQ(half.Allowed(101), 100);
  EXPECT_EQ(half.Allowed(102), 101);
  EXPECT_EQ(half.Allowed(300), 200);
  const UpdateSchedule tenth(10, 0.1);
  EXPECT_EQ(tenth.Allowed(40), 13) << "0.1 x 30 must not floor to 2";
  const UpdateSchedule four(10, 4);
  EXPECT_EQ(four.Allowed(15), 30);
}

TEST(UpdateScheduleTest, ActorsActRandomlyUntilTheBurstIsDone) {
  const UpdateSchedule s(100, 1.0);
  EXPECT_TRUE(s.ActRandomly(0));
  EXPECT_TRUE(s.ActRandomly(99));
  EXPECT_FALSE(s.ActRandomly(100));
}

TEST(UpdateScheduleTest, OwedUpdatesAreAllowedMinusDoneAndNeverNegative) {
  const UpdateSchedule s(100, 1.0);
  EXPECT_EQ(s.Owed(99, 0), 0);
  EXPECT_EQ(s.Owed(100, 0), 100) << "the whole burst is owed once the seed steps are in";
  EXPECT_EQ(s.Owed(150, 120), 30);
  EXPECT_EQ(s.Owed(150, 200), 0);
}

TEST(UpdateScheduleTest, RejectsAnEmptySeedPhaseOrANonPositiveRatio) {
  EXPECT_THROW(UpdateSchedule(0, 1.0), std::invalid_argument);
  EXPECT_THROW(UpdateSchedule(10, 0.0), std::invalid_argument);
}

TEST(SeedStepsTest, FollowsTheReferenceUnlessConfigured) {
  EXPECT_EQ(SeedSteps(0, 1000), 5000);  // docs/tdmpc2.md §5: 5000 for T = 1000
  EXPECT_EQ(SeedSteps(0, 100), 1000);   // max(1000, 5 x 100)
  EXPECT_EQ(SeedSteps(64, 1000), 64);
}

}  // namespace
}  // namespace flam::learner
