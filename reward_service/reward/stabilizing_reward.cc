#include "reward_service/reward/stabilizing_reward.h"

#include <algorithm>

#include "reward_service/mapping/human_to_robot.h"
#include "tasks/catalogue.h"

namespace flam::reward_service {

bool LookupTask(std::string_view task_id, TaskRewardParams& out) {
  const tasks::TaskEntry* e = tasks::TryFindTask(task_id);
  if (e == nullptr || e->def->q == 0) return false;
  out.lambda = e->def->lambda;
  out.q = e->def->q;
  return true;
}

int ComparedJoints(const RewardConfig& c) {
  return c.distance == "world_pose" ? kWorldPoseJoints : kNumBodyAngles;
}

Distance ParseDistance(const RewardConfig& c) {
  if (c.distance == "joint_angles") return Distance::kJointAngles;
  if (c.distance != "world_pose") {
    throw common::ConfigError("config key 'reward.distance': value '" + c.distance +
                              "' is not one of world_pose, joint_angles");
  }
  if (c.official_quirks) {
    throw common::ConfigError(
        "config key 'reward.official_quirks': true needs reward.distance joint_angles (the "
        "official code's comparison); it is world_pose");
  }
  return Distance::kWorldPose;
}

const std::array<int, kWorldPoseJoints> kWorldPoseJointList = {
    kPelvis,    kSpine1,     kLeftHip,      kRightHip,      kLeftKnee,  kLeftAnkle,
    kRightKnee, kRightAnkle, kLeftShoulder, kRightShoulder, kLeftElbow, kRightElbow};

double JointDistanceSq(const RewardConfig& c, const JointPoses& a, const JointPoses& b, int j) {
  double rot = 0;
  for (int col = 0; col < 2; ++col) {
    for (int r = 0; r < 3; ++r) {
      const double d = a.rotation[j](r, col) - b.rotation[j](r, col);
      rot += d * d;
    }
  }
  const Vec3 dp = a.position[j] - b.position[j];
  return c.rotation_weight * rot + dp.dot(dp) / (c.position_unit_m * c.position_unit_m);
}

FrameScore ScoreFrame(const RewardConfig& c, Distance distance, const JointPoses& mapped,
                      const JointPoses& reconstructed, JointMarks* marks) {
  FrameScore s;
  if (marks != nullptr) marks->fill(-1);
  double per_joint = c.joint_reward;
  if (distance == Distance::kWorldPose) {
    for (int j : kWorldPoseJointList) {
      const bool similar = Gamma(c, JointDistanceSq(c, mapped, reconstructed, j)) > 0;  // Eq. 4
      if (similar) ++s.similar_joints;
      if (marks != nullptr) (*marks)[static_cast<size_t>(j)] = similar ? 1 : 0;
    }
    per_joint *= static_cast<double>(kNumBodyAngles) / kWorldPoseJoints;
  } else {
    BodyAngles q, q_hat;
    RobotAnglesFromHuman(mapped.rotation, q, nullptr, c.official_quirks);
    RobotAnglesFromHuman(reconstructed.rotation, q_hat, &q, c.official_quirks);
    if (c.official_quirks) {
      // The official F_M^-1 writes the right arm into slots its selector never reads.
      for (int i = 15; i < kNumBodyAngles; ++i) q_hat[static_cast<size_t>(i)] = 0;
    }
    for (int i = 0; i < kNumBodyAngles; ++i) {
      const double d = q[static_cast<size_t>(i)] - q_hat[static_cast<size_t>(i)];
      const bool similar = d * d < c.joint_threshold;  // Eq. 4, the official strict test
      if (similar) ++s.similar_joints;
      if (marks != nullptr) {
        int8_t& m = (*marks)[static_cast<size_t>(kBodyAngleJoint[static_cast<size_t>(i)])];
        m = (m != 0 && similar) ? 1 : 0;  // -1 (first angle of the joint) or 1 stay 1 if similar
      }
    }
  }
  // Eq. 3 as count * r_j (every Gamma is r_j or 0): 15 * 0.1 is exactly 1.5 = t_s, where a running
  // sum of fifteen 0.1s could round below it.
  const double f_s = s.similar_joints * per_joint;
  s.f_s = static_cast<float>(f_s);
  s.r_s = static_cast<float>(StabilizingReward(c, f_s));  // Eq. 5
  return s;
}

}  // namespace flam::reward_service
