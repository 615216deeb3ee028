// Small scripted motions of an H1 whose base is held by a support (EnvOptions::support): arm
// swings, knee bends with the feet flat, weight shifts and waist turns, with amplitudes,
// frequencies and phases drawn per episode, plus a little smooth noise on every joint. The support
// follows the motion so that the feet stay on the floor where they started: the robot moves as a
// stable one does, and cannot fall. These are the "stable" reference rollouts of the stabilizing
// reward (docs/reward.md, "Reference rollouts"); flam-env --policy scripted --support runs them.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "actors/sim/env.h"

namespace flam::sim {

class ScriptedMotion {
 public:
  // Draws the episode's motion from `seed`. Throws EnvError when the env has no support or its
  // robot lacks an H1 body joint or the foot sites.
  ScriptedMotion(const Env& env, uint64_t seed);

  // The action of env step `step` (joint targets mapped onto [-1, 1] through the actuators' control
  // ranges; action_dim values), and the support pose that keeps the feet on the floor.
  void Act(int step, std::span<float> action, std::array<double, 3>& support_pos,
           std::array<double, 4>& support_quat);

 private:
  struct Wave {
    double amplitude = 0, hz = 0, phase = 0;
    double At(double t) const;
  };
  const Env& env_;
  DataPtr scratch_;               // forward kinematics of the targets
  std::vector<int> joint_;        // per pose joint (idl/robot_pose.h order), -1 if absent
  std::vector<int> actuator_of_;  // per pose joint, the actuator driving it, -1 if none
  int left_foot_ = -1, right_foot_ = -1;
  double foot_height_ = 0;           // foot sites' height at the keyframe (feet on the floor)
  std::array<double, 2> feet_xy_{};  // where the feet's midpoint stays (as at the keyframe)
  // The motion: offsets from the keyframe posture.
  double knee_base_ = 0;
  Wave knee_, arm_, elbow_, shift_, torso_;
  double shoulder_roll_ = 0, elbow_base_ = 0;
  std::vector<Wave> noise_;  // per pose joint
};

}  // namespace flam::sim
