#include "reward_service/motion/clip.h"

namespace flam::reward_service {

namespace {
// S R S with S = diag(1, -1, 1): the rotation seen in the mirror y -> -y.
Mat3 MirrorRotation(const Mat3& r) {
  Mat3 m = r;
  m(0, 1) = -m(0, 1);
  m(1, 0) = -m(1, 0);
  m(1, 2) = -m(1, 2);
  m(2, 1) = -m(2, 1);
  return m;
}
}  // namespace

Clip Mirror(const Clip& clip) {
  Clip out = clip;
  out.name = clip.name + "~mirror";
  out.mirrored = !clip.mirrored;
  for (size_t f = 0; f < clip.frames.size(); ++f) {
    const BodyPose& src = clip.frames[f];
    BodyPose& dst = out.frames[f];
    dst.root = {src.root.x(), -src.root.y(), src.root.z()};
    for (int j = 0; j < kNumJoints; ++j) dst.local[kMirrorJoint[j]] = MirrorRotation(src.local[j]);
  }
  return out;
}

std::vector<BodyState> ComputeStates(const Skeleton& skeleton, const Clip& clip) {
  std::vector<BodyState> states(clip.frames.size());
  for (size_t f = 0; f < clip.frames.size(); ++f) {
    skeleton.ForwardKinematics(clip.frames[f], states[f]);
  }
  return states;
}

}  // namespace flam::reward_service
