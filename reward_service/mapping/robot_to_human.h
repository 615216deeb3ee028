// F_M (paper Eq. 1): the robot pose (idl/robot_pose.h layout) as a pose of the human skeleton, and
// the projection of human motion onto what the robot can do (the prior's domain).
//
// The human rest pose is first aligned to the robot's zero pose (upper arms hanging, forearms
// pointing forward, everything else as the SMPL-X T-pose). Each mapped human joint then takes the
// world rotation of its robot link, relative to that link's zero-pose orientation:
// G_human = W_link * G_aligned. The robot's hinge chains (hip yaw-roll-pitch, shoulder
// pitch-roll-yaw) compose into the human ball joints in the robot's axis order because W_link is
// the product of the chain's hinge rotations. Human joints without a robot counterpart keep their
// aligned-rest rotation relative to their parent. The root position is the robot base position.
//
// The table of robot joints (kRobotJoints) and of human joints (kHumanFromRobot) is the whole
// mapping; its H1 facts come from humanoid_bench/assets/robots/h1_pos.xml and h1hand_pos.xml.
// docs/reward.md describes the mapping, the projection and the official code's quirks.
#pragma once

#include <array>
#include <span>
#include <string_view>

#include "idl/robot_pose.h"
#include "reward_service/skeleton/skeleton.h"

namespace flam::reward_service {

inline constexpr int kNumRobotJoints = static_cast<int>(msg::kRobotPoseJoints.size());  // 21

// One hinge of the H1: its parent link (-1: pelvis, else the index of the hinge that moves the
// parent link), its axis in the pelvis frame at the zero pose (all H1 link frames are parallel
// to the pelvis frame at the zero pose, except the shoulder-pitch links, whose 25 deg tilt about x
// is folded into the pitch axis here), and its range (rad, h1_pos.xml / h1hand_pos.xml).
struct RobotJoint {
  std::string_view name;
  int parent;
  Vec3 axis;
  double lo, hi;
};
extern const std::array<RobotJoint, kNumRobotJoints> kRobotJoints;

// For each human joint: the robot hinge whose link it follows (-1: the pelvis / free base;
// kUnmapped: no robot counterpart, kept at the aligned rest relative to its parent).
inline constexpr int kUnmapped = -2;
extern const std::array<int, kNumJoints> kHumanFromRobot;

// World rotations of the human rest pose aligned to the robot zero pose.
const std::array<Mat3, kNumJoints>& AlignedRestGlobal();

// Projects a human pose onto what F_M can produce, in world space (docs/reward.md, "Projection"):
//  - hips, knees, ankles, shoulders and elbows keep their world rotations;
//  - the torso frame (spine1 and every joint above it without a robot counterpart: spine2, spine3,
//    neck, head, collars) comes from the thorax: z along the hips' midpoint -> neck (the hip
//    joints' centres are placed alike in every rig, the pelvis joint is not), y along the
//    shoulder line;
//  - the pelvis shares the torso's up axis and keeps its own heading (the hip line), so pelvis and
//    torso differ by a yaw only, as the H1's waist;
//  - wrists follow the elbows and toes the ankles (the H1 has neither).
// The root position is kept. Every rig goes through this one rule: it reads joint positions only.
void ProjectToRobotJoints(const Skeleton& skeleton, BodyPose& pose);

// How F_M treats the pose. `official_quirks` reproduces the official FLAM code's mapping defects
// (docs/reward.md, "Official quirks"): the robot's left side drives the human's right side (the
// hinge values are swapped as they are, without the sign change a mirror needs), and the base
// rotation B enters as C B C^T with C the cyclic axis permutation x -> y -> z -> x (robot yaw
// becomes a human roll, pitch a yaw, roll a pitch).
struct MappingOptions {
  bool official_quirks = false;
};

// Swaps the left and right hinge values of a robot pose in place (the official mirror quirk).
void SwapRobotSides(std::span<float> robot_pose);

class RobotToHuman {
 public:
  explicit RobotToHuman(const Skeleton& skeleton, MappingOptions options = {})
      : skeleton_(skeleton), options_(options) {}
  // `robot_pose` has msg::kRobotPoseDim values. Writes the human pose and its forward kinematics.
  void Map(std::span<const float> robot_pose, BodyPose& pose, BodyState& state) const;

  const MappingOptions& options() const { return options_; }
  const Skeleton& skeleton() const { return skeleton_; }

 private:
  Skeleton skeleton_;
  MappingOptions options_;
};

}  // namespace flam::reward_service
