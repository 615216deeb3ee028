#include "reward_service/skeleton/rotation.h"

#include <gtest/gtest.h>

#include <numbers>

namespace flam::reward_service {
namespace {

TEST(Rotation, QuaternionRoundTripAndSlerpMidpoint) {
  const Mat3 r = AxisAngle({1, 2, 3}, 1.1);
  EXPECT_NEAR(RotationAngleBetween(MatFromQuat(QuatFromMat(r)), r), 0, 1e-9);
  const Quat a = QuatFromMat(Mat3::Identity()), b = QuatFromMat(RotZ(1.0));
  EXPECT_NEAR(RotationAngleBetween(MatFromQuat(Slerp(a, b, 0.5)), RotZ(0.5)), 0, 1e-9);
}

TEST(Rotation, MinimalRotationAndTwoVectorFrames) {
  const Mat3 m = MinimalRotation({0, 0, -1}, {1, 0, 0});
  const Vec3 v = m * Vec3{0, 0, -1};
  EXPECT_NEAR(v.x(), 1, 1e-12);
  const Mat3 f = FrameFromTwoVectors({1, 0, 0}, {0, 1, 0}, {0, 1, 0}, {-1, 0, 0});
  EXPECT_NEAR(RotationAngleBetween(f, RotZ(std::numbers::pi / 2)), 0, 1e-12);
}

TEST(Rotation, SixDRepresentationRecoversTheRotation) {
  const Mat3 r = AxisAngle({0.3, -1, 0.2}, 2.0);
  EXPECT_NEAR(RotationAngleBetween(RotationFrom6D(r.col(0), r.col(1)), r), 0, 1e-12);
  // A perturbed pair is orthonormalised back onto a rotation.
  const Mat3 q = RotationFrom6D(r.col(0) * 2.0, r.col(1) + r.col(0) * 0.1);
  EXPECT_NEAR(RotationAngleBetween(q, r), 0.0, 0.06);
}

}  // namespace
}  // namespace flam::reward_service
