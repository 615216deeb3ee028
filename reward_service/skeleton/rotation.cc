#include "reward_service/skeleton/rotation.h"

#include <algorithm>
#include <cmath>

namespace flam::reward_service {

double RotationAngleBetween(const Mat3& a, const Mat3& b) {
  const double trace = (a.transpose() * b).trace();
  return std::acos(std::clamp((trace - 1) / 2, -1.0, 1.0));
}

Mat3 MinimalRotation(const Vec3& from, const Vec3& to) {
  return Quat::FromTwoVectors(from, to).toRotationMatrix();
}

namespace {
Mat3 Frame(const Vec3& a, const Vec3& b) {
  const Vec3 e0 = Normalized(a);
  Vec3 e1 = b - e0 * b.dot(e0);
  if (e1.norm() < 1e-9) {
    e1 = e0.cross(std::abs(e0.z()) < 0.9 ? Vec3::UnitZ() : Vec3::UnitX());
  }
  e1 = Normalized(e1);
  return FromColumns(e0, e1, e0.cross(e1));
}
}  // namespace

Mat3 FrameFromTwoVectors(const Vec3& a_rest, const Vec3& b_rest, const Vec3& a, const Vec3& b) {
  return Frame(a, b) * Frame(a_rest, b_rest).transpose();
}

Mat3 RotationFrom6D(const Vec3& c0, const Vec3& c1) {
  const Vec3 e0 = Normalized(c0);
  const Vec3 e1 =
      Normalized(c1 - e0 * e0.dot(c1), Normalized(e0.cross(Vec3::UnitZ()), Vec3::UnitY()));
  return FromColumns(e0, e1, e0.cross(e1));
}

}  // namespace flam::reward_service
