// The stabilizing reward (paper Eqs. 3-5) with its constants in config (paper Table I defaults),
// and Eq. 7 with each task's constants from the task catalogue. Two ways to compare a frame with
// its reconstruction (Eq. 4's "joint pose"), chosen by `distance` (docs/reward.md, "Distances"):
//
//  - world_pose (the default): the 12 joints of the human skeleton that move independently in the
//    robot's domain (pelvis, spine1, hips, knees, ankles, shoulders, elbows; the others copy
//    them, robot_to_human.h), each compared once by
//      d_i^2 = rotation_weight * ||R6(G_i) - R6(G^_i)||^2 + ||p_i - p^_i||^2 / position_unit^2
//    with R6 the 6-D form of the joint's world rotation and p_i its position (x, y relative to the
//    pelvis, z above the floor), both in the window's canonical frame, which keeps the root's
//    tilt: a tipped or fallen body differs from its upright reconstruction in every joint. Each
//    similar joint (d_i^2 <= t_j) scores r_j * 19/12, so that F_S spans [0, 1.9] as in
//    joint_angles and lambda, q and t_s mean the same (t_s = 1.5 needs 10 of 12 joints).
//  - joint_angles: the official FLAM code's comparison. The 19 H1 body hinges (legs 10, torso 1,
//    shoulders 6, elbows 2) of the mapped pose against those of the reconstruction
//    (human_to_robot.h), d_i^2 = (q_i - q^_i)^2 in rad^2, similar when strictly below t_j, each
//    scoring r_j (max 1.9). The root plays no part. official_quirks reproduces the official
//    code's defects (the mirror and root-order quirks of F_M, and reconstructed right-arm angles
//    that are always 0).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "common/config.h"
#include "common/flam_reward.h"
#include "reward_service/motion/representation.h"

namespace flam::reward_service {

// Eq. 4's comparison.
enum class Distance { kWorldPose, kJointAngles };
inline constexpr int kWorldPoseJoints = 12;

struct RewardConfig {
  std::string distance = "world_pose";  // world_pose | joint_angles (docs/reward.md)
  bool official_quirks = false;         // joint_angles only: reproduce the official code's bugs
  double joint_reward = 0.1;            // r_j, Eq. 4 (Table I)
  double joint_threshold = 0.1;         // t_j, Eq. 4 (Table I)
  double similarity_threshold = 1.5;    // t_s = N_bar * r_j, Eq. 5 (Table I)
  double rotation_weight = 1.0;         // world_pose: weight of the 6-D rotation term
  double position_unit_m = 0.5;         // world_pose: positions are measured in this many metres

  template <class V>
  void Visit(V& v) {
    v.Choice("distance", distance,
             "Eq. 4 comparison: world_pose (12 independent joints, world rotation and position) "
             "or joint_angles (the official code's 19 H1 hinge angles)",
             {"world_pose", "joint_angles"});
    v.Field("official_quirks", official_quirks,
            "joint_angles only: reproduce the official code's mapping mirror, root order and "
            "zero right arm");
    v.Field("joint_reward", joint_reward, "r_j of Eq. 4", common::Range<double>{0, 100});
    v.Field("joint_threshold", joint_threshold,
            "t_j of Eq. 4 (squared joint distance: unitless for world_pose, rad^2 for "
            "joint_angles)",
            common::Range<double>{0, 100});
    v.Field("similarity_threshold", similarity_threshold, "t_s of Eq. 5",
            common::Range<double>{0, 1000});
    v.Field("rotation_weight", rotation_weight, "world_pose: weight of the 6-D rotation difference",
            common::Range<double>{0, 100});
    v.Field("position_unit_m", position_unit_m,
            "world_pose: length unit of the position difference (m)",
            common::Range<double>{1e-3, 100});
  }
};

// Eq. 7 constants of one task.
struct TaskRewardParams {
  double lambda = 1;
  double q = 0;
  double max_episode_length = common::kEq7EpisodeLength;
};

// Eq. 7 constants of `task_id`, from the task catalogue (tasks/catalogue.h); false for an id that
// is not catalogued or a task without a stabilizing reward (cart-pole).
bool LookupTask(std::string_view task_id, TaskRewardParams& out);

// The distance a config names; throws common::ConfigError for official_quirks with world_pose.
Distance ParseDistance(const RewardConfig& c);

// world_pose: squared distance of joint j (see the top of this file).
double JointDistanceSq(const RewardConfig& c, const JointPoses& a, const JointPoses& b, int j);
// The 12 world_pose joints.
extern const std::array<int, kWorldPoseJoints> kWorldPoseJointList;

// Eq. 4 (t_j inclusive, as the paper; joint_angles uses the official code's strict test).
inline double Gamma(const RewardConfig& c, double distance_sq) {
  return distance_sq <= c.joint_threshold ? c.joint_reward : 0.0;
}
// Eq. 5.
inline double StabilizingReward(const RewardConfig& c, double f_s) {
  return f_s >= c.similarity_threshold ? f_s : 0.0;
}
// Eq. 7 with a task's constants (common/flam_reward.h).
inline double CombinedReward(double r_t, const TaskRewardParams& p, double r_s) {
  return common::FlamReward(r_t, r_s, p.lambda, p.q, p.max_episode_length);
}

// The joints FrameScore::similar_joints counts: 12 for world_pose, the 19 H1 hinges
// (mapping/human_to_robot.h kNumBodyAngles) for joint_angles.
int ComparedJoints(const RewardConfig& c);

struct FrameScore {
  int similar_joints = 0;  // joints with Gamma > 0 (of 12 for world_pose, of 19 for joint_angles)
  float f_s = 0;           // Eq. 3
  float r_s = 0;           // Eq. 5
};

// Per human joint, what Eq. 4 found: 1 similar, 0 not similar, -1 not compared (world_pose
// compares 12 joints; joint_angles marks a joint similar when every body angle read from it is).
using JointMarks = std::array<int8_t, kNumJoints>;

// Eqs. 3-5 for one frame: the mapped pose against its reconstruction, both decoded from the
// prior's representation (canonical frame). `marks`, when given, receives the per-joint result.
FrameScore ScoreFrame(const RewardConfig& c, Distance distance, const JointPoses& mapped,
                      const JointPoses& reconstructed, JointMarks* marks = nullptr);

}  // namespace flam::reward_service
