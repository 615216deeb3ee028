#include "common/segment_file.h"

#include <cmath>
#include <stdexcept>

#include "common/csv.h"
#include "idl/robot_pose.h"

namespace flam::common {

std::vector<std::string> SegmentFilePoseColumns() {
  std::vector<std::string> cols = {"base_x",  "base_y",  "base_z", "base_qw",
                                   "base_qx", "base_qy", "base_qz"};
  for (auto j : msg::kRobotPoseJoints) cols.emplace_back(j);
  return cols;
}

void SegmentFile::Append(uint64_t episode_id, const float* pose_row, double r) {
  pose.insert(pose.end(), pose_row, pose_row + msg::kRobotPoseDim);
  task_reward.push_back(r);
  episode.push_back(episode_id);
  ++rows;
}

std::vector<std::pair<size_t, size_t>> SegmentFile::Episodes() const {
  std::vector<std::pair<size_t, size_t>> out;
  for (size_t r = 0; r < rows; ++r) {
    if (r == 0 || episode[r] != episode[r - 1]) out.emplace_back(r, r);
    out.back().second = r + 1;
  }
  return out;
}

SegmentFile ReadSegmentFile(const std::filesystem::path& path) {
  if (!std::filesystem::exists(path)) {
    throw std::runtime_error("segment file '" + path.string() + "' does not exist");
  }
  const CsvTable t = ReadCsv(path);
  const auto cols = SegmentFilePoseColumns();
  std::vector<int> idx;
  for (const auto& c : cols) {
    const int i = t.Column(c);
    if (i < 0) {
      throw std::runtime_error(
          "segment file '" + path.string() + "' has no column '" + c +
          "' (a segment file needs the robot pose columns of idl/robot_pose.h)");
    }
    idx.push_back(i);
  }
  const int reward_col = t.Column("task_reward");
  const int episode_col = t.Column("episode");
  if (t.rows.empty()) throw std::runtime_error("segment file '" + path.string() + "' has no rows");
  SegmentFile f;
  std::vector<float> row(msg::kRobotPoseDim);
  auto cell = [&](size_t r, int c) {
    return c >= 0 && static_cast<size_t>(c) < t.rows[r].size() ? t.rows[r][static_cast<size_t>(c)]
                                                               : std::nan("");
  };
  for (size_t r = 0; r < t.rows.size(); ++r) {
    const std::string where = "segment file '" + path.string() + "' row " + std::to_string(r + 1);
    for (size_t k = 0; k < idx.size(); ++k) {
      const double v = cell(r, idx[k]);
      if (!std::isfinite(v)) {
        throw std::runtime_error(where + ": column '" + cols[k] + "' is not a finite number");
      }
      row[k] = static_cast<float>(v);
    }
    uint64_t episode = 0;
    if (episode_col >= 0) {
      const double e = cell(r, episode_col);
      if (!(e >= 0 && e < 9.0e15 && e == std::floor(e))) {
        throw std::runtime_error(where + ": column 'episode' is not a non-negative integer");
      }
      episode = static_cast<uint64_t>(e);
    }
    f.Append(episode, row.data(), cell(r, reward_col));
  }
  return f;
}

void WriteSegmentFile(const std::filesystem::path& path, const SegmentFile& f) {
  auto cols = SegmentFilePoseColumns();
  cols.insert(cols.begin(), {"episode", "step", "task_reward"});
  CsvWriter w(path, cols);
  size_t step = 0;
  for (size_t r = 0; r < f.rows; ++r) {
    step = (r == 0 || f.episode[r] != f.episode[r - 1]) ? 0 : step + 1;
    std::vector<double> row = {static_cast<double>(f.episode[r]), static_cast<double>(step),
                               step == 0 ? std::nan("") : f.task_reward[r]};
    for (size_t k = 0; k < msg::kRobotPoseDim; ++k)
      row.push_back(f.pose[r * msg::kRobotPoseDim + k]);
    w.Row(row);
  }
}

}  // namespace flam::common
