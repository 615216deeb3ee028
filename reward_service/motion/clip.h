// A motion clip on the project skeleton: local joint rotations and root position per frame at a
// fixed rate (50 Hz after retargeting, the control rate of the robot).
#pragma once

#include <string>
#include <vector>

#include "reward_service/skeleton/skeleton.h"

namespace flam::reward_service {

inline constexpr double kControlRateHz = 50.0;  // docs/humanoid_bench.md §1: 0.002 s x 10

struct Clip {
  std::string name;   // e.g. "iclone_cmu/002_01"
  std::string trial;  // CMU trial "SS_TT" (same trial in every source folder), "" if unknown
  double fps = kControlRateHz;
  bool mirrored = false;
  std::string motion_type;  // held-out clips: walk, run, sit, reach or other
  std::vector<BodyPose> frames;
};

// Left/right mirror image (reflection y -> -y, joints swapped with their counterparts).
Clip Mirror(const Clip& clip);

// Global rotations and positions of every frame.
std::vector<BodyState> ComputeStates(const Skeleton& skeleton, const Clip& clip);

}  // namespace flam::reward_service
