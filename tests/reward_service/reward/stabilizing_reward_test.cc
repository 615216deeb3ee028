#include "reward_service/reward/stabilizing_reward.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "reward_service/mapping/robot_to_human.h"

namespace flam::reward_service {
namespace {

JointPoses RestPoses() {
  JointPoses p;
  for (int j = 0; j < kNumJoints; ++j) {
    p.rotation[j] = Mat3::Identity();
    p.position[j] = {0, 0, 1};
  }
  return p;
}

TEST(StabilizingReward, DefaultsAreThePapersTableI) {
  const RewardConfig c;
  // paper Table I and §IV-A
  EXPECT_EQ(c.joint_reward, 0.1);
  EXPECT_EQ(c.joint_threshold, 0.1);
  EXPECT_EQ(c.similarity_threshold, 1.5);
}

TEST(StabilizingReward, JointDistanceAddsSixDRotationAndScaledPosition) {
  const RewardConfig c;
  JointPoses a = RestPoses(), b = RestPoses();
  b.rotation[3] = RotZ(std::numbers::pi / 2);  // both 6-D columns move by sqrt(2)
  EXPECT_NEAR(JointDistanceSq(c, a, b, 3), 4.0, 1e-12);
  b.position[5] = {0.25, 0, 1};  // 0.25 m in units of 0.5 m
  EXPECT_NEAR(JointDistanceSq(c, a, b, 5), 0.25, 1e-12);
  EXPECT_EQ(JointDistanceSq(c, a, b, 0), 0);
}

TEST(StabilizingReward, GammaRewardsAJointAtOrBelowTheThreshold) {
  const RewardConfig c;
  EXPECT_EQ(Gamma(c, 0.0), 0.1);
  EXPECT_EQ(Gamma(c, 0.1), 0.1);  // Eq. 4: <= t_j
  EXPECT_EQ(Gamma(c, 0.1000001), 0.0);
}

TEST(StabilizingReward, RsIsFsFromTheSimilarityThresholdAndZeroBelow) {
  const RewardConfig c;
  EXPECT_EQ(StabilizingReward(c, 1.5), 1.5);  // Eq. 5: >= t_s
  EXPECT_EQ(StabilizingReward(c, 2.2), 2.2);
  EXPECT_EQ(StabilizingReward(c, 1.4), 0.0);
}

TEST(StabilizingReward, WorldPoseNeedsTenOfItsTwelveJointsAndCountsEachOnce) {
  const RewardConfig c;
  ASSERT_EQ(ParseDistance(c), Distance::kWorldPose);
  JointPoses a = RestPoses(), b = RestPoses();
  // Joints outside the 12 (copies of spine1, wrists, toes) do not count.
  for (int j : {kSpine2, kSpine3, kNeck, kHead, kLeftCollar, kLeftWrist, kLeftFoot}) {
    b.position[j] = {1, 0, 1};
  }
  FrameScore s = ScoreFrame(c, Distance::kWorldPose, a, b);
  EXPECT_EQ(s.similar_joints, 12);
  EXPECT_FLOAT_EQ(s.f_s, 1.9f);  // 12 x 0.1 x 19/12: the same maximum as joint_angles
  b.position[kLeftKnee] = {1, 0, 1};
  b.position[kRightElbow] = {1, 0, 1};
  s = ScoreFrame(c, Distance::kWorldPose, a, b);
  EXPECT_EQ(s.similar_joints, 10);
  EXPECT_NEAR(s.r_s, 10 * 0.1 * 19 / 12.0, 1e-6);
  b.position[kPelvis] = {1, 0, 1};
  s = ScoreFrame(c, Distance::kWorldPose, a, b);
  EXPECT_EQ(s.similar_joints, 9);
  EXPECT_EQ(s.r_s, 0.0f);  // 1.425 < t_s
}

// Poses of a robot configuration as the prior's decoder returns them (world rotations).
JointPoses RobotPoses(const std::array<float, 19>& angles, double base_yaw = 0,
                      MappingOptions options = {}) {
  std::vector<float> q(msg::kRobotPoseDim, 0.0f);
  q[msg::kPoseBaseQuat] = static_cast<float>(std::cos(base_yaw / 2));
  q[msg::kPoseBaseQuat + 3] = static_cast<float>(std::sin(base_yaw / 2));
  q[msg::kPoseBasePos + 2] = 0.98f;
  for (size_t i = 0; i < angles.size(); ++i) q[msg::kPoseFirstJoint + i] = angles[i];
  const RobotToHuman mapping(Skeleton::Winter(1.78), options);
  BodyPose pose;
  BodyState state;
  mapping.Map(q, pose, state);
  JointPoses p;
  p.rotation = state.global;
  p.position = state.position;
  return p;
}

TEST(StabilizingReward, JointAnglesComparesTheNineteenHingesWithTheOfficialStrictTest) {
  RewardConfig c;
  c.distance = "joint_angles";
  ASSERT_EQ(ParseDistance(c), Distance::kJointAngles);
  std::array<float, 19> q{};
  q[3] = q[8] = 0.8f;  // knees
  const JointPoses a = RobotPoses(q);
  FrameScore s = ScoreFrame(c, Distance::kJointAngles, a, a);
  EXPECT_EQ(s.similar_joints, 19);
  EXPECT_FLOAT_EQ(s.r_s, 1.9f);
  // The root plays no part: a robot turned and lying down has the same angles.
  EXPECT_EQ(ScoreFrame(c, Distance::kJointAngles, a, RobotPoses(q, 2.0)).similar_joints, 19);
  // Four joints off by sqrt(0.1) rad or more fail (strict <), fifteen remain: R_S = 1.5.
  auto off = q;
  const float d = std::sqrt(0.1f) + 1e-4f;
  off[0] += d;
  off[10] += d;
  off[14] += d;
  off[18] -= d;
  s = ScoreFrame(c, Distance::kJointAngles, a, RobotPoses(off));
  EXPECT_EQ(s.similar_joints, 15);
  EXPECT_FLOAT_EQ(s.r_s, 1.5f);
  off[3] += 0.5f;
  EXPECT_EQ(ScoreFrame(c, Distance::kJointAngles, a, RobotPoses(off)).r_s, 0.0f);
}

TEST(StabilizingReward, OfficialQuirksScoreTheRightArmAgainstZero) {
  RewardConfig c;
  c.distance = "joint_angles";
  c.official_quirks = true;
  std::array<float, 19> q{};
  q[18] = 0.5f;  // right elbow bent by 0.5 rad: (0.5 - 0)^2 > 0.1
  // Mapped with the quirks, as the labeler does (mirror and root order).
  const JointPoses a = RobotPoses(q, 0, MappingOptions{true});
  EXPECT_EQ(ScoreFrame(c, Distance::kJointAngles, a, a).similar_joints, 18);
  c.official_quirks = false;
  EXPECT_EQ(ScoreFrame(c, Distance::kJointAngles, RobotPoses(q), RobotPoses(q)).similar_joints, 19);
  RewardConfig bad;
  bad.official_quirks = true;  // with world_pose
  EXPECT_THROW(ParseDistance(bad), common::ConfigError);
}

TEST(StabilizingReward, CombinedRewardFollowsEquationSeven) {
  // paper §IV-A: lambda 1 (0.5 for crawl and sit), q 750 (locomotion) / 350 (manipulation),
  // l_e 1000.
  TaskRewardParams p;
  ASSERT_TRUE(LookupTask("h1hand-walk-v0", p));
  EXPECT_EQ(p.max_episode_length, 1000);
  EXPECT_EQ(p.lambda, 1.0);
  EXPECT_EQ(p.q, 750);
  EXPECT_NEAR(CombinedReward(2.0, p, 1.7), 2.0 + 1.0 * 750 / 1000 * 1.7, 1e-12);
  EXPECT_EQ(CombinedReward(2.0, p, 0.0), 2.0);
  ASSERT_TRUE(LookupTask("h1hand-crawl-v0", p));
  EXPECT_EQ(p.lambda, 0.5);
  ASSERT_TRUE(LookupTask("h1-sit_hard-v0", p));
  EXPECT_EQ(p.lambda, 0.5);
  ASSERT_TRUE(LookupTask("h1hand-push-v0", p));
  EXPECT_EQ(p.q, 350);
  EXPECT_EQ(p.lambda, 1.0);
  EXPECT_NEAR(CombinedReward(-1.0, p, 2.0), -1.0 + 350.0 / 1000 * 2.0, 1e-12);
  EXPECT_FALSE(LookupTask("h1-juggle-v0", p));
  EXPECT_FALSE(LookupTask("dmc-cartpole-swingup-v0", p));  // no stabilizing reward
}

TEST(StabilizingReward, ConstantsComeFromConfig) {
  RewardConfig c;
  common::LoadConfigFromString(c, "similarity_threshold: 2.0\n");
  EXPECT_EQ(StabilizingReward(c, 1.9), 0.0);
  // Eq. 7's constants are the task catalogue's, not a config's.
  EXPECT_THROW(common::LoadConfigFromString(c, "lambda_reduced: 0.2\n"), common::ConfigError);
  EXPECT_THROW(common::LoadConfigFromString(c, "joint_treshold: 0.2\n"), common::ConfigError);
  EXPECT_THROW(common::LoadConfigFromString(c, "distance: angles\n"), common::ConfigError);
}

}  // namespace
}  // namespace flam::reward_service
