#include "reward_service/prior/corruption.h"

#include <cmath>
#include <numbers>

namespace flam::reward_service {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// Joints the robot drives (the ones F_M fills from robot links), without the root.
constexpr int kDriven[] = {kLeftHip,       kRightHip,  kSpine1,     kLeftKnee,
                           kRightKnee,     kLeftAnkle, kRightAnkle, kLeftShoulder,
                           kRightShoulder, kLeftElbow, kRightElbow};

double Uniform(std::mt19937_64& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

// Rotation vector with isotropic Gaussian components of std `sigma` rad.
Mat3 RandomSmallRotation(std::mt19937_64& rng, double sigma) {
  std::normal_distribution<double> n(0, sigma);
  const Vec3 v{n(rng), n(rng), n(rng)};
  return AxisAngle(v, v.norm());
}

void JointNoise(std::vector<BodyPose>& w, int valid, double sigma, bool per_frame, double p_joint,
                std::mt19937_64& rng) {
  for (int j : kDriven) {
    if (Uniform(rng, 0, 1) > p_joint) continue;
    const Mat3 fixed = RandomSmallRotation(rng, sigma);
    for (int f = 0; f < valid; ++f) {
      w[f].local[j] = w[f].local[j] * (per_frame ? RandomSmallRotation(rng, sigma) : fixed);
    }
  }
}

// A constant height offset and per-frame jitter of the root, up to `max_m`.
void RootNoise(std::vector<BodyPose>& w, int valid, double max_m, std::mt19937_64& rng) {
  const double dz = Uniform(rng, -max_m, max_m);
  std::normal_distribution<double> n(0, max_m / 3);
  for (int f = 0; f < valid; ++f) w[f].root += Vec3{n(rng), n(rng), dz + n(rng)};
}

// A joint turned where no human joint turns, held over the window or eased in: a thigh twisted
// about its own axis, a knee or an elbow bent sideways, or a knee bent backwards.
void Impossible(std::vector<BodyPose>& w, int valid, double lo_deg, double hi_deg,
                std::mt19937_64& rng) {
  const double a = Uniform(rng, lo_deg, hi_deg) * kDeg * (Uniform(rng, 0, 1) < 0.5 ? -1 : 1);
  const bool left = Uniform(rng, 0, 1) < 0.5;
  const int kind = std::uniform_int_distribution<int>(0, 3)(rng);
  const int start =
      Uniform(rng, 0, 1) < 0.5 ? 0 : std::uniform_int_distribution<int>(0, valid - 1)(rng);
  for (int f = start; f < valid; ++f) {
    const double k = std::min(1.0, static_cast<double>(f - start + 1) / 25);
    switch (kind) {
      case 0:  // the thigh bone runs along -z of the hip frame
        w[f].local[left ? kLeftHip : kRightHip] =
            w[f].local[left ? kLeftHip : kRightHip] * RotZ(k * a);
        break;
      case 1:  // knee flexion is about y: sideways is about x
        w[f].local[left ? kLeftKnee : kRightKnee] =
            w[f].local[left ? kLeftKnee : kRightKnee] * RotX(k * a);
        break;
      case 2:  // elbow flexion is about z of the shoulder frame, the upper arm along y: sideways is
               // x
        w[f].local[left ? kLeftElbow : kRightElbow] =
            w[f].local[left ? kLeftElbow : kRightElbow] * RotX(k * a);
        break;
      default:  // the knee straightened and bent backwards by |a|
        w[f].local[left ? kLeftKnee : kRightKnee] =
            RotY(-k * std::abs(a)) * w[f].local[left ? kLeftKnee : kRightKnee];
        break;
    }
  }
}

// Tips the whole body about a horizontal axis through the pelvis, either for the whole window or
// progressively from a random frame (a fall), lowering the pelvis as it goes over.
void Tip(std::vector<BodyPose>& w, int valid, double angle, bool ramp, std::mt19937_64& rng) {
  const double az = Uniform(rng, 0, 2 * std::numbers::pi);
  const Vec3 axis{std::cos(az), std::sin(az), 0};
  const int start = ramp ? std::uniform_int_distribution<int>(0, std::max(0, valid - 10))(rng) : 0;
  const int ramp_frames = ramp ? std::uniform_int_distribution<int>(10, 60)(rng) : 1;
  const double pelvis_z = w[0].root.z();
  for (int f = start; f < valid; ++f) {
    const double k = ramp ? std::min(1.0, static_cast<double>(f - start + 1) / ramp_frames) : 1.0;
    const double a = angle * k;
    w[f].local[kPelvis] = AxisAngle(axis, a) * w[f].local[kPelvis];
    if (ramp) w[f].root.z() -= (1 - std::cos(a)) * 0.6 * pelvis_z;
  }
}

}  // namespace

std::string_view TestCorruptionName(TestCorruption c) {
  switch (c) {
    case TestCorruption::kLegsTwisted:
      return "legs_twisted";
    case TestCorruption::kBodyTipped:
      return "body_tipped";
    case TestCorruption::kJointsShaken:
      return "joints_shaken";
  }
  return "?";
}

void CorruptForTraining(std::vector<BodyPose>& w, int valid, const CorruptionConfig& c,
                        std::mt19937_64& rng) {
  if (Uniform(rng, 0, 1) < c.p_clean) return;
  const double total = c.w_small_noise + c.w_tip + c.w_impossible + c.w_jitter;
  if (!(total > 0)) return;
  const int kinds = Uniform(rng, 0, 1) < c.p_second ? 2 : 1;
  for (int k = 0; k < kinds; ++k) {
    double r = Uniform(rng, 0, total);
    if ((r -= c.w_small_noise) < 0) {
      JointNoise(w, valid, Uniform(rng, c.small_noise_min_deg, c.small_noise_max_deg) * kDeg,
                 Uniform(rng, 0, 1) < 0.5, 1.0, rng);
      RootNoise(w, valid, c.root_noise_max_m, rng);
    } else if ((r -= c.w_tip) < 0) {
      Tip(w, valid, Uniform(rng, c.tip_min_deg, c.tip_max_deg) * kDeg, Uniform(rng, 0, 1) < 0.5,
          rng);
    } else if ((r -= c.w_impossible) < 0) {
      Impossible(w, valid, c.impossible_min_deg, c.impossible_max_deg, rng);
    } else {
      JointNoise(w, valid, Uniform(rng, c.jitter_min_deg, c.jitter_max_deg) * kDeg, true, 1.0, rng);
    }
  }
}

void CorruptForTest(std::vector<BodyPose>& w, int valid, TestCorruption kind,
                    std::mt19937_64& rng) {
  switch (kind) {
    case TestCorruption::kLegsTwisted: {
      // Rotation about each thigh's own axis (the rest bone points along -z in the hip frame).
      for (int j : {kLeftHip, kRightHip}) {
        const double a = Uniform(rng, 60, 90) * kDeg * (Uniform(rng, 0, 1) < 0.5 ? -1 : 1);
        for (int f = 0; f < valid; ++f) w[f].local[j] = w[f].local[j] * RotZ(a);
      }
      break;
    }
    case TestCorruption::kBodyTipped:
      Tip(w, valid, Uniform(rng, 60, 90) * kDeg, false, rng);
      break;
    case TestCorruption::kJointsShaken:
      JointNoise(w, valid, 20 * kDeg, true, 1.0, rng);
      break;
  }
}

}  // namespace flam::reward_service
