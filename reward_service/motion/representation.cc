#include "reward_service/motion/representation.h"

#include <cmath>

namespace flam::reward_service {

Canonical CanonicalFrame(const BodyState& first) {
  const Mat3& g = first.global[kPelvis];
  const Vec3 fwd = g.col(0), left = g.col(1);
  const double hx = fwd.x() + left.y(), hy = fwd.y() - left.x();
  Canonical c;
  c.heading = (std::abs(hx) + std::abs(hy) > 1e-9) ? std::atan2(hy, hx) : 0.0;
  c.origin_x = first.position[kPelvis].x();
  c.origin_y = first.position[kPelvis].y();
  return c;
}

void EncodeFrame(const BodyState& s, const Canonical& c, std::span<float> out) {
  const Mat3 r = c.rotation();
  const Vec3 origin{c.origin_x, c.origin_y, 0};
  const Vec3 root = r * (s.position[kPelvis] - origin);
  out[kFeatRootXY] = static_cast<float>(root.x());
  out[kFeatRootXY + 1] = static_cast<float>(root.y());
  for (int j = 0; j < kNumJoints; ++j) {
    const Mat3 g = r * s.global[j];
    float* rot = &out[kFeatRot6D + 6 * j];
    for (int k = 0; k < 3; ++k) {
      rot[k] = static_cast<float>(g(k, 0));
      rot[3 + k] = static_cast<float>(g(k, 1));
    }
    const Vec3 p = r * (s.position[j] - origin);
    float* pos = &out[kFeatPos + 3 * j];
    pos[0] = static_cast<float>(p.x() - root.x());
    pos[1] = static_cast<float>(p.y() - root.y());
    pos[2] = static_cast<float>(p.z());
  }
}

void DecodeFrame(std::span<const float> in, JointPoses& out) {
  for (int j = 0; j < kNumJoints; ++j) {
    const float* rot = &in[kFeatRot6D + 6 * j];
    out.rotation[j] = RotationFrom6D({rot[0], rot[1], rot[2]}, {rot[3], rot[4], rot[5]});
    const float* pos = &in[kFeatPos + 3 * j];
    out.position[j] = {pos[0], pos[1], pos[2]};
  }
}

}  // namespace flam::reward_service
