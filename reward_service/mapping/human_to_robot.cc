#include "reward_service/mapping/human_to_robot.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <tuple>
#include <utility>

namespace flam::reward_service {

namespace {

constexpr double kPi = std::numbers::pi;

// Body-angle slots (= robot pose joints 0..18).
enum Slot : int {
  kLHipYaw = 0,
  kLHipRoll,
  kLHipPitch,
  kLKnee,
  kLAnkle,
  kRHipYaw,
  kRHipRoll,
  kRHipPitch,
  kRKnee,
  kRAnkle,
  kTorso,
  kLShPitch,
  kLShRoll,
  kLShYaw,
  kLElbow,
  kRShPitch,
  kRShRoll,
  kRShYaw,
  kRElbow,
};

}  // namespace

const std::array<int, kNumBodyAngles> kBodyAngleJoint = {
    kLeftHip,       kLeftHip,       kLeftHip,       kLeftKnee,     kLeftAnkle,
    kRightHip,      kRightHip,      kRightHip,      kRightKnee,    kRightAnkle,
    kSpine1,        kLeftShoulder,  kLeftShoulder,  kLeftShoulder, kLeftElbow,
    kRightShoulder, kRightShoulder, kRightShoulder, kRightElbow};

namespace {

constexpr std::array<std::pair<int, int>, 9> kSidePairs = {
    {{0, 5}, {1, 6}, {2, 7}, {3, 8}, {4, 9}, {11, 15}, {12, 16}, {13, 17}, {14, 18}}};

void SwapSides(BodyAngles& a) {
  for (auto [l, r] : kSidePairs) std::swap(a[static_cast<size_t>(l)], a[static_cast<size_t>(r)]);
}

// The angle about `axis` (0 x, 1 y, 2 z) nearest to the rotation m (its projection on the hinge).
double HingeAngle(const Mat3& m, int axis) {
  switch (axis) {
    case 0:
      return std::atan2(m(2, 1) - m(1, 2), m(1, 1) + m(2, 2));
    case 1:
      return std::atan2(m(0, 2) - m(2, 0), m(0, 0) + m(2, 2));
    default:
      return std::atan2(m(1, 0) - m(0, 1), m(0, 0) + m(1, 1));
  }
}

// Moves `a` by multiples of 2 pi: next to `hint` when given, else into [lo, hi] where possible.
double Wrap(double a, int slot, const BodyAngles* hint) {
  if (hint) {
    const double h = (*hint)[static_cast<size_t>(slot)];
    return h + std::remainder(a - h, 2 * kPi);
  }
  const double lo = kRobotJoints[slot].lo, hi = kRobotJoints[slot].hi;
  for (double k : {0.0, 2 * kPi, -2 * kPi}) {
    if (a + k >= lo && a + k <= hi) return a + k;
  }
  return a;
}

double Cost(double a, int slot, const BodyAngles* hint) {
  if (hint) {
    const double d = a - (*hint)[static_cast<size_t>(slot)];
    return d * d;
  }
  const double lo = kRobotJoints[slot].lo, hi = kRobotJoints[slot].hi;
  const double over = a < lo ? lo - a : (a > hi ? a - hi : 0.0);
  return over * over;
}

// The two Euler solutions (first, middle, last) of a three-hinge chain, given the principal one;
// writes the cheaper into slots s0..s2 (in chain order).
void PickEuler(double a0, double a1, double a2, std::array<int, 3> slots, double middle_offset,
               const BodyAngles* hint, BodyAngles& out) {
  const std::array<std::array<double, 3>, 2> candidates = {
      {{a0, a1 + middle_offset, a2}, {a0 + kPi, kPi - a1 + middle_offset, a2 + kPi}}};
  double best_cost = 0;
  std::array<double, 3> best{};
  for (size_t c = 0; c < candidates.size(); ++c) {
    std::array<double, 3> v{};
    double cost = 0;
    for (int k = 0; k < 3; ++k) {
      v[k] = Wrap(candidates[c][k], slots[k], hint);
      cost += Cost(v[k], slots[k], hint);
    }
    if (c == 0 || cost < best_cost - 1e-12) {
      best_cost = cost;
      best = v;
    }
  }
  for (int k = 0; k < 3; ++k) out[static_cast<size_t>(slots[k])] = static_cast<float>(best[k]);
}

void Hinge(const Mat3& rel, int axis, int slot, const BodyAngles* hint, BodyAngles& out) {
  out[static_cast<size_t>(slot)] = static_cast<float>(Wrap(HingeAngle(rel, axis), slot, hint));
}

}  // namespace

void RobotAnglesFromHuman(const std::array<Mat3, kNumJoints>& g, BodyAngles& out,
                          const BodyAngles* hint_in, bool official_quirks) {
  BodyAngles hint_swapped{};
  const BodyAngles* hint = hint_in;
  if (hint_in && official_quirks) {
    hint_swapped = *hint_in;
    SwapSides(hint_swapped);
    hint = &hint_swapped;
  }
  const auto& aligned = AlignedRestGlobal();
  auto link = [&](int j) -> Mat3 { return g[j] * aligned[j].transpose(); };
  const Mat3 base = g[kPelvis];
  const Mat3 torso = link(kSpine1);
  // Hips: B^T W_hip = Rz(yaw) Rx(roll) Ry(pitch).
  for (auto [hip, knee, ankle, s0] :
       {std::array<int, 4>{kLeftHip, kLeftKnee, kLeftAnkle, kLHipYaw},
        std::array<int, 4>{kRightHip, kRightKnee, kRightAnkle, kRHipYaw}}) {
    const Mat3 w_hip = link(hip), w_knee = link(knee);
    const Mat3 m = base.transpose() * w_hip;
    const double roll = std::asin(std::clamp(m(2, 1), -1.0, 1.0));
    PickEuler(std::atan2(-m(0, 1), m(1, 1)), roll, std::atan2(-m(2, 0), m(2, 2)),
              {s0, s0 + 1, s0 + 2}, 0.0, hint, out);
    Hinge(w_hip.transpose() * w_knee, 1, s0 + 3, hint, out);
    Hinge(w_knee.transpose() * link(ankle), 1, s0 + 4, hint, out);
  }
  Hinge(base.transpose() * torso, 2, kTorso, hint, out);
  // Shoulders: W_torso^T W_shoulder = A(pitch) Rx(roll) Rz(yaw), the pitch axis tilted by t about
  // x (left +t, right -t): Rx(-+t) M = Ry(pitch) Rx(roll -+ t) Rz(yaw).
  const double tilt =
      std::atan2(kRobotJoints[kLShPitch].axis.z(), kRobotJoints[kLShPitch].axis.y());
  for (auto [sh, elbow, s0, sign] :
       {std::tuple<int, int, int, double>{kLeftShoulder, kLeftElbow, kLShPitch, 1.0},
        std::tuple<int, int, int, double>{kRightShoulder, kRightElbow, kRShPitch, -1.0}}) {
    const Mat3 w_sh = link(sh);
    const Mat3 m = RotX(-sign * tilt) * torso.transpose() * w_sh;
    const double roll = std::asin(std::clamp(-m(1, 2), -1.0, 1.0));
    PickEuler(std::atan2(m(0, 2), m(2, 2)), roll, std::atan2(m(1, 0), m(1, 1)),
              {s0, s0 + 1, s0 + 2}, sign * tilt, hint, out);
    Hinge(w_sh.transpose() * link(elbow), 1, s0 + 3, hint, out);
  }
  if (official_quirks) SwapSides(out);
}

}  // namespace flam::reward_service
