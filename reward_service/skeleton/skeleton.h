// The human body skeleton every part of the reward service shares: the 22 SMPL-X body joints
// (names, order, parents as in SMPL-X; docs/motion_prior.md §3) with licence-free rest offsets from
// Winter's proportions scaled by a body height (§4 there), and forward kinematics.
//
// Frame: z up, x forward (the way the body faces at rest), y to the body's left: the same axes as
// the H1 pelvis frame in MuJoCo, so robot and human share one world frame. Units: metres. The rest
// pose is the SMPL-X T-pose (arms out along +-y), standing on the floor z = 0; in the rest pose
// every global joint rotation is the identity.
#pragma once

#include <array>
#include <filesystem>
#include <string>
#include <string_view>

#include "reward_service/skeleton/rotation.h"

namespace flam::reward_service {

inline constexpr int kNumJoints = 22;

enum Joint : int {
  kPelvis = 0,
  kLeftHip,
  kRightHip,
  kSpine1,
  kLeftKnee,
  kRightKnee,
  kSpine2,
  kLeftAnkle,
  kRightAnkle,
  kSpine3,
  kLeftFoot,  // toe base (ball of the foot)
  kRightFoot,
  kNeck,
  kLeftCollar,
  kRightCollar,
  kHead,
  kLeftShoulder,
  kRightShoulder,
  kLeftElbow,
  kRightElbow,
  kLeftWrist,
  kRightWrist,
};

inline constexpr std::array<std::string_view, kNumJoints> kJointNames = {
    "pelvis",     "left_hip",    "right_hip",    "spine1",     "left_knee",     "right_knee",
    "spine2",     "left_ankle",  "right_ankle",  "spine3",     "left_foot",     "right_foot",
    "neck",       "left_collar", "right_collar", "head",       "left_shoulder", "right_shoulder",
    "left_elbow", "right_elbow", "left_wrist",   "right_wrist"};

// SMPL-X parents (docs/motion_prior.md §3).
inline constexpr std::array<int, kNumJoints> kParents = {-1, 0, 0, 0, 1,  2,  3,  4,  5,  6,  7,
                                                         8,  9, 9, 9, 12, 13, 14, 16, 17, 18, 19};

// The left/right counterpart of each joint (itself on the midline).
inline constexpr std::array<int, kNumJoints> kMirrorJoint = {
    0, 2, 1, 3, 5, 4, 6, 8, 7, 9, 11, 10, 12, 14, 13, 15, 17, 16, 19, 18, 21, 20};

// Index of a joint name, or -1.
int JointIndex(std::string_view name);

// Pose of the whole body at one instant.
struct BodyPose {
  Vec3 root;  // pelvis position, world frame (m)
  std::array<Mat3, kNumJoints> local =
      Identities<kNumJoints>();  // rotation of each joint relative to its parent's frame
};

// Result of forward kinematics.
struct BodyState {
  std::array<Mat3, kNumJoints> global =
      Identities<kNumJoints>();           // world rotation of each joint's frame
  std::array<Vec3, kNumJoints> position;  // world position of each joint (m)
};

class Skeleton {
 public:
  // Winter/Drillis-Contini proportions scaled by `height_m` (docs/motion_prior.md §4, table
  // converted to this file's axes). Throws std::invalid_argument unless 0.5 <= height_m <= 2.5.
  static Skeleton Winter(double height_m);

  // Rest joint positions from a text file with one line "name x y z" per SMPL-X body joint, in the
  // SMPL-X native frame (x left, y up, z forward, metres), e.g. J_regressor * v_template of a
  // licensed SMPL-X model. The skeleton is lifted so its lowest joint sits 0.013 * height above the
  // floor. Throws std::runtime_error naming the file and the problem.
  static Skeleton FromRestJointsFile(const std::filesystem::path& path);

  // Rest positions (world frame, T-pose) given directly, e.g. from a model file.
  static Skeleton FromRestPositions(const std::array<Vec3, kNumJoints>& rest, double height_m);

  double height() const { return height_; }
  const std::array<Vec3, kNumJoints>& rest_positions() const { return rest_; }
  // Offset of joint j from its parent in the rest pose (world axes; zero for the pelvis).
  const Vec3& offset(int j) const { return offset_[j]; }
  double BoneLength(int j) const { return offset_[j].norm(); }

  // Forward kinematics: global rotation G_j = G_parent * L_j, position
  // p_j = p_parent + G_parent * offset_j.
  void ForwardKinematics(const BodyPose& pose, BodyState& out) const;

  // Local rotations that reproduce the given global rotations.
  static void LocalFromGlobal(const std::array<Mat3, kNumJoints>& global,
                              std::array<Mat3, kNumJoints>& local);

 private:
  double height_ = 0;
  std::array<Vec3, kNumJoints> rest_{};
  std::array<Vec3, kNumJoints> offset_{};
};

}  // namespace flam::reward_service
