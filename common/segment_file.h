// The segment file: recorded robot episodes as CSV, the offline form of what actors publish on
// flam/segments (the robot pose and the task reward). flam-env --write-segments writes it,
// flam-reward --score reads it and labels it exactly as the reward service labels the segments an
// actor cuts from the same episodes.
//
// One header line, then one row per state at the control rate (50 Hz). Columns: `episode` (an id;
// consecutive rows with the same id form one episode, its first row the reset state), `step` (0 at
// the reset state), `task_reward` (R_T of the transition into the row; empty or NaN on an
// episode's first row), then the robot pose in the layout of idl/robot_pose.h: base_x, base_y,
// base_z, base_qw, base_qx, base_qy, base_qz (m, quaternion w first) and the 21 joint names
// (left_hip_yaw, ..., rad). Columns may come in any order; other columns are ignored. `episode`
// and `step` are optional when reading (one episode); a missing pose column is an error.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace flam::common {

// The pose column names, in pose order (idl/robot_pose.h).
std::vector<std::string> SegmentFilePoseColumns();

struct SegmentFile {
  std::vector<float> pose;          // rows x msg::kRobotPoseDim
  std::vector<double> task_reward;  // rows (NaN where absent)
  std::vector<uint64_t> episode;    // rows
  size_t rows = 0;

  // Appends one state.
  void Append(uint64_t episode_id, const float* pose_row, double task_reward_into_row);
  // [first, last) row ranges of the episodes, in file order.
  std::vector<std::pair<size_t, size_t>> Episodes() const;
};

// Throws std::runtime_error naming the file, the row and the missing column or bad value.
SegmentFile ReadSegmentFile(const std::filesystem::path& path);
void WriteSegmentFile(const std::filesystem::path& path, const SegmentFile& file);

}  // namespace flam::common
