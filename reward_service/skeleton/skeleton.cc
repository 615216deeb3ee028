#include "reward_service/skeleton/skeleton.h"

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace flam::reward_service {

int JointIndex(std::string_view name) {
  for (int j = 0; j < kNumJoints; ++j) {
    if (kJointNames[j] == name) return j;
  }
  return -1;
}

Skeleton Skeleton::Winter(double height_m) {
  if (!(height_m >= 0.5 && height_m <= 2.5)) {
    throw std::invalid_argument("skeleton height " + std::to_string(height_m) +
                                " m is out of range; allowed is [0.5, 2.5]");
  }
  // Global rest positions as fractions of the height H (docs/motion_prior.md §4), axes converted
  // from SMPL-X native (x left, y up, z forward) to (x forward, y left, z up).
  // clang-format off
  static constexpr double kFrac[kNumJoints][3] = {
      {0, 0, 0.585},                                   // pelvis: hip height + 0.055H
      {0, 0.037, 0.530},     {0, -0.037, 0.530},       // hips: Winter 0.530H
      {0, 0, 0.630},                                   // spine1
      {0, 0.037, 0.285},     {0, -0.037, 0.285},       // knees: Winter 0.285H
      {0, 0, 0.700},                                   // spine2
      {0, 0.037, 0.039},     {0, -0.037, 0.039},       // ankles: Winter 0.039H
      {0, 0, 0.730},                                   // spine3
      {0.070, 0.037, 0.013}, {0.070, -0.037, 0.013},   // toe bases
      {0, 0, 0.832},                                   // neck
      {0, 0.028, 0.785},     {0, -0.028, 0.785},       // collars
      {0, 0, 0.920},                                   // head
      {0, 0.093, 0.818},     {0, -0.093, 0.818},       // shoulders: Winter 0.818H
      {0, 0.279, 0.818},     {0, -0.279, 0.818},       // elbows: upper arm 0.186H
      {0, 0.425, 0.818},     {0, -0.425, 0.818}};      // wrists: forearm 0.146H
  // clang-format on
  std::array<Vec3, kNumJoints> rest;
  for (int j = 0; j < kNumJoints; ++j) {
    rest[j] = Vec3{kFrac[j][0], kFrac[j][1], kFrac[j][2]} * height_m;
  }
  return FromRestPositions(rest, height_m);
}

Skeleton Skeleton::FromRestPositions(const std::array<Vec3, kNumJoints>& rest, double height_m) {
  Skeleton s;
  s.height_ = height_m;
  s.rest_ = rest;
  for (int j = 0; j < kNumJoints; ++j) {
    s.offset_[j] = kParents[j] < 0 ? Vec3{} : rest[j] - rest[kParents[j]];
  }
  return s;
}

Skeleton Skeleton::FromRestJointsFile(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open rest joints file '" + path.string() + "'");
  std::array<Vec3, kNumJoints> rest{};
  std::array<bool, kNumJoints> seen{};
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    std::string name;
    double x, y, z;
    if (!(ls >> name >> x >> y >> z)) {
      throw std::runtime_error(path.string() + ":" + std::to_string(line_no) +
                               ": expected 'joint_name x y z'");
    }
    const int j = JointIndex(name);
    if (j < 0) {
      throw std::runtime_error(path.string() + ":" + std::to_string(line_no) +
                               ": unknown SMPL-X body joint '" + name + "'");
    }
    rest[j] = Vec3{z, x, y};  // SMPL-X native (x left, y up, z forward) -> (forward, left, up)
    seen[j] = true;
  }
  for (int j = 0; j < kNumJoints; ++j) {
    if (!seen[j]) {
      throw std::runtime_error(path.string() + ": joint '" + std::string(kJointNames[j]) +
                               "' is missing");
    }
  }
  // Height estimate: head joint is at 0.920H in Winter's proportions; floor below the toes.
  double min_z = rest[0].z();
  for (const auto& p : rest) min_z = std::min(min_z, p.z());
  const double head_above_toe = rest[kHead].z() - min_z;
  const double height = head_above_toe / (0.920 - 0.013);
  if (!(height > 0.5 && height < 2.5)) {
    throw std::runtime_error(path.string() + ": implausible body height " + std::to_string(height) +
                             " m (head above toes " + std::to_string(head_above_toe) +
                             " m); are the units metres?");
  }
  const Vec3 shift{-rest[0].x(), -rest[0].y(), 0.013 * height - min_z};
  for (auto& p : rest) p += shift;
  return FromRestPositions(rest, height);
}

void Skeleton::ForwardKinematics(const BodyPose& pose, BodyState& out) const {
  out.global[0] = pose.local[0];
  out.position[0] = pose.root;
  for (int j = 1; j < kNumJoints; ++j) {
    const int p = kParents[j];
    out.global[j] = out.global[p] * pose.local[j];
    out.position[j] = out.position[p] + out.global[p] * offset_[j];
  }
}

void Skeleton::LocalFromGlobal(const std::array<Mat3, kNumJoints>& global,
                               std::array<Mat3, kNumJoints>& local) {
  local[0] = global[0];
  for (int j = 1; j < kNumJoints; ++j) local[j] = global[kParents[j]].transpose() * global[j];
}

}  // namespace flam::reward_service
