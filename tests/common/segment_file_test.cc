#include "common/segment_file.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "common/csv.h"
#include "idl/robot_pose.h"

namespace flam::common {
namespace {

std::vector<float> Pose(float knee) {
  std::vector<float> q(msg::kRobotPoseDim, 0.0f);
  q[msg::kPoseBasePos + 2] = 1.0f;
  q[msg::kPoseBaseQuat] = 1.0f;
  q[msg::PoseIndex("left_knee")] = knee;
  return q;
}

TEST(SegmentFile, EpisodesRoundTripWithTheirStepsAndRewards) {
  const auto path = std::filesystem::temp_directory_path() / "flam_segment_file.csv";
  SegmentFile f;
  for (uint64_t e : {4u, 9u}) {
    for (int r = 0; r < 5; ++r) f.Append(e, Pose(0.1f * r).data(), r == 0 ? std::nan("") : 0.5 * r);
  }
  WriteSegmentFile(path, f);
  const SegmentFile g = ReadSegmentFile(path);
  ASSERT_EQ(g.rows, 10u);
  const auto episodes = g.Episodes();
  ASSERT_EQ(episodes.size(), 2u);
  EXPECT_EQ(episodes[1], (std::pair<size_t, size_t>{5, 10}));
  EXPECT_EQ(g.episode[7], 9u);
  EXPECT_TRUE(std::isnan(g.task_reward[5]));  // an episode's first row has no transition into it
  EXPECT_DOUBLE_EQ(g.task_reward[8], 1.5);
  EXPECT_FLOAT_EQ(g.pose[9 * msg::kRobotPoseDim + msg::PoseIndex("left_knee")], 0.4f);
  const auto columns = ReadCsv(path).columns;
  ASSERT_GE(columns.size(), 3u);
  EXPECT_EQ(columns[1], "step");
}

TEST(SegmentFile, BadFilesNameTheProblem) {
  const auto dir = std::filesystem::temp_directory_path();
  auto message = [](const std::filesystem::path& p) {
    try {
      ReadSegmentFile(p);
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  std::ofstream(dir / "flam_bad_segment.csv") << "base_x,base_y\n0,0\n";
  EXPECT_NE(message(dir / "flam_bad_segment.csv").find("no column 'base_z'"), std::string::npos);
  EXPECT_NE(message(dir / "flam_missing_segment.csv").find("does not exist"), std::string::npos);
  // A non-finite pose value and a bad episode id name the row.
  auto cols = SegmentFilePoseColumns();
  std::string header = "episode", row_ok = "0", row_bad = "0";
  for (const auto& c : cols) {
    header += "," + c;
    row_ok += ",0";
    row_bad += c == "left_knee" ? ",nan" : ",0";
  }
  std::ofstream(dir / "flam_nan_segment.csv") << header << "\n"
                                              << row_ok << "\n"
                                              << row_bad << "\n";
  const auto m = message(dir / "flam_nan_segment.csv");
  EXPECT_NE(m.find("row 2: column 'left_knee'"), std::string::npos) << m;
  std::ofstream(dir / "flam_episode_segment.csv") << header << "\n"
                                                  << "-1" << row_ok.substr(1) << "\n";
  EXPECT_NE(message(dir / "flam_episode_segment.csv").find("'episode'"), std::string::npos);
}

}  // namespace
}  // namespace flam::common
