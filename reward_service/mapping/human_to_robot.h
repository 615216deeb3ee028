// F_M^-1: the H1 hinge angles that reproduce a human pose's joint rotations, for the 19 body hinges
// the official FLAM code compares (legs 10, torso 1, shoulders 6, elbows 2: robot pose joints
// 0..18 of idl/robot_pose.h, in that order; wrists and fingers excluded). Exact inverse of
// RobotToHuman on what the robot can reach: a ball joint (hip yaw-roll-pitch, shoulder
// pitch-roll-yaw) is split into its hinge chain's Euler angles, a hinge (knee, ankle, elbow,
// waist) takes the angle about its axis nearest to the joint's rotation. docs/reward.md.
#pragma once

#include <array>
#include <span>

#include "reward_service/mapping/robot_to_human.h"

namespace flam::reward_service {

inline constexpr int kNumBodyAngles = 19;
using BodyAngles = std::array<float, kNumBodyAngles>;

// The human joint whose rotation each body-angle slot is read from (the hip for its three angles,
// the knee, the ankle, the spine for the torso, the shoulder for its three, the elbow).
extern const std::array<int, kNumBodyAngles> kBodyAngleJoint;

// Which of two equivalent Euler solutions a ball joint takes: the one nearest `hint` (the same
// layout as the output) when given, else the one inside (or nearest) the joint ranges.
// `global`: world rotations of the 22 human joints, any common frame. With `official_quirks` the
// left and right values are swapped back (the official mirror, robot_to_human.h).
void RobotAnglesFromHuman(const std::array<Mat3, kNumJoints>& global, BodyAngles& out,
                          const BodyAngles* hint = nullptr, bool official_quirks = false);

}  // namespace flam::reward_service
