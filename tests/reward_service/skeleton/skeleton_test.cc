#include "reward_service/skeleton/skeleton.h"

#include <gtest/gtest.h>

#include <fstream>

namespace flam::reward_service {
namespace {

TEST(Skeleton, HasTheSmplxBodyJointsInOrderWithTheirParents) {
  // docs/motion_prior.md §3
  const std::array<int, kNumJoints> smplx = {-1, 0, 0, 0, 1,  2,  3,  4,  5,  6,  7,
                                             8,  9, 9, 9, 12, 13, 14, 16, 17, 18, 19};
  EXPECT_EQ(kParents, smplx);
  EXPECT_EQ(kJointNames[0], "pelvis");
  EXPECT_EQ(kJointNames[10], "left_foot");
  EXPECT_EQ(kJointNames[21], "right_wrist");
  EXPECT_EQ(JointIndex("spine3"), 9);
  EXPECT_EQ(JointIndex("tail"), -1);
  for (int j = 0; j < kNumJoints; ++j) EXPECT_EQ(kMirrorJoint[kMirrorJoint[j]], j);
}

TEST(Skeleton, ForwardKinematicsAtRestGivesTheRestPositions) {
  const Skeleton sk = Skeleton::Winter(1.70);
  BodyPose pose;
  pose.root = sk.rest_positions()[kPelvis];
  BodyState s;
  sk.ForwardKinematics(pose, s);
  for (int j = 0; j < kNumJoints; ++j) {
    EXPECT_NEAR((s.position[j] - sk.rest_positions()[j]).norm(), 0, 1e-12) << kJointNames[j];
    EXPECT_NEAR(RotationAngleBetween(s.global[j], Mat3::Identity()), 0, 1e-12);
  }
  // docs/motion_prior.md §4 at H = 1.70: pelvis 0.9945 m, thigh 0.4165 m, upper arm 0.3162 m.
  EXPECT_NEAR(s.position[kPelvis].z(), 0.9945, 1e-4);
  EXPECT_NEAR(sk.BoneLength(kLeftKnee), 0.4165, 1e-4);
  EXPECT_NEAR(sk.BoneLength(kLeftElbow), 0.3162, 1e-4);
  EXPECT_GT(s.position[kLeftWrist].y(), 0.7);  // T-pose: left arm along +y
}

TEST(Skeleton, BoneLengthsScaleWithHeight) {
  const Skeleton a = Skeleton::Winter(1.5), b = Skeleton::Winter(1.8);
  for (int j = 1; j < kNumJoints; ++j) {
    EXPECT_NEAR(b.BoneLength(j) / a.BoneLength(j), 1.8 / 1.5, 1e-12) << kJointNames[j];
  }
  EXPECT_THROW(Skeleton::Winter(0.1), std::invalid_argument);
}

TEST(Skeleton, ForwardKinematicsRotatesChildrenAboutTheParentJoint) {
  const Skeleton sk = Skeleton::Winter(1.70);
  BodyPose pose;
  pose.local[kLeftKnee] = RotY(std::numbers::pi / 2);  // flex the knee 90 deg
  BodyState s;
  sk.ForwardKinematics(pose, s);
  const Vec3 shank = s.position[kLeftAnkle] - s.position[kLeftKnee];
  EXPECT_NEAR(shank.x(), -sk.BoneLength(kLeftAnkle), 1e-9);  // shank now points backwards
  EXPECT_NEAR(shank.z(), 0, 1e-9);
}

TEST(Skeleton, ReadsRestJointsFromAFileAndNamesProblems) {
  const auto dir = std::filesystem::temp_directory_path();
  const auto good = dir / "flam_rest_good.txt";
  {
    // SMPL-X native frame (x left, y up, z forward), the Winter skeleton at 1.70 m.
    std::ofstream out(good);
    const Skeleton w = Skeleton::Winter(1.70);
    for (int j = 0; j < kNumJoints; ++j) {
      const Vec3 p = w.rest_positions()[j];
      out << kJointNames[j] << " " << p.y() << " " << p.z() << " " << p.x() << "\n";
    }
  }
  const Skeleton s = Skeleton::FromRestJointsFile(good);
  EXPECT_NEAR(s.height(), 1.70, 0.02);
  EXPECT_NEAR(s.BoneLength(kLeftKnee), Skeleton::Winter(1.70).BoneLength(kLeftKnee), 1e-9);

  const auto bad = dir / "flam_rest_bad.txt";
  {
    std::ofstream out(bad);
    out << "pelvis 0 1 0\nelbow_of_doom 0 0 0\n";
  }
  try {
    Skeleton::FromRestJointsFile(bad);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("elbow_of_doom"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace flam::reward_service
