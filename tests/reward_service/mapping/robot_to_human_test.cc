#include "reward_service/mapping/robot_to_human.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <map>
#include <numbers>
#include <random>
#include <vector>

#include "reward_service/mapping/human_to_robot.h"
#include "reward_service/motion/retarget.h"
#include "tests/reward_service/test_util.h"

namespace flam::reward_service {
namespace {

constexpr double kPi = std::numbers::pi;

std::vector<float> ZeroPose(double z = 1.0) {
  std::vector<float> q(msg::kRobotPoseDim, 0.0f);
  q[msg::kPoseBasePos + 2] = static_cast<float>(z);
  q[msg::kPoseBaseQuat] = 1;
  return q;
}
void Set(std::vector<float>& q, std::string_view joint, double v) {
  q[msg::PoseIndex(joint)] = static_cast<float>(v);
}

struct Mapped {
  BodyPose pose;
  BodyState state;
};
Mapped Map(const std::vector<float>& q) {
  static const RobotToHuman mapping(Skeleton::Winter(1.78));
  Mapped m;
  mapping.Map(q, m.pose, m.state);
  return m;
}

TEST(RobotToHuman, TableFollowsTheRobotPoseLayout) {
  for (int i = 0; i < kNumRobotJoints; ++i) {
    EXPECT_EQ(kRobotJoints[i].name, msg::kRobotPoseJoints[i]);
    EXPECT_LT(kRobotJoints[i].parent, i);
    EXPECT_NEAR(kRobotJoints[i].axis.norm(), 1.0, 1e-12);
  }
  // h1_pos.xml: the shoulder pitch axis is y tilted by 25 deg about x.
  EXPECT_NEAR(kRobotJoints[11].axis.z(), std::sin(25 * kPi / 180), 1e-5);
}

TEST(RobotToHuman, TheH1KeyframeMapsToAnUprightHuman) {
  // docs/humanoid_bench.md §8: base (0, 0, 0.98); hip_pitch -0.4, knee 0.8, ankle -0.4.
  auto q = ZeroPose(0.98);
  for (auto side : {"left", "right"}) {
    Set(q, std::string(side) + "_hip_pitch", -0.4);
    Set(q, std::string(side) + "_knee", 0.8);
    Set(q, std::string(side) + "_ankle", -0.4);
  }
  const Mapped m = Map(q);
  const auto& p = m.state.position;
  EXPECT_GT(p[kHead].z(), p[kPelvis].z() + 0.4);
  for (int foot : {kLeftAnkle, kRightAnkle, kLeftFoot, kRightFoot}) {
    EXPECT_LT(p[foot].z(), p[kPelvis].z() - 0.7);
    EXPECT_GT(p[foot].z(), -0.05);  // the human's feet are near the robot's floor
  }
  EXPECT_GT(p[kLeftKnee].x(), p[kLeftHip].x());  // knees bend forward
  EXPECT_GT(p[kLeftHip].y(), p[kRightHip].y());  // left is +y
  // Arms hang (upper arm down), forearms point forward, as the H1 zero pose.
  EXPECT_LT(p[kLeftElbow].z(), p[kLeftShoulder].z() - 0.25);
  EXPECT_GT(p[kLeftWrist].x(), p[kLeftElbow].x() + 0.2);
}

TEST(RobotToHuman, AMirroredRobotPoseMapsToTheMirroredHumanPose) {
  auto q = ZeroPose(0.95);
  q[msg::kPoseBasePos + 1] = 0.3f;
  const Quat base = QuatFromMat(AxisAngle({0.2, 0.5, 1}, 0.7));
  q[msg::kPoseBaseQuat] = static_cast<float>(base.w());
  q[msg::kPoseBaseQuat + 1] = static_cast<float>(base.x());
  q[msg::kPoseBaseQuat + 2] = static_cast<float>(base.y());
  q[msg::kPoseBaseQuat + 3] = static_cast<float>(base.z());
  const std::map<std::string, double> left = {
      {"hip_yaw", 0.2}, {"hip_roll", -0.1},      {"hip_pitch", -0.6},    {"knee", 1.0},
      {"ankle", -0.3},  {"shoulder_pitch", 0.5}, {"shoulder_roll", 0.4}, {"shoulder_yaw", -0.3},
      {"elbow", 0.9},   {"wrist_yaw", 0.3}};
  const std::map<std::string, double> right = {
      {"hip_yaw", -0.1}, {"hip_roll", 0.05},       {"hip_pitch", 0.2},      {"knee", 0.3},
      {"ankle", 0.1},    {"shoulder_pitch", -0.7}, {"shoulder_roll", -0.2}, {"shoulder_yaw", 0.6},
      {"elbow", 0.2},    {"wrist_yaw", 1.1}};
  for (const auto& [k, v] : left) Set(q, "left_" + k, v);
  for (const auto& [k, v] : right) Set(q, "right_" + k, v);
  Set(q, "torso", 0.4);
  // The mirror image y -> -y: swap sides; hinges about x or z change sign, about y they do not
  // (the shoulder pitch axes are mirror images of each other, and the wrist axes are +-x).
  auto mirrored = q;
  mirrored[msg::kPoseBasePos + 1] = -q[msg::kPoseBasePos + 1];
  mirrored[msg::kPoseBaseQuat + 1] = -q[msg::kPoseBaseQuat + 1];
  mirrored[msg::kPoseBaseQuat + 3] = -q[msg::kPoseBaseQuat + 3];
  const std::map<std::string, double> sign = {
      {"hip_yaw", -1}, {"hip_roll", -1},      {"hip_pitch", 1},      {"knee", 1},
      {"ankle", 1},    {"shoulder_pitch", 1}, {"shoulder_roll", -1}, {"shoulder_yaw", -1},
      {"elbow", 1},    {"wrist_yaw", 1}};
  for (const auto& [k, s] : sign) {
    Set(mirrored, "left_" + k, s * right.at(k));
    Set(mirrored, "right_" + k, s * left.at(k));
  }
  Set(mirrored, "torso", -0.4);
  const Mapped a = Map(q), b = Map(mirrored);
  for (int j = 0; j < kNumJoints; ++j) {
    const Vec3 pa = a.state.position[j], pb = b.state.position[kMirrorJoint[j]];
    EXPECT_NEAR(pa.x(), pb.x(), 1e-5) << kJointNames[j];
    EXPECT_NEAR(pa.y(), -pb.y(), 1e-5) << kJointNames[j];
    EXPECT_NEAR(pa.z(), pb.z(), 1e-5) << kJointNames[j];
  }
}

TEST(RobotToHuman, ARobotJointRotationAppearsInItsHumanJointAndNowhereElse) {
  // Which human joint each robot hinge drives (the mapping table, checked joint by joint).
  const std::map<std::string, int> expected = {{"left_hip_yaw", kLeftHip},
                                               {"left_hip_roll", kLeftHip},
                                               {"left_hip_pitch", kLeftHip},
                                               {"left_knee", kLeftKnee},
                                               {"left_ankle", kLeftAnkle},
                                               {"right_hip_yaw", kRightHip},
                                               {"right_hip_roll", kRightHip},
                                               {"right_hip_pitch", kRightHip},
                                               {"right_knee", kRightKnee},
                                               {"right_ankle", kRightAnkle},
                                               {"torso", kSpine1},
                                               {"left_shoulder_pitch", kLeftShoulder},
                                               {"left_shoulder_roll", kLeftShoulder},
                                               {"left_shoulder_yaw", kLeftShoulder},
                                               {"left_elbow", kLeftElbow},
                                               {"right_shoulder_pitch", kRightShoulder},
                                               {"right_shoulder_roll", kRightShoulder},
                                               {"right_shoulder_yaw", kRightShoulder},
                                               {"right_elbow", kRightElbow},
                                               {"left_wrist_yaw", kLeftWrist},
                                               {"right_wrist_yaw", kRightWrist}};
  const Mapped zero = Map(ZeroPose());
  const auto& aligned = AlignedRestGlobal();
  const double angle = 0.5;
  for (int i = 0; i < kNumRobotJoints; ++i) {
    auto q = ZeroPose();
    q[msg::kPoseFirstJoint + i] = static_cast<float>(angle);
    const Mapped m = Map(q);
    const int target = expected.at(std::string(kRobotJoints[i].name));
    for (int j = 0; j < kNumJoints; ++j) {
      const double change = RotationAngleBetween(m.pose.local[j], zero.pose.local[j]);
      if (j == target) {
        // The rotation, expressed in the aligned parent frame, is the hinge's rotation.
        const Mat3 seen = aligned[kParents[j]] * m.pose.local[j] * aligned[j].transpose();
        EXPECT_NEAR(RotationAngleBetween(seen, AxisAngle(kRobotJoints[i].axis, angle)), 0, 1e-6)
            << kRobotJoints[i].name;
      } else {
        EXPECT_NEAR(change, 0, 1e-6) << kRobotJoints[i].name << " moved " << kJointNames[j];
      }
    }
  }
}

TEST(RobotToHuman, ARobotLyingOnItsBackMapsToAHumanLyingOnItsBack) {
  auto q = ZeroPose(0.15);
  const Quat back = QuatFromMat(RotY(-kPi / 2));  // front (x) turned up, head towards -x
  q[msg::kPoseBaseQuat] = static_cast<float>(back.w());
  q[msg::kPoseBaseQuat + 2] = static_cast<float>(back.y());
  const Mapped m = Map(q);
  const auto& p = m.state.position;
  EXPECT_GT(m.state.global[kPelvis].col(0).z(), 0.99);  // facing up
  EXPECT_NEAR(p[kHead].z(), p[kPelvis].z(), 0.02);      // head as low as the pelvis
  EXPECT_LT(p[kHead].x(), p[kPelvis].x() - 0.4);
  EXPECT_GT(p[kLeftAnkle].x(), p[kPelvis].x() + 0.7);
  EXPECT_GT(m.state.global[kHead].col(0).z(), 0.99);  // the face looks up too
}

// A random pose inside the H1's joint ranges, upright or not.
std::vector<float> RandomRobotPose(std::mt19937_64& rng, bool tilt) {
  auto q = ZeroPose(0.9);
  std::uniform_real_distribution<double> u(0, 1);
  for (int i = 0; i < kNumRobotJoints; ++i) {
    const auto& j = kRobotJoints[i];
    q[msg::kPoseFirstJoint + i] = static_cast<float>(j.lo + (j.hi - j.lo) * u(rng));
  }
  const Quat b = QuatFromMat(AxisAngle({u(rng) - 0.5, u(rng) - 0.5, 1}, tilt ? 2 * u(rng) : 0));
  q[msg::kPoseBaseQuat] = static_cast<float>(b.w());
  q[msg::kPoseBaseQuat + 1] = static_cast<float>(b.x());
  q[msg::kPoseBaseQuat + 2] = static_cast<float>(b.y());
  q[msg::kPoseBaseQuat + 3] = static_cast<float>(b.z());
  return q;
}

TEST(RobotToHuman, ProjectionLeavesEveryRobotPoseAsItIs) {
  // The robot's domain is a fixed point of the projection: whatever F_M produces, the projection
  // (which reads the thorax from joint positions) rebuilds exactly.
  std::mt19937_64 rng(7);
  const Skeleton sk = Skeleton::Winter(1.78);
  for (int k = 0; k < 50; ++k) {
    auto q = RandomRobotPose(rng, k % 2 == 1);
    Set(q, "left_wrist_yaw", 0);  // the H1 without hands: wrists follow the elbows
    Set(q, "right_wrist_yaw", 0);
    const Mapped m = Map(q);
    BodyPose projected = m.pose;
    ProjectToRobotJoints(sk, projected);
    for (int j = 0; j < kNumJoints; ++j) {
      ASSERT_NEAR(RotationAngleBetween(projected.local[j], m.pose.local[j]), 0, 1e-6)
          << kJointNames[j] << " of pose " << k;
    }
  }
}

TEST(RobotToHuman, ProjectionCarriesABentSpineOnThePelvisAndKeepsTheLimbsInTheWorld) {
  const Skeleton sk = Skeleton::Winter(1.78);
  BodyPose pose;
  pose.root = {0, 0, 1.0};
  for (auto& l : pose.local) l = Mat3::Identity();
  pose.local[kSpine1] = RotY(0.6);  // bent forward at the waist by 34 deg
  pose.local[kSpine2] = RotY(0.1);
  pose.local[kLeftShoulder] = RotX(-1.2);
  pose.local[kLeftElbow] = RotZ(-0.9);
  pose.local[kLeftKnee] = RotY(0.5);
  pose.local[kNeck] = RotZ(0.4);  // the H1 has no neck: reset to the torso
  BodyState before, after;
  sk.ForwardKinematics(pose, before);
  ProjectToRobotJoints(sk, pose);
  sk.ForwardKinematics(pose, after);
  const Vec3 hips = (before.position[kLeftHip] + before.position[kRightHip]) * 0.5;
  const Vec3 thorax = Normalized(before.position[kNeck] - hips);
  // The pelvis and the torso both take the thorax direction as up, and differ by a yaw only.
  EXPECT_NEAR(after.global[kPelvis].col(2).dot(thorax), 1, 1e-9);
  EXPECT_NEAR(after.global[kSpine1].col(2).dot(thorax), 1, 1e-9);
  EXPECT_NEAR(after.global[kHead].col(2).dot(thorax), 1, 1e-9);
  for (int j : {kLeftHip, kLeftKnee, kLeftAnkle, kRightHip, kLeftShoulder, kLeftElbow}) {
    EXPECT_NEAR(RotationAngleBetween(after.global[j], before.global[j]), 0, 1e-6) << kJointNames[j];
  }
  EXPECT_NEAR(RotationAngleBetween(after.global[kLeftWrist], after.global[kLeftElbow]), 0, 1e-6);
  EXPECT_NEAR(RotationAngleBetween(after.global[kLeftFoot], after.global[kLeftAnkle]), 0, 1e-6);
  EXPECT_NEAR((after.position[kPelvis] - before.position[kPelvis]).norm(), 0, 1e-12);
}

TEST(HumanToRobot, TheInverseMapReturnsTheRobotAnglesThatMadeThePose) {
  std::mt19937_64 rng(11);
  const int n = 400;
  for (int k = 0; k < n; ++k) {
    const auto q = RandomRobotPose(rng, k % 2 == 1);
    const Mapped m = Map(q);
    BodyAngles got;
    RobotAnglesFromHuman(m.state.global, got);
    // Without a hint the solution inside the ranges is taken; where both Euler solutions of a
    // ball joint are inside (wide shoulder ranges) it may be the other one, which is the same
    // link rotation: mapping it again gives the same human pose.
    std::vector<float> again = q;
    for (int i = 0; i < kNumBodyAngles; ++i) {
      again[msg::kPoseFirstJoint + static_cast<size_t>(i)] = got[static_cast<size_t>(i)];
    }
    const Mapped m2 = Map(again);
    for (int j = 0; j < kNumJoints; ++j) {
      ASSERT_NEAR(RotationAngleBetween(m2.state.global[j], m.state.global[j]), 0, 1e-4)
          << kJointNames[j] << " of pose " << k;
    }
    // With the robot's own angles as the hint, every angle comes back.
    BodyAngles hint;
    for (int i = 0; i < kNumBodyAngles; ++i) {
      hint[static_cast<size_t>(i)] = q[msg::kPoseFirstJoint + static_cast<size_t>(i)];
    }
    RobotAnglesFromHuman(m.state.global, got, &hint);
    for (int i = 0; i < kNumBodyAngles; ++i) {
      ASSERT_NEAR(got[static_cast<size_t>(i)], hint[static_cast<size_t>(i)], 1e-4)
          << kRobotJoints[i].name << " of pose " << k;
    }
  }
}

TEST(HumanToRobot, AHingeTakesTheAngleNearestItsAxis) {
  // A knee the prior also twisted by 0.3 rad keeps its flexion.
  auto q = ZeroPose();
  Set(q, "left_knee", 0.7);
  Mapped m = Map(q);
  m.state.global[kLeftKnee] = m.state.global[kLeftKnee] * AxisAngle({0, 0, 1}, 0.3);
  BodyAngles got;
  RobotAnglesFromHuman(m.state.global, got);
  EXPECT_NEAR(got[3], 0.7, 0.05);
}

TEST(RobotToHuman, OfficialQuirksMirrorTheSidesAndTurnTheRootAboutTheWrongAxes) {
  static const RobotToHuman quirky(Skeleton::Winter(1.78), MappingOptions{true});
  auto q = ZeroPose();
  Set(q, "left_knee", 1.0);
  Set(q, "right_elbow", 0.4);
  // Robot yaw of +30 deg.
  const Quat yaw = QuatFromMat(RotZ(kPi / 6));
  q[msg::kPoseBaseQuat] = static_cast<float>(yaw.w());
  q[msg::kPoseBaseQuat + 3] = static_cast<float>(yaw.z());
  Mapped m;
  quirky.Map(q, m.pose, m.state);
  // The robot's left knee bends the human's right knee; the right elbow moves the left one.
  EXPECT_GT(RotationAngleBetween(m.state.global[kRightHip], m.state.global[kRightKnee]), 0.99);
  EXPECT_LT(RotationAngleBetween(m.state.global[kLeftHip], m.state.global[kLeftKnee]), 1e-6);
  // A yaw becomes a roll: the human's up axis tilts 30 deg towards its right (-y).
  const Vec3 up = m.state.global[kPelvis].col(2);
  EXPECT_NEAR(up.y(), -0.5, 1e-6);
  EXPECT_NEAR(up.z(), std::sqrt(3.0) / 2, 1e-6);
  // The inverse undoes the mirror: the angles come back on the robot's own sides.
  BodyAngles got;
  RobotAnglesFromHuman(m.state.global, got, nullptr, true);
  EXPECT_NEAR(got[3], 1.0, 1e-5);   // left knee
  EXPECT_NEAR(got[18], 0.4, 1e-5);  // right elbow
  EXPECT_NEAR(got[8], 0.0, 1e-5);   // right knee
}

struct Posture {
  double torso_lean_deg = 0, upper_arm_deg = 0;
};
// Mean over the clip of the torso's lean from vertical and of the upper arms' angle from hanging.
Posture MeanPosture(const Skeleton& sk, const Clip& clip) {
  Posture p;
  const auto states = ComputeStates(sk, clip);
  for (const auto& s : states) {
    p.torso_lean_deg += std::acos(std::clamp(s.global[kSpine1].col(2).z(), -1.0, 1.0));
    for (auto [sh, el] : {std::pair{kLeftShoulder, kLeftElbow}, {kRightShoulder, kRightElbow}}) {
      const Vec3 arm = Normalized(s.position[el] - s.position[sh]);
      p.upper_arm_deg += std::acos(std::clamp(-arm.z(), -1.0, 1.0)) / 2;
    }
  }
  const double scale = 180 / kPi / static_cast<double>(states.size());
  return {p.torso_lean_deg * scale, p.upper_arm_deg * scale};
}

TEST(RobotToHuman, TheSameTrialProjectedFromTwoRigsHasTheSamePosture) {
  FLAM_REQUIRE_SHARED(shared);
  const Skeleton sk = Skeleton::Winter(1.78);
  // CMU 02_02 (walk) and 02_06 (bend over, scoop) as the Reallusion retarget and as ASF/AMC.
  for (auto [a, b] : {std::pair{"iclone_cmu/002_02.bvh", "cmu_asfamc/02_02.amc"},
                      std::pair{"iclone_cmu/002_06.bvh", "cmu_asfamc/02_06.amc"}}) {
    Clip ca = LoadClip(shared / "mocap" / a, sk), cb = LoadClip(shared / "mocap" / b, sk);
    for (Clip* c : {&ca, &cb}) {
      for (auto& f : c->frames) ProjectToRobotJoints(sk, f);
    }
    const Posture pa = MeanPosture(sk, ca), pb = MeanPosture(sk, cb);
    std::cout << a << ": torso lean " << pa.torso_lean_deg << " deg, upper arm " << pa.upper_arm_deg
              << " deg; " << b << ": " << pb.torso_lean_deg << ", " << pb.upper_arm_deg << "\n";
    EXPECT_LT(std::abs(pa.torso_lean_deg - pb.torso_lean_deg), 5) << a;
    EXPECT_LT(std::abs(pa.upper_arm_deg - pb.upper_arm_deg), 5) << a;
  }
}

}  // namespace
}  // namespace flam::reward_service
