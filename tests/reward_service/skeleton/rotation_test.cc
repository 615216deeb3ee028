#include "reward_service/skeleton/rotation.h"

#include <gtest/gtest.h>

#include <numbers>
#include <utility>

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

TEST(Rotation, MinimalRotationTakesAnyLengthsAndOppositeVectors) {
  for (const auto& [from, to] :
       {std::pair<Vec3, Vec3>{{0, 0, 2}, {3, 0, 0}}, std::pair<Vec3, Vec3>{{0, 0, 1}, {0, 0, -1}},
        std::pair<Vec3, Vec3>{{1, 2, 3}, {-2, -4, -6}}}) {
    const Mat3 m = MinimalRotation(from, to);
    EXPECT_NEAR((m * from.normalized() - to.normalized()).norm(), 0, 1e-12);
    EXPECT_NEAR((m.transpose() * m - Mat3::Identity()).norm(), 0, 1e-12);  // a rotation
    EXPECT_NEAR(m.determinant(), 1, 1e-12);
  }
}

TEST(Rotation, DefaultsAreZeroAndIdentitiesAreSpelledOut) {
  // EIGEN_INITIALIZE_MATRICES_BY_ZERO (rotation.h): a default vector or matrix is zero, never
  // the identity and never uninitialised.
  const Vec3 v;
  const Mat3 m;
  EXPECT_EQ(v, Vec3::Zero());
  EXPECT_EQ(m, Mat3::Zero());
  for (const Mat3& r : Identities<4>()) EXPECT_EQ(r, Mat3::Identity());
  EXPECT_EQ(Normalized(Vec3::Zero(), Vec3::UnitY()), Vec3::UnitY());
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
