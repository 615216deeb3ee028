// The motion prior's model file: one self-contained file with the network weights, the
// normalisation statistics, the skeleton and the configuration that produced it.
//
// Layout (little-endian):
//   8 bytes   magic "FLAMPRI\x01"
//   uint64    length L of the JSON header
//   L bytes   JSON header: format version, prior version, network and diffusion config, skeleton
//             height and rest joints, representation size, normalisation mean/std, training
//             record, and the tensor table (name, shape, element offset)
//   float32[] all tensors, concatenated in table order
//   uint64    FNV-1a 64 hash of every byte before it
// Readers check the magic, the header, the sizes and the hash, so a truncated or foreign file gives
// a clear error instead of garbage weights.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "reward_service/prior/prior_config.h"
#include "reward_service/skeleton/skeleton.h"

namespace flam::reward_service {

inline constexpr uint32_t kModelFormatVersion = 1;
// The projection the training data went through (robot_to_human.h ProjectToRobotJoints): "robot"
// (flam-prior-cmu-v1: joints without a robot counterpart reset relative to their parent) or
// "robot-world" (the world-space rule of docs/reward.md).
inline constexpr const char* kProjection = "robot-world";

class ModelFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct NamedTensor {
  std::string name;
  std::vector<int64_t> shape;
  std::vector<float> data;
};

struct PriorModelData {
  std::string version;  // e.g. "flam-prior-cmu-v1"; published with every labelled segment
  NetworkConfig network;
  DiffusionConfig diffusion;
  double skeleton_height = 0;
  std::array<Vec3, kNumJoints> rest{};  // skeleton rest joints (world, T-pose)
  int features = 0;                     // kFeatureDim
  std::string projection;               // kProjection: how the training mocap was projected
  std::vector<float> mean, std;         // per feature
  std::string training_json;            // how it was made (clips, split, steps, losses), as JSON
  std::vector<NamedTensor> tensors;

  Skeleton MakeSkeleton() const { return Skeleton::FromRestPositions(rest, skeleton_height); }
};

// Throws ModelFileError naming the file and what is wrong.
void WriteModelFile(const std::filesystem::path& path, const PriorModelData& model);
PriorModelData ReadModelFile(const std::filesystem::path& path);

}  // namespace flam::reward_service
