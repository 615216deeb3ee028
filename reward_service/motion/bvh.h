// BVH reader (Biovision hierarchy): HIERARCHY with OFFSET/CHANNELS per joint, End Sites, MOTION
// with "Frames:" and "Frame Time:". Rotation channels are Euler angles in degrees, composed in the
// order they are listed (R = R_first * R_second * R_third, intrinsic); position channels add to the
// OFFSET. Any channel order and any rig is accepted.
#pragma once

#include <filesystem>

#include "reward_service/motion/source_motion.h"

namespace flam::reward_service {

// Reads a BVH file and computes world positions of every joint per frame. Throws MocapError.
SourceMotion ReadBvh(const std::filesystem::path& path);

}  // namespace flam::reward_service
