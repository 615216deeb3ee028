#include "reward_service/reward/segment_labeler.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>
#include <string>

#include "tests/reward_service/tiny_prior.h"

namespace flam::reward_service {
namespace {

// Kinematic H1 trajectories (rows of the robot pose layout at 50 Hz). The standing pose is
// upright with slightly bent knees (40% of the Humanoid-Bench keyframe's hip -0.4 / knee 0.8 /
// ankle -0.4, docs/humanoid_bench.md §8) and the arms hanging (elbow 1.57 rad turns the H1 forearm
// from forward to down).
std::vector<float> Upright(double z = 1.01) {
  std::vector<float> q(msg::kRobotPoseDim, 0.0f);
  q[msg::kPoseBasePos + 2] = static_cast<float>(z);
  q[msg::kPoseBaseQuat] = 1;
  for (const char* side : {"left", "right"}) {
    q[msg::PoseIndex(std::string(side) + "_hip_pitch")] = -0.16f;
    q[msg::PoseIndex(std::string(side) + "_knee")] = 0.32f;
    q[msg::PoseIndex(std::string(side) + "_ankle")] = -0.16f;
    q[msg::PoseIndex(std::string(side) + "_elbow")] = 1.57f;
  }
  return q;
}

std::vector<float> Standing(int rows) {
  std::vector<float> out;
  for (int r = 0; r < rows; ++r) {
    auto q = Upright();
    q[msg::kPoseBasePos] = 0.002f * std::sin(0.1 * r);  // a little sway
    out.insert(out.end(), q.begin(), q.end());
  }
  return out;
}

// Falls backwards over 1.2 s, then lies still: the base pitches to 90 deg and drops to 0.15 m.
std::vector<float> Falling(int rows) {
  std::vector<float> out;
  for (int r = 0; r < rows; ++r) {
    const double k = std::clamp((r - 20) / 60.0, 0.0, 1.0);
    auto q = Upright(1.01 - k * 0.86);
    const Quat tilt = QuatFromMat(RotY(-k * std::numbers::pi / 2));
    q[msg::kPoseBaseQuat] = static_cast<float>(tilt.w());
    q[msg::kPoseBaseQuat + 2] = static_cast<float>(tilt.y());
    q[msg::kPoseBasePos] = static_cast<float>(-0.5 * k);
    out.insert(out.end(), q.begin(), q.end());
  }
  return out;
}

SegmentRequest Request(const std::vector<float>& pose, const std::vector<float>& task_reward,
                       uint64_t seed) {
  SegmentRequest r;
  r.pose = pose;
  r.task_reward = task_reward;
  r.n_steps = static_cast<int>(task_reward.size());
  r.params = {1.0, 750, 1000};
  r.seed = seed;
  return r;
}

TEST(SegmentLabeler, EveryStepOfFullShortAndLongSegmentsGetsARewardByEquationSeven) {
  auto prior = MotionPrior::FromData(testing::TinyPrior());
  SegmentLabeler labeler(*prior, RewardConfig{});
  for (int n : {1, 10, 144, 145, 146, 300}) {
    const auto pose = Standing(n + 1);
    std::vector<float> rt(static_cast<size_t>(n));
    for (int t = 0; t < n; ++t) rt[t] = 0.01f * t;
    const std::vector<SegmentRequest> req = {Request(pose, rt, 5)};
    std::vector<SegmentLabels> out;
    labeler.Label(req, out);
    ASSERT_EQ(out[0].reward.size(), static_cast<size_t>(n));
    for (int t = 0; t < n; ++t) {
      EXPECT_FLOAT_EQ(out[0].reward[t], rt[t] + 0.75f * out[0].stab_reward[t]) << n << " " << t;
      EXPECT_EQ(out[0].stab_reward[t] > 0, out[0].f_s[t] >= 1.5f);
      EXPECT_LE(out[0].similar_joints[t], kNumJoints);
    }
  }
}

TEST(SegmentLabeler, TheSameSegmentTwiceGetsTheSameRewardsBitForBit) {
  auto prior = MotionPrior::FromData(testing::TinyPrior());
  SegmentLabeler labeler(*prior, RewardConfig{});
  const auto a_pose = Falling(146), b_pose = Standing(61);
  const std::vector<float> a_rt(145, 1.0f), b_rt(60, 0.5f);
  std::vector<SegmentLabels> first, second, alone;
  const std::vector<SegmentRequest> both = {Request(a_pose, a_rt, 77), Request(b_pose, b_rt, 78)};
  labeler.Label(both, first);
  labeler.Label(both, second);
  for (int i = 0; i < 2; ++i) {
    ASSERT_EQ(first[i].reward.size(), second[i].reward.size());
    EXPECT_EQ(std::memcmp(first[i].reward.data(), second[i].reward.data(),
                          first[i].reward.size() * sizeof(float)),
              0);
    EXPECT_EQ(first[i].similar_joints, second[i].similar_joints);
  }
  // And in another batch, alone.
  const std::vector<SegmentRequest> one = {Request(a_pose, a_rt, 77)};
  labeler.Label(one, alone);
  EXPECT_EQ(alone[0].similar_joints, first[0].similar_joints);
  EXPECT_EQ(alone[0].stab_reward, first[0].stab_reward);
}

TEST(SegmentLabeler, AStandingH1ScoresMoreThanAFallingOne) {
  // The trajectories are synthesised from kinematics (the pose held; the same pose tipping over
  // backwards), not simulated.
  SetTorchThreads(1);
  auto prior = MotionPrior::Load({});
  SegmentLabeler labeler(*prior, RewardConfig{});
  const auto standing = Standing(146), falling = Falling(146);
  const std::vector<float> rt(145, 0.0f);
  std::vector<SegmentLabels> out;
  const std::vector<SegmentRequest> req = {Request(standing, rt, 1), Request(falling, rt, 1)};
  labeler.Label(req, out);
  double stand = 0, fall = 0, fall_lying = 0;
  for (int t = 0; t < 145; ++t) {
    stand += out[0].stab_reward[t];
    fall += out[1].stab_reward[t];
    if (t >= 80) fall_lying += out[1].stab_reward[t];
  }
  std::cout << "sum R_S standing " << stand << ", falling " << fall << " (lying part " << fall_lying
            << ")\n";
  EXPECT_GT(stand, fall);
  EXPECT_GT(stand / 145, 2 * fall_lying / 65);
}

// The reward view shows what each reward was computed from: with views kept, the joints marked
// similar are exactly the ones counted, on both distances, and the rewards are those without views.
TEST(SegmentLabeler, KeptViewsMarkExactlyTheJointsThatWereCounted) {
  SetTorchThreads(1);
  auto prior = MotionPrior::Load({});
  const auto falling = Falling(146);
  const std::vector<float> rt(145, 0.0f);
  const std::vector<SegmentRequest> req = {Request(falling, rt, 3)};
  for (const char* distance : {"world_pose", "joint_angles"}) {
    RewardConfig config;
    config.distance = distance;
    SegmentLabeler plain(*prior, config), viewing(*prior, config);
    viewing.set_keep_views(true);
    std::vector<SegmentLabels> without, with;
    plain.Label(req, without);
    viewing.Label(req, with);
    EXPECT_TRUE(without[0].views.empty());
    ASSERT_EQ(with[0].views.size(), 145u);
    EXPECT_EQ(with[0].stab_reward, without[0].stab_reward);
    int similar_somewhere = 0, dissimilar_somewhere = 0;
    for (size_t t = 0; t < 145; ++t) {
      const JointMarks& marks = with[0].views[t].marks;
      const int marked = static_cast<int>(std::count(marks.begin(), marks.end(), 1));
      const int compared = static_cast<int>(
          std::count_if(marks.begin(), marks.end(), [](int8_t m) { return m >= 0; }));
      if (std::string(distance) == "world_pose") {
        EXPECT_EQ(marked, with[0].similar_joints[t]) << "step " << t;
        EXPECT_EQ(compared, kWorldPoseJoints);
      } else {
        // 19 angles read from 11 joints: a joint is similar when all of its angles are.
        EXPECT_EQ(compared, 11);
        EXPECT_LE(marked, with[0].similar_joints[t]);
      }
      similar_somewhere += marked > 0;
      dissimilar_somewhere += marked < compared;
      // The mapped pelvis is the origin of its frame's x, y and stands above the floor.
      EXPECT_NEAR(with[0].views[t].mapped[kPelvis].x(), 0, 1e-5);
      EXPECT_GT(with[0].views[t].mapped[kPelvis].z(), 0.05);
    }
    EXPECT_GT(similar_somewhere, 0) << distance;
    EXPECT_GT(dissimilar_somewhere, 0) << distance;
  }
}

}  // namespace
}  // namespace flam::reward_service
