#include "reward_service/prior/stable_windows.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string_view>

namespace flam::reward_service {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180;

double Uniform(std::mt19937_64& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

float& Angle(RobotPose& q, std::string_view name) {
  return q[static_cast<size_t>(msg::PoseIndex(name))];
}

void SetYaw(RobotPose& q, double yaw) {
  q[msg::kPoseBaseQuat] = static_cast<float>(std::cos(yaw / 2));
  q[msg::kPoseBaseQuat + 1] = 0;
  q[msg::kPoseBaseQuat + 2] = 0;
  q[msg::kPoseBaseQuat + 3] = static_cast<float>(std::sin(yaw / 2));
}

double Clamp(int pose_joint, double v) {
  const auto& j = kRobotJoints[pose_joint];
  return std::clamp(v, j.lo, j.hi);
}

// Both feet flat: with the pelvis upright, the sole pitch is hip pitch + knee + ankle.
void FlattenFeet(RobotPose& q) {
  for (const char* side : {"left_", "right_"}) {
    const std::string s(side);
    Angle(q, s + "ankle") =
        static_cast<float>(Clamp(4, -(Angle(q, s + "hip_pitch") + Angle(q, s + "knee"))));
  }
}

// Lowest point of the mapped feet above its standing height, and the feet's midpoint (xy).
struct Feet {
  double lowest;
  Vec3 middle;
};
Feet MeasureFeet(const RobotToHuman& mapping, const RobotPose& q) {
  BodyPose pose;
  BodyState s;
  mapping.Map(q, pose, s);
  const auto& rest = mapping.skeleton().rest_positions();
  double lowest = 1e9;
  for (int j : {kLeftAnkle, kRightAnkle, kLeftFoot, kRightFoot}) {
    lowest = std::min(lowest, s.position[j].z() - rest[j].z());
  }
  return {lowest, (s.position[kLeftAnkle] + s.position[kRightAnkle]) * 0.5};
}

}  // namespace

RobotPose H1Keyframe() {
  RobotPose q{};
  q[msg::kPoseBasePos + 2] = 0.98f;
  q[msg::kPoseBaseQuat] = 1;
  for (const char* side : {"left_", "right_"}) {
    const std::string s(side);
    Angle(q, s + "hip_pitch") = -0.4f;
    Angle(q, s + "knee") = 0.8f;
    Angle(q, s + "ankle") = -0.4f;
  }
  return q;
}

namespace {
// Arms, hip roll and yaw, and torso of a random posture (RandomUprightPosture's ranges).
void RandomUpperBody(std::mt19937_64& rng, RobotPose& q) {
  for (int side = 0; side < 2; ++side) {
    const std::string s = side == 0 ? "left_" : "right_";
    const double sign = side == 0 ? 1 : -1;  // outwards for roll
    Angle(q, s + "hip_roll") = static_cast<float>(sign * Uniform(rng, -0.12, 0.12));
    Angle(q, s + "hip_yaw") = static_cast<float>(Uniform(rng, -0.25, 0.25));
    Angle(q, s + "shoulder_pitch") = static_cast<float>(Uniform(rng, -1.8, 0.6));
    Angle(q, s + "shoulder_roll") = static_cast<float>(sign * Uniform(rng, -0.2, 1.3));
    Angle(q, s + "shoulder_yaw") = static_cast<float>(Uniform(rng, -0.9, 0.9));
    Angle(q, s + "elbow") = static_cast<float>(Uniform(rng, -1.2, 1.45));
  }
  Angle(q, "torso") = static_cast<float>(Uniform(rng, -0.7, 0.7));
}
}  // namespace

RobotPose RandomSittingPosture(std::mt19937_64& rng) {
  RobotPose q{};
  SetYaw(q, Uniform(rng, -kPi, kPi));
  RandomUpperBody(rng, q);
  for (const char* side : {"left_", "right_"}) {
    const std::string s(side);
    const double k = Uniform(rng, 1.2, 1.75);
    Angle(q, s + "knee") = static_cast<float>(k);
    Angle(q, s + "hip_pitch") = static_cast<float>(-Uniform(rng, 1.2, 1.75));
    Angle(q, s + "hip_roll") *= 0.5f;
  }
  FlattenFeet(q);
  return q;
}

RobotPose RandomUprightPosture(std::mt19937_64& rng) {
  RobotPose q{};
  SetYaw(q, Uniform(rng, -kPi, kPi));
  const bool same_knees = Uniform(rng, 0, 1) < 0.5;
  const double knee = Uniform(rng, 0, 1.3);
  for (int side = 0; side < 2; ++side) {
    const std::string s = side == 0 ? "left_" : "right_";
    for (int attempt = 0; attempt < 100; ++attempt) {
      const double k =
          same_knees ? std::clamp(knee + Uniform(rng, -0.1, 0.1), 0.0, 1.3) : Uniform(rng, 0, 1.3);
      const double h = -k / 2 + Uniform(rng, -0.25, 0.25);
      const double a = -(h + k);
      if (a < kRobotJoints[4].lo || a > kRobotJoints[4].hi) continue;
      Angle(q, s + "knee") = static_cast<float>(k);
      Angle(q, s + "hip_pitch") = static_cast<float>(h);
      break;
    }
  }
  RandomUpperBody(rng, q);
  FlattenFeet(q);
  return q;
}

void PutFeetOnFloor(const RobotToHuman& mapping, RobotPose& q) {
  q[msg::kPoseBasePos + 2] = 0;
  q[msg::kPoseBasePos + 2] = static_cast<float>(-MeasureFeet(mapping, q).lowest);
}

void SampleH1Window(const RobotToHuman& mapping, int frames, double p_sit, std::mt19937_64& rng,
                    std::vector<BodyPose>& out) {
  const RobotPose a =
      Uniform(rng, 0, 1) < p_sit ? RandomSittingPosture(rng) : RandomUprightPosture(rng);
  RobotPose b = Uniform(rng, 0, 1) < p_sit ? RandomSittingPosture(rng) : RandomUprightPosture(rng);
  for (size_t k = 0; k < 4; ++k) b[msg::kPoseBaseQuat + k] = a[msg::kPoseBaseQuat + k];
  const double kind = Uniform(rng, 0, 1);
  const int t0 = std::uniform_int_distribution<int>(0, frames / 2)(rng);
  const int t1 = std::uniform_int_distribution<int>(std::min(frames - 1, t0 + 20), frames - 1)(rng);
  // Swings: each joint group moves with its own phase at one frequency.
  const double hz = Uniform(rng, 0.2, 1.2);
  const double arm_amp = Uniform(rng, 0, 0.4), knee_amp = Uniform(rng, 0, 0.3),
               torso_amp = Uniform(rng, 0, 0.3);
  const double phase[3] = {Uniform(rng, 0, 2 * kPi), Uniform(rng, 0, 2 * kPi),
                           Uniform(rng, 0, 2 * kPi)};
  out.resize(static_cast<size_t>(frames));
  Vec3 feet0;
  BodyState state;
  for (int f = 0; f < frames; ++f) {
    RobotPose q = a;
    if (kind >= 0.4 && kind < 0.8) {
      const double x = std::clamp(static_cast<double>(f - t0) / std::max(1, t1 - t0), 0.0, 1.0);
      const double s = x * x * (3 - 2 * x);  // smoothstep
      for (size_t i = msg::kPoseFirstJoint; i < msg::kRobotPoseDim; ++i) {
        q[i] = static_cast<float>(a[i] + (b[i] - a[i]) * s);
      }
    } else if (kind >= 0.8) {
      const double w = 2 * kPi * hz * f / kControlRateHz;
      for (const char* side : {"left_", "right_"}) {
        const std::string s(side);
        const double sign = side[0] == 'l' ? 1 : -1;
        Angle(q, s + "shoulder_pitch") = static_cast<float>(
            Clamp(11, Angle(q, s + "shoulder_pitch") + sign * arm_amp * std::sin(w + phase[0])));
        const double dk = knee_amp * (0.5 - 0.5 * std::cos(w + phase[1]));
        Angle(q, s + "knee") = static_cast<float>(Clamp(3, Angle(q, s + "knee") + dk));
        Angle(q, s + "hip_pitch") = static_cast<float>(Angle(q, s + "hip_pitch") - dk / 2);
      }
      Angle(q, "torso") =
          static_cast<float>(Clamp(10, Angle(q, "torso") + torso_amp * std::sin(w + phase[2])));
      FlattenFeet(q);
    }
    // Feet on the floor, and where they were in the first frame (no sliding).
    const Feet feet = MeasureFeet(mapping, q);
    if (f == 0) feet0 = feet.middle;
    q[msg::kPoseBasePos] += static_cast<float>(feet0.x() - feet.middle.x());
    q[msg::kPoseBasePos + 1] += static_cast<float>(feet0.y() - feet.middle.y());
    q[msg::kPoseBasePos + 2] -= static_cast<float>(feet.lowest);
    mapping.Map(q, out[static_cast<size_t>(f)], state);
  }
}

void FreezeFrom(std::vector<BodyPose>& w, int from, int valid) {
  from = std::clamp(from, 0, std::max(0, valid - 1));
  for (size_t f = static_cast<size_t>(from) + 1; f < w.size(); ++f)
    w[f] = w[static_cast<size_t>(from)];
}

void BendElbows(std::vector<BodyPose>& w, int valid, std::mt19937_64& rng) {
  // Flexion turns the forearm towards the shoulder frame's +x: about -z on the left arm (which
  // points along +y at rest), about +z on the right (robot_to_human.h, AlignedRestGlobal).
  for (auto [elbow, axis_sign] : {std::pair{kLeftElbow, -1.0}, std::pair{kRightElbow, 1.0}}) {
    const double target = Uniform(rng, 50, 110) * kDeg;
    for (int f = 0; f < valid; ++f) {
      Mat3& l = w[static_cast<size_t>(f)].local[elbow];
      const double flexion = axis_sign * std::atan2(l(1, 0) - l(0, 1), l(0, 0) + l(1, 1));
      l = RotZ(axis_sign * (target - flexion)) * l;
    }
  }
}

}  // namespace flam::reward_service
