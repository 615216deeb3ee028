#include "actors/sim/scripted_motion.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "actors/sim/rng.h"
#include "idl/robot_pose.h"

namespace flam::sim {

namespace {

constexpr double kPi = std::numbers::pi;

int PoseJoint(std::string_view name) {
  return msg::PoseIndex(name) - static_cast<int>(msg::kPoseFirstJoint);
}

}  // namespace

double ScriptedMotion::Wave::At(double t) const {
  return amplitude * std::sin(2 * kPi * hz * t + phase);
}

ScriptedMotion::ScriptedMotion(const Env& env, uint64_t seed)
    : env_(env), scratch_(MakeData(env.model())) {
  const mjModel& m = env.model();
  if (!env.has_support()) {
    throw EnvError(env.spec().id + ": scripted motions need a support (--support)");
  }
  const size_t n = msg::kRobotPoseJoints.size();
  joint_.assign(n, -1);
  actuator_of_.assign(n, -1);
  for (size_t k = 0; k < n; ++k) {
    const std::string name(msg::kRobotPoseJoints[k]);
    const int j = mj_name2id(&m, mjOBJ_JOINT, name.c_str());
    if (j < 0) {
      if (k < 19) throw EnvError(env.spec().id + ": the robot has no joint '" + name + "'");
      continue;  // wrist yaws: h1hand only
    }
    joint_[k] = j;
    for (int a = 0; a < m.nu; ++a) {
      if (m.actuator_trntype[a] == mjTRN_JOINT && m.actuator_trnid[2 * a] == j) actuator_of_[k] = a;
    }
  }
  left_foot_ = mj_name2id(&m, mjOBJ_SITE, "left_foot");
  right_foot_ = mj_name2id(&m, mjOBJ_SITE, "right_foot");
  if (left_foot_ < 0 || right_foot_ < 0) {
    throw EnvError(env.spec().id + ": the robot has no left_foot/right_foot sites");
  }
  mj_resetDataKeyframe(&m, scratch_.get(), 0);
  mj_kinematics(&m, scratch_.get());
  const double* lf = scratch_->site_xpos + 3 * left_foot_;
  const double* rf = scratch_->site_xpos + 3 * right_foot_;
  foot_height_ = std::min(lf[2], rf[2]);
  feet_xy_ = {(lf[0] + rf[0]) / 2, (lf[1] + rf[1]) / 2};

  Rng rng;
  rng.Seed(seed);
  auto wave = [&](double max_amplitude, double lo_hz, double hi_hz) {
    return Wave{rng.Uniform(0, max_amplitude), rng.Uniform(lo_hz, hi_hz), rng.Uniform(0, 2 * kPi)};
  };
  knee_base_ = rng.Uniform(0.2, 1.0);
  knee_ = wave(0.4, 0.1, 0.5);
  arm_ = wave(0.6, 0.3, 1.2);
  elbow_ = wave(0.5, 0.2, 0.8);
  elbow_base_ = rng.Uniform(-0.5, 1.4);
  shoulder_roll_ = rng.Uniform(0, 0.4);
  shift_ = wave(0.04, 0.1, 0.4);
  torso_ = wave(0.4, 0.1, 0.5);
  for (size_t k = 0; k < n; ++k) noise_.push_back(wave(0.05, 0.2, 1.0));
}

void ScriptedMotion::Act(int step, std::span<float> action, std::array<double, 3>& support_pos,
                         std::array<double, 4>& support_quat) {
  const mjModel& m = env_.model();
  const double t = step * env_.spec().control_dt;
  std::vector<double> q(msg::kRobotPoseJoints.size(), 0.0);
  // Knees bend together, the hips and ankles keep the pelvis upright and the feet flat.
  const double knee = std::max(0.0, knee_base_ + knee_.At(t));
  const double shift = shift_.At(t);
  const double roll = -std::asin(std::clamp(shift / 0.9, -0.5, 0.5));  // feet stay under the body
  for (const char* side : {"left_", "right_"}) {
    const std::string s(side);
    const double out = side[0] == 'l' ? 1 : -1;  // outwards for the shoulder roll
    const double swing = side[0] == 'l' ? arm_.At(t) : -arm_.At(t);
    q[PoseJoint(s + "knee")] = knee;
    q[PoseJoint(s + "hip_pitch")] = -knee / 2;
    q[PoseJoint(s + "ankle")] = -knee / 2;
    q[PoseJoint(s + "hip_roll")] = roll;
    q[PoseJoint(s + "shoulder_pitch")] = swing;
    q[PoseJoint(s + "shoulder_roll")] = out * shoulder_roll_;
    q[PoseJoint(s + "elbow")] = elbow_base_ + elbow_.At(t);
  }
  q[PoseJoint("torso")] = torso_.At(t);
  for (size_t k = 0; k < q.size(); ++k) q[k] += noise_[k].At(t);

  // Forward kinematics of the targets with the base upright at the origin: the support goes
  // where the lower foot site is at its keyframe height and the feet's midpoint where it started.
  mjData& d = *scratch_;
  std::fill(d.qpos, d.qpos + m.nq, 0.0);
  d.qpos[3] = 1;
  for (size_t k = 0; k < q.size(); ++k) {
    const int j = joint_[k];
    if (j < 0) continue;
    q[k] = std::clamp(q[k], m.jnt_range[2 * j], m.jnt_range[2 * j + 1]);
    d.qpos[m.jnt_qposadr[j]] = q[k];
  }
  mj_kinematics(&m, &d);
  const double* lf = d.site_xpos + 3 * left_foot_;
  const double* rf = d.site_xpos + 3 * right_foot_;
  support_pos = {feet_xy_[0] - (lf[0] + rf[0]) / 2, feet_xy_[1] - (lf[1] + rf[1]) / 2,
                 foot_height_ - std::min(lf[2], rf[2])};
  support_quat = {1, 0, 0, 0};
  std::fill(action.begin(), action.end(), 0.0f);
  for (size_t k = 0; k < q.size(); ++k) {
    const int a = actuator_of_[k];
    if (a < 0) continue;
    const double lo = m.actuator_ctrlrange[2 * a], hi = m.actuator_ctrlrange[2 * a + 1];
    action[static_cast<size_t>(a)] = static_cast<float>(2 * (q[k] - lo) / (hi - lo) - 1);
  }
}

}  // namespace flam::sim
