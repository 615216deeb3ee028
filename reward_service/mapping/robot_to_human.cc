#include "reward_service/mapping/robot_to_human.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <utility>

namespace flam::reward_service {

namespace {
constexpr double kPi = std::numbers::pi;
// h1_pos.xml: the shoulder pitch links are rotated by quat (0.976296, +-0.216438, 0, 0) = +-25 deg
// about x relative to the torso, and the roll links rotate back.
const double kShoulderTilt = 2 * std::atan2(0.216438, 0.976296);
}  // namespace

// clang-format off
const std::array<RobotJoint, kNumRobotJoints> kRobotJoints = {{
    {"left_hip_yaw", -1, {0, 0, 1}, -0.43, 0.43},
    {"left_hip_roll", 0, {1, 0, 0}, -0.43, 0.43},
    {"left_hip_pitch", 1, {0, 1, 0}, -3.14, 2.53},
    {"left_knee", 2, {0, 1, 0}, -0.26, 2.05},
    {"left_ankle", 3, {0, 1, 0}, -0.87, 0.52},
    {"right_hip_yaw", -1, {0, 0, 1}, -0.43, 0.43},
    {"right_hip_roll", 5, {1, 0, 0}, -0.43, 0.43},
    {"right_hip_pitch", 6, {0, 1, 0}, -3.14, 2.53},
    {"right_knee", 7, {0, 1, 0}, -0.26, 2.05},
    {"right_ankle", 8, {0, 1, 0}, -0.87, 0.52},
    {"torso", -1, {0, 0, 1}, -2.35, 2.35},
    {"left_shoulder_pitch", 10, {0, std::cos(kShoulderTilt), std::sin(kShoulderTilt)}, -2.87, 2.87},
    {"left_shoulder_roll", 11, {1, 0, 0}, -0.34, 3.11},
    {"left_shoulder_yaw", 12, {0, 0, 1}, -1.3, 4.45},
    {"left_elbow", 13, {0, 1, 0}, -1.25, 2.61},
    {"right_shoulder_pitch", 10, {0, std::cos(kShoulderTilt), -std::sin(kShoulderTilt)}, -2.87, 2.87},
    {"right_shoulder_roll", 15, {1, 0, 0}, -3.11, 0.34},
    {"right_shoulder_yaw", 16, {0, 0, 1}, -4.45, 1.3},
    {"right_elbow", 17, {0, 1, 0}, -1.25, 2.61},
    // h1hand_pos.xml: body left_hand (quat 0 1 0 1) turns its z axis onto the elbow link's x axis
    // (the forearm); left_wrist_yaw is about +z, right_wrist_yaw about -z.
    {"left_wrist_yaw", 14, {1, 0, 0}, -0.15, 1.57},
    {"right_wrist_yaw", 18, {-1, 0, 0}, -0.15, 1.57},
}};

const std::array<int, kNumJoints> kHumanFromRobot = {
    -1,         // pelvis        <- free base
    2,          // left_hip      <- left_hip_pitch_link (after yaw, roll, pitch)
    7,          // right_hip     <- right_hip_pitch_link
    10,         // spine1        <- torso_link (waist yaw)
    3,          // left_knee     <- left_knee_link
    8,          // right_knee
    kUnmapped,  // spine2
    4,          // left_ankle    <- left_ankle_link
    9,          // right_ankle
    kUnmapped,  // spine3
    kUnmapped,  // left_foot (toes)
    kUnmapped,  // right_foot
    kUnmapped,  // neck
    kUnmapped,  // left_collar
    kUnmapped,  // right_collar
    kUnmapped,  // head
    13,         // left_shoulder <- left_shoulder_yaw_link (after pitch, roll, yaw)
    17,         // right_shoulder
    14,         // left_elbow    <- left_elbow_link
    18,         // right_elbow
    19,         // left_wrist    <- h1hand left_hand (wrist yaw); = elbow link on h1
    20,         // right_wrist
};
// clang-format on

static_assert(kRobotJoints.size() == msg::kRobotPoseJoints.size());

const std::array<Mat3, kNumJoints>& AlignedRestGlobal() {
  static const std::array<Mat3, kNumJoints> aligned_rest = [] {
    std::array<Mat3, kNumJoints> g = Identities<kNumJoints>();
    // H1 zero pose: upper arms hang down, forearms point forward (elbow link x axis), elbow hinge
    // about the world y axis, as the human elbow's flexion axis becomes after the shoulder turn.
    g[kLeftShoulder] = RotX(-kPi / 2);
    g[kLeftElbow] = g[kLeftShoulder] * RotZ(-kPi / 2);
    g[kLeftWrist] = g[kLeftElbow];
    g[kRightShoulder] = RotX(kPi / 2);
    g[kRightElbow] = g[kRightShoulder] * RotZ(kPi / 2);
    g[kRightWrist] = g[kRightElbow];
    return g;
  }();
  return aligned_rest;
}

void SwapRobotSides(std::span<float> q) {
  // Pose slots 0-4 / 5-9 (legs), 11-14 / 15-18 (arms), 19 / 20 (wrist yaws).
  constexpr std::array<std::pair<int, int>, 10> kPairs = {
      {{0, 5}, {1, 6}, {2, 7}, {3, 8}, {4, 9}, {11, 15}, {12, 16}, {13, 17}, {14, 18}, {19, 20}}};
  for (auto [l, r] : kPairs) {
    std::swap(q[msg::kPoseFirstJoint + static_cast<size_t>(l)],
              q[msg::kPoseFirstJoint + static_cast<size_t>(r)]);
  }
}

void ProjectToRobotJoints(const Skeleton& skeleton, BodyPose& pose) {
  BodyState s;
  skeleton.ForwardKinematics(pose, s);
  const auto& aligned = AlignedRestGlobal();
  const auto& p = s.position;
  // Torso frame from the thorax: z along pelvis -> neck, y along the shoulder line.
  const Vec3 up = Normalized(p[kNeck] - (p[kLeftHip] + p[kRightHip]) * 0.5, {0, 0, 1});
  const Vec3 pelvis_left = s.global[kPelvis].col(1);
  auto left_of = [&](Vec3 v) {
    v = v - up * v.dot(up);
    return Normalized(v, Normalized(pelvis_left - up * pelvis_left.dot(up), {0, 1, 0}));
  };
  const Vec3 torso_left = left_of(p[kLeftShoulder] - p[kRightShoulder]);
  const Vec3 hip_left = left_of(pelvis_left);
  const Mat3 torso = FromColumns(torso_left.cross(up), torso_left, up);
  const Mat3 pelvis = FromColumns(hip_left.cross(up), hip_left, up);

  std::array<Mat3, kNumJoints> g = s.global;
  g[kPelvis] = pelvis;
  for (int j = 1; j < kNumJoints; ++j) {
    const int parent = kParents[j];
    if (j == kSpine1) {
      g[j] = torso * aligned[j];
    } else if (kHumanFromRobot[j] == kUnmapped || j == kLeftWrist || j == kRightWrist) {
      g[j] = g[parent] * aligned[parent].transpose() * aligned[j];
    }
    // Hips, knees, ankles, shoulders, elbows: world rotation kept (g = s.global).
  }
  Skeleton::LocalFromGlobal(g, pose.local);
}

void RobotToHuman::Map(std::span<const float> q_in, BodyPose& pose, BodyState& state) const {
  if (q_in.size() != msg::kRobotPoseDim) {
    throw std::invalid_argument("robot pose has " + std::to_string(q_in.size()) +
                                " values, expected " + std::to_string(msg::kRobotPoseDim));
  }
  std::array<float, msg::kRobotPoseDim> q;
  std::copy(q_in.begin(), q_in.end(), q.begin());
  Mat3 base = MatFromQuat({q[msg::kPoseBaseQuat], q[msg::kPoseBaseQuat + 1],
                           q[msg::kPoseBaseQuat + 2], q[msg::kPoseBaseQuat + 3]});
  if (options_.official_quirks) {
    SwapRobotSides(q);
    // C: x -> y, y -> z, z -> x (columns are the images of the axes).
    const Mat3 c = FromColumns({0, 1, 0}, {0, 0, 1}, {1, 0, 0});
    base = c * base * c.transpose();
  }
  std::array<Mat3, kNumRobotJoints> link;
  for (int i = 0; i < kNumRobotJoints; ++i) {
    const Mat3& parent = kRobotJoints[i].parent < 0 ? base : link[kRobotJoints[i].parent];
    link[i] = parent * AxisAngle(kRobotJoints[i].axis, q[msg::kPoseFirstJoint + i]);
  }
  const auto& aligned = AlignedRestGlobal();
  for (int j = 0; j < kNumJoints; ++j) {
    const int r = kHumanFromRobot[j];
    if (r == kUnmapped) {
      state.global[j] = state.global[kParents[j]] * aligned[kParents[j]].transpose() * aligned[j];
    } else {
      state.global[j] = (r < 0 ? base : link[r]) * aligned[j];
    }
  }
  Skeleton::LocalFromGlobal(state.global, pose.local);
  pose.root = {q[msg::kPoseBasePos], q[msg::kPoseBasePos + 1], q[msg::kPoseBasePos + 2]};
  skeleton_.ForwardKinematics(pose, state);
}

}  // namespace flam::reward_service
