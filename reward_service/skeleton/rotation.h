// 3-D rotation maths for the reward service, on Eigen: the vector, matrix and quaternion types are
// Eigen's, and this header adds the few constructions the skeleton and the mapping need.
// Conventions: right-handed frames; rotation matrices act on column vectors (v_world = R v_local);
// quaternions are Eigen's (w, x, y, z), unit length; angles are radians.
//
// Every project target compiles with EIGEN_INITIALIZE_MATRICES_BY_ZERO
// (cmake/FlamDependencies.cmake), so a default-constructed Vec3 or Mat3 is zero (a Mat3 is not the
// identity: say Mat3::Identity()).
#pragma once

#ifndef EIGEN_INITIALIZE_MATRICES_BY_ZERO
#error \
    "reward_service/skeleton/rotation.h needs EIGEN_INITIALIZE_MATRICES_BY_ZERO (cmake/FlamDependencies.cmake)"
#endif

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstddef>

namespace flam::reward_service {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;

// Unit vector along `a`; `fallback` when |a| is (near) zero (Eigen's normalized() would return
// `a`).
inline Vec3 Normalized(const Vec3& a, const Vec3& fallback = Vec3::UnitX()) {
  const double n = a.norm();
  return n > 1e-12 ? Vec3(a / n) : fallback;
}

// N identity matrices (joint rotations at rest).
template <std::size_t N>
std::array<Mat3, N> Identities() {
  std::array<Mat3, N> r;
  r.fill(Mat3::Identity());
  return r;
}

// The matrix whose columns are a, b, c.
inline Mat3 FromColumns(const Vec3& a, const Vec3& b, const Vec3& c) {
  Mat3 r;
  r << a, b, c;
  return r;
}

// Rotation by `angle` about `axis` (normalised here).
inline Mat3 AxisAngle(const Vec3& axis, double angle) {
  return Eigen::AngleAxisd(angle, Normalized(axis)).toRotationMatrix();
}
inline Mat3 RotX(double a) { return AxisAngle(Vec3::UnitX(), a); }
inline Mat3 RotY(double a) { return AxisAngle(Vec3::UnitY(), a); }
inline Mat3 RotZ(double a) { return AxisAngle(Vec3::UnitZ(), a); }

// Angle (rad, in [0, pi]) of the rotation a^T b.
double RotationAngleBetween(const Mat3& a, const Mat3& b);

// The smallest rotation taking `from` onto `to` (any lengths but zero); for opposite vectors, the
// half turn about an axis perpendicular to both.
Mat3 MinimalRotation(const Vec3& from, const Vec3& to);

// Rotation R with R*a_rest = a (primary, exact) and R*b_rest as close as possible to b (secondary):
// an orthonormal frame is built from each pair by Gram-Schmidt.
Mat3 FrameFromTwoVectors(const Vec3& a_rest, const Vec3& b_rest, const Vec3& a, const Vec3& b);

// Nearest rotation to the matrix with columns c0, c1 (the 6-D representation, Zhou et al. 2019):
// Gram-Schmidt on the two columns, the third is their cross product.
Mat3 RotationFrom6D(const Vec3& c0, const Vec3& c1);

// Unit quaternion of a rotation matrix, and back.
inline Quat QuatFromMat(const Mat3& r) { return Quat(r).normalized(); }
inline Mat3 MatFromQuat(const Quat& q) { return q.normalized().toRotationMatrix(); }
// Spherical interpolation on the shorter arc, t in [0, 1].
inline Quat Slerp(const Quat& a, const Quat& b, double t) { return a.slerp(t, b).normalized(); }

}  // namespace flam::reward_service
