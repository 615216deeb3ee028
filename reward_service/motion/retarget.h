// Retargeting mocap onto the project skeleton (skeleton.h). Only joint *positions* of the source
// are used, so any rig works once it has a joint-name table: the source joints give the 22 SMPL-X
// joint positions (directly, or interpolated between two joints), each bone's world rotation is
// solved from the direction to its child plus a second direction that fixes its twist (knee and
// elbow bending planes, the shoulder line for the spine, the parent's frame otherwise), and the
// result is re-posed with the project skeleton's own bone lengths. The root is scaled by the ratio
// of leg lengths and the floor is re-estimated from the feet. Frames are resampled to 50 Hz.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "reward_service/motion/clip.h"
#include "reward_service/motion/source_motion.h"

namespace flam::reward_service {

// Where one SMPL-X joint is in a source rig: lerp(position(a), position(b), t).
struct JointSource {
  std::string_view a;
  std::string_view b;  // empty: joint a itself
  double t = 0;
};

// A source rig: how to find the 22 joints, and its units. The up axis is detected per file (the
// head is above the pelvis on average), so y-up and z-up files of one rig both work.
struct RigTable {
  std::string_view name;
  double metres_per_unit;
  bool drop_first_frame;  // cgspeed: frame 0 is a synthetic T-pose
  // How far forward this rig's upper body leans compared with CMU's own skeleton (ASF/AMC) in the
  // same trial, on average (deg); Retarget turns the upper body back by it about the hip line.
  // Measured on the trials present in both (docs/reward.md, "Rigs").
  double thorax_lean_deg;
  std::array<JointSource, kNumJoints> joints;
};

// Every rig the project knows: "cgspeed" (CMU BVH, MotionBuilder names), "iclone_cc" (Reallusion
// CC_Base retarget), "cmu_asf" (CMU ASF/AMC bones).
const std::vector<RigTable>& KnownRigs();
// The rig whose joint names all appear in `motion`, or nullptr.
const RigTable* DetectRig(const SourceMotion& motion);

// CMU trial id "SS_TT" from a file name such as "002_01.bvh", "16_27.bvh", "01_01.amc"; "" if the
// name does not look like one.
std::string TrialFromFileName(std::string_view stem);

// Retargets `motion` (rig `rig`) onto `skeleton` at kControlRateHz. Throws MocapError when the
// rig's joints are missing or the motion is too short (< 2 frames).
Clip Retarget(const SourceMotion& motion, const RigTable& rig, const Skeleton& skeleton);

// Reads a BVH or an AMC (its ASF is NN.asf in the same folder) and retargets it with the detected
// rig. Throws MocapError naming the file when no rig table matches.
Clip LoadClip(const std::filesystem::path& path, const Skeleton& skeleton);

}  // namespace flam::reward_service
