// CMU ASF/AMC reader. The ASF gives each bone a direction and length in the global rest frame and
// an `axis` (Euler angles of the bone's local frame, order as written, e.g. XYZ means C = Rz * Ry *
// Rx); the AMC gives per-frame dof values. A bone's rotation in the global rest frame is C M C^-1
// with M composed from its dofs like C; world rotation accumulates from the root, and a bone's end
// is its start plus the rotated direction * length. The position reported for a bone is its start
// (the joint at which it rotates), as in the BVH conversions of the same data.
#pragma once

#include <filesystem>

#include "reward_service/motion/source_motion.h"

namespace flam::reward_service {

// Reads `asf` (skeleton) and `amc` (motion, `fps` frames per second; CMU: 120). Throws MocapError.
SourceMotion ReadAsfAmc(const std::filesystem::path& asf, const std::filesystem::path& amc,
                        double fps = 120.0);

}  // namespace flam::reward_service
