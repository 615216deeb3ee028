// Motion as read from a mocap file, before retargeting: the file's own joints and their world
// positions per frame, in the file's units and axes. Readers: BVH (bvh.h) and CMU ASF/AMC
// (asf_amc.h).
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "reward_service/skeleton/rotation.h"

namespace flam::reward_service {

struct SourceMotion {
  std::string source;               // file it came from (for messages)
  std::vector<std::string> joints;  // joint names, in file order
  std::vector<int> parents;         // parent index per joint, -1 for the root
  double fps = 0;
  // frames[f][j]: world position of joint j at frame f (file units and axes).
  std::vector<std::vector<Vec3>> frames;

  // Index of a joint by exact name, or -1.
  int Find(const std::string& name) const;
};

// Thrown for malformed mocap files; the message names the file, the line and the problem.
class MocapError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace flam::reward_service
