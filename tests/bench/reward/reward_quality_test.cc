#include "bench/reward/reward_quality.h"

#include <gtest/gtest.h>

#include <iostream>

#include "actors/sim/registry.h"
#include "reward_service/mapping/robot_to_human.h"
#include "reward_service/service/reward_config.h"

namespace flam::bench {
namespace {

// The reward on the robot itself, with the committed default prior at the service's sampling and
// the default distance (docs/reward.md, "Measuring the reward"). No ../shared: the rollouts are
// simulated here; flam-bench-reward --quality runs the same measurement at full size.
TEST(RewardQuality, TheDefaultRewardPaysAStableH1AndNotAFallenOne) {
  reward_service::SetTorchThreads(1);
  reward_service::PriorOptions prior_options;
  prior_options.sample_steps = reward_service::kServiceSampleSteps;
  auto prior = reward_service::MotionPrior::Load(prior_options);
  QualityOptions options;
  options.supported_episodes = 4;
  const reward_service::RewardConfig config;  // the default distance
  const nlohmann::json q = MeasureRewardQuality(*prior, config, options);
  std::cout << config.distance << ": " << q.dump() << "\n";
  EXPECT_EQ(CheckRewardQuality(q), "");
  EXPECT_GE(q["fallen"]["frames"].get<int>(), 100);  // the falls reach the fallen bins
  EXPECT_GE(q["supported"]["frames"].get<int>(), 1000);
}

TEST(RewardQuality, TheOtherDistanceIsMeasuredBesideIt) {
  reward_service::SetTorchThreads(1);
  reward_service::PriorOptions prior_options;
  prior_options.sample_steps = reward_service::kServiceSampleSteps;
  auto prior = reward_service::MotionPrior::Load(prior_options);
  reward_service::RewardConfig config;
  config.distance = config.distance == "world_pose" ? "joint_angles" : "world_pose";
  QualityOptions options;
  options.supported_episodes = 2;
  const nlohmann::json q = MeasureRewardQuality(*prior, config, options);
  std::cout << config.distance << ": " << q.dump() << "\n";
  // Reported, not held to the thresholds; the measurement itself must be complete.
  for (const char* k : {"keyframe", "postures", "supported", "fallen"}) {
    EXPECT_GT(q[k]["frames"].get<int>(), 0) << k;
  }
}

TEST(RewardQuality, TheMappingsJointRangesAreTheSimulatedH1s) {
  // F_M's table (reward_service/mapping) against the MJCF the actors load.
  const auto env = sim::MakeEnv("h1hand-stand-v0");
  const mjModel& m = env->model();
  for (const auto& joint : reward_service::kRobotJoints) {
    const int j = mj_name2id(&m, mjOBJ_JOINT, std::string(joint.name).c_str());
    ASSERT_GE(j, 0) << joint.name;
    EXPECT_NEAR(joint.lo, m.jnt_range[2 * j], 1e-9) << joint.name;
    EXPECT_NEAR(joint.hi, m.jnt_range[2 * j + 1], 1e-9) << joint.name;
  }
}

}  // namespace
}  // namespace flam::bench
