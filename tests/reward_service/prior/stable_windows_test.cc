#include "reward_service/prior/stable_windows.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <tuple>

namespace flam::reward_service {
namespace {

constexpr double kRadToDeg = 180 / std::numbers::pi;

const RobotToHuman& Mapping() {
  static const RobotToHuman mapping(Skeleton::Winter(1.78));
  return mapping;
}

BodyState MapState(const RobotPose& q) {
  BodyPose p;
  BodyState s;
  Mapping().Map(q, p, s);
  return s;
}

double ElbowFlexionDeg(const BodyState& s, int shoulder, int elbow, int wrist) {
  const Vec3 upper = Normalized(s.position[elbow] - s.position[shoulder]);
  const Vec3 fore = Normalized(s.position[wrist] - s.position[elbow]);
  return std::acos(std::clamp(upper.dot(fore), -1.0, 1.0)) * kRadToDeg;
}

TEST(StableWindows, TheKeyframeStandsAtItsOwnHeightOnTheSkeleton) {
  // The skeleton's legs match the H1's (pelvis -> ankle 0.974 m): the mapped keyframe's feet
  // touch the floor with the base where Humanoid-Bench puts it, 0.98 m.
  RobotPose q = H1Keyframe();
  PutFeetOnFloor(Mapping(), q);
  EXPECT_NEAR(q[msg::kPoseBasePos + 2], 0.98, 0.015);  // measured 0.972
}

TEST(StableWindows, RandomPosturesAreUprightWithBothFeetFlatOnTheFloor) {
  std::mt19937_64 rng(5);
  const auto& rest = Mapping().skeleton().rest_positions();
  for (int k = 0; k < 200; ++k) {
    RobotPose q = RandomUprightPosture(rng);
    PutFeetOnFloor(Mapping(), q);
    for (int i = 0; i < kNumRobotJoints; ++i) {
      ASSERT_GE(q[msg::kPoseFirstJoint + i], kRobotJoints[i].lo - 1e-6) << kRobotJoints[i].name;
      ASSERT_LE(q[msg::kPoseFirstJoint + i], kRobotJoints[i].hi + 1e-6) << kRobotJoints[i].name;
    }
    const BodyState s = MapState(q);
    EXPECT_GT(s.global[kPelvis].col(2).z(), 0.999);
    EXPECT_GT(s.position[kHead].z(), 1.2);
    // The lower foot is on the floor; each foot is flat (heel and toe at their standing heights
    // within a few centimetres: hip roll tilts a sole a little).
    double lowest = 1;
    for (auto [ankle, toe] : {std::pair{kLeftAnkle, kLeftFoot}, {kRightAnkle, kRightFoot}}) {
      const double heel = s.position[ankle].z() - rest[ankle].z(),
                   tip = s.position[toe].z() - rest[toe].z();
      EXPECT_NEAR(heel, tip, 0.03);
      lowest = std::min({lowest, heel, tip});
    }
    EXPECT_NEAR(lowest, 0, 1e-5);
  }
}

TEST(StableWindows, SittingPosturesHaveThighsLevelAndShanksUpright) {
  std::mt19937_64 rng(8);
  for (int k = 0; k < 100; ++k) {
    RobotPose q = RandomSittingPosture(rng);
    PutFeetOnFloor(Mapping(), q);
    const BodyState s = MapState(q);
    EXPECT_GT(s.global[kPelvis].col(2).z(), 0.999);
    EXPECT_GT(q[msg::kPoseBasePos + 2], 0.35);  // on a chair's height, not on the floor
    EXPECT_LT(q[msg::kPoseBasePos + 2], 0.8);
    for (auto [hip, knee, ankle] : {std::tuple{kLeftHip, kLeftKnee, kLeftAnkle},
                                    std::tuple{kRightHip, kRightKnee, kRightAnkle}}) {
      const Vec3 thigh = Normalized(s.position[knee] - s.position[hip]);
      const Vec3 shank = Normalized(s.position[ankle] - s.position[knee]);
      EXPECT_LT(std::abs(thigh.z()), 0.45);  // within ~27 deg of level
      EXPECT_LT(shank.z(), -0.8);            // within ~37 deg of vertical
    }
  }
}

TEST(StableWindows, H1WindowsKeepTheFeetOnTheFloorWithoutSliding) {
  std::mt19937_64 rng(9);
  const auto& rest = Mapping().skeleton().rest_positions();
  std::vector<BodyPose> w;
  BodyState s;
  int moving = 0;
  for (int k = 0; k < 30; ++k) {
    SampleH1Window(Mapping(), 145, 0.2, rng, w);
    ASSERT_EQ(w.size(), 145u);
    Vec3 first;
    double travel = 0;
    for (size_t f = 0; f < w.size(); ++f) {
      Mapping().skeleton().ForwardKinematics(w[f], s);
      const double lowest = std::min({s.position[kLeftAnkle].z() - rest[kLeftAnkle].z(),
                                      s.position[kRightAnkle].z() - rest[kRightAnkle].z(),
                                      s.position[kLeftFoot].z() - rest[kLeftFoot].z(),
                                      s.position[kRightFoot].z() - rest[kRightFoot].z()});
      ASSERT_NEAR(lowest, 0, 1e-4);
      const Vec3 feet = (s.position[kLeftAnkle] + s.position[kRightAnkle]) * 0.5;
      if (f == 0) first = feet;
      EXPECT_NEAR(feet.x(), first.x(), 1e-4);
      EXPECT_NEAR(feet.y(), first.y(), 1e-4);
      travel += RotationAngleBetween(w[f].local[kLeftShoulder], w[0].local[kLeftShoulder]);
    }
    moving += travel > 0.1 ? 1 : 0;
  }
  EXPECT_GT(moving, 8);   // moves and swings
  EXPECT_LT(moving, 30);  // and held postures
}

TEST(StableWindows, BentElbowsHaveTheirForearmsForward) {
  std::mt19937_64 rng(3);
  RobotPose q = H1Keyframe();
  q[static_cast<size_t>(msg::PoseIndex("left_elbow"))] = 1.5f;  // nearly straight
  q[static_cast<size_t>(msg::PoseIndex("right_elbow"))] = 1.2f;
  BodyPose p;
  BodyState s;
  Mapping().Map(q, p, s);
  std::vector<BodyPose> w(10, p);
  EXPECT_LT(ElbowFlexionDeg(s, kLeftShoulder, kLeftElbow, kLeftWrist), 10);
  BendElbows(w, 10, rng);
  for (const auto& f : w) {
    Mapping().skeleton().ForwardKinematics(f, s);
    for (auto [sh, el, wr] : {std::tuple{kLeftShoulder, kLeftElbow, kLeftWrist},
                              std::tuple{kRightShoulder, kRightElbow, kRightWrist}}) {
      const double flex = ElbowFlexionDeg(s, sh, el, wr);
      EXPECT_GE(flex, 49);
      EXPECT_LE(flex, 111);
      // Forwards: the hand ends up in front of the elbow, as the H1's forearm at elbow 0.
      EXPECT_GT(s.position[wr].x(), s.position[el].x() + 0.05);
    }
  }
}

TEST(StableWindows, FreezingHoldsOneFrameToTheEnd) {
  std::vector<BodyPose> w(20);
  for (size_t f = 0; f < w.size(); ++f) w[f].root = {static_cast<double>(f), 0, 1};
  FreezeFrom(w, 7, 15);
  EXPECT_EQ(w[6].root.x(), 6);
  for (size_t f = 7; f < w.size(); ++f) EXPECT_EQ(w[f].root.x(), 7);
}

}  // namespace
}  // namespace flam::reward_service
