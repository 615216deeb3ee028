// The per-frame motion representation the prior works on (200 numbers per frame), always in the
// canonical frame of a window: z up, the pelvis of the window's first frame above the origin and
// facing +x. Per frame:
//   [0, 2)     pelvis x, y in the canonical frame (m)
//   [2, 134)   world rotation of each of the 22 joints in 6-D (first two columns of R, column 0
//              then column 1; Zhou et al. 2019), canonical frame
//   [134, 200) position of each joint (m): x, y relative to the pelvis of the same frame, z
//              absolute (height above the floor), canonical axes; as RoHM's local_positions
//              (docs/motion_prior.md §2)
// Velocities are not stored: the prior sees whole windows and infers them.
#pragma once

#include <array>
#include <span>
#include <vector>

#include "reward_service/skeleton/skeleton.h"

namespace flam::reward_service {

inline constexpr int kFeatureDim = 200;
inline constexpr int kFeatRootXY = 0;
inline constexpr int kFeatRot6D = 2;
inline constexpr int kFeatPos = kFeatRot6D + 6 * kNumJoints;  // 134
static_assert(kFeatPos + 3 * kNumJoints == kFeatureDim);

// Rigid transform to a window's canonical frame: p' = Rz(-heading) (p - (origin_x, origin_y, 0)).
struct Canonical {
  double heading = 0;  // rad, about z
  double origin_x = 0, origin_y = 0;
  Mat3 rotation() const { return RotZ(-heading); }
};

// The canonical frame of a window whose first frame is `first`. The heading combines the pelvis
// forward axis and its left axis (turned by -90 deg), both projected on the floor, so it stays
// defined when the body lies on its back, front or side.
Canonical CanonicalFrame(const BodyState& first);

// Writes frame `state` in the canonical frame `c` into `out` (kFeatureDim floats).
void EncodeFrame(const BodyState& state, const Canonical& c, std::span<float> out);

// A decoded frame, in the canonical frame: rotations are re-orthonormalised from their 6-D form,
// positions are as stored (pelvis-relative x, y; absolute z).
struct JointPoses {
  std::array<Mat3, kNumJoints> rotation = Identities<kNumJoints>();
  std::array<Vec3, kNumJoints> position;
};
void DecodeFrame(std::span<const float> in, JointPoses& out);

}  // namespace flam::reward_service
