#include "reward_service/reward/score_file.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>

#include "common/csv.h"
#include "common/segment_file.h"
#include "tests/reward_service/test_util.h"
#include "tests/reward_service/tiny_prior.h"

namespace flam::reward_service {
namespace {

// --score labels a recorded episode exactly as the reward service labels the segments an actor
// cuts from it: segments of 145 steps, each seeded from (run seed, actor 0, episode, segment
// index), the R_S of a transition being that of the state it reached.
TEST(ScoreFile, ARecordedEpisodeGetsTheServicesLabelsTransitionByTransition) {
  const auto dir = std::filesystem::temp_directory_path();
  common::SegmentFile f;
  std::vector<std::vector<float>> episodes(2);
  const int steps[2] = {200, 30};
  for (int e = 0; e < 2; ++e) {
    for (int r = 0; r <= steps[e]; ++r) {
      std::vector<float> q(msg::kRobotPoseDim, 0.0f);
      q[msg::kPoseBasePos + 2] = 1.0f;
      q[msg::kPoseBaseQuat] = 1.0f;
      q[msg::PoseIndex("left_knee")] = 0.004f * static_cast<float>(r);
      f.Append(static_cast<uint64_t>(7 + e), q.data(), r == 0 ? std::nan("") : 0.5);
      episodes[static_cast<size_t>(e)].insert(episodes[static_cast<size_t>(e)].end(), q.begin(),
                                              q.end());
    }
  }
  common::WriteSegmentFile(dir / "flam_segment.csv", f);
  auto prior = MotionPrior::FromData(testing::TinyPrior());
  SegmentLabeler labeler(*prior, RewardConfig{});
  const uint64_t run_seed = 11;
  const auto out =
      ScoreFile(dir / "flam_segment.csv", dir / "flam_segment_scored", labeler, run_seed);
  ASSERT_EQ(out.scores.size(), 230u);  // transitions, not rows
  const auto table = common::ReadCsv(out.csv);
  ASSERT_EQ(table.rows.size(), 230u);
  EXPECT_EQ(table.Column("r_s"), 5);
  EXPECT_GT(std::filesystem::file_size(out.png), 1000u);

  // The service's labels of the same segments.
  size_t at = 0;
  for (int e = 0; e < 2; ++e) {
    for (int start = 0, k = 0; start < steps[e]; start += 145, ++k) {
      const int n = std::min(145, steps[e] - start);
      SegmentRequest req;
      req.pose = std::span<const float>(episodes[static_cast<size_t>(e)])
                     .subspan(static_cast<size_t>(start) * msg::kRobotPoseDim,
                              static_cast<size_t>(n + 1) * msg::kRobotPoseDim);
      const std::vector<float> rt(static_cast<size_t>(n), 0.5f);
      req.task_reward = rt;
      req.n_steps = n;
      req.seed = SegmentSeed(run_seed, 0, static_cast<uint64_t>(7 + e), static_cast<uint32_t>(k));
      std::vector<SegmentLabels> labels;
      labeler.Label({&req, 1}, labels);
      for (int t = 0; t < n; ++t, ++at) {
        ASSERT_EQ(out.scores[at].r_s, labels[0].stab_reward[static_cast<size_t>(t)]) << at;
        ASSERT_EQ(out.scores[at].similar_joints, labels[0].similar_joints[static_cast<size_t>(t)]);
        EXPECT_EQ(table.rows[at][1], start + t + 1);  // the step reached
        EXPECT_EQ(table.rows[at][0], 7 + e);
      }
    }
  }
}

TEST(ScoreFile, BadInputNamesTheProblem) {
  const auto dir = std::filesystem::temp_directory_path();
  auto prior = MotionPrior::FromData(testing::TinyPrior());
  SegmentLabeler labeler(*prior, RewardConfig{});
  EXPECT_THROW(ScoreFile(dir / "flam_clip.mp4", dir / "x", labeler, 0), std::runtime_error);
  std::ofstream(dir / "flam_bad_segment.csv") << "base_x,base_y\n0,0\n";
  EXPECT_THROW(ScoreFile(dir / "flam_bad_segment.csv", dir / "x", labeler, 0), std::runtime_error);
}

TEST(ScoreFile, AMocapClipIsScoredAtFiftyHertz) {
  FLAM_REQUIRE_SHARED(shared);
  auto prior = MotionPrior::FromData(testing::TinyPrior());
  SegmentLabeler labeler(*prior, RewardConfig{});
  const auto dir = std::filesystem::temp_directory_path();
  // 16_27: 243 frames at 120 fps, the first a synthetic T-pose (MANIFEST.md) -> 2.0 s at 50 Hz.
  const auto out =
      ScoreFile(shared / "mocap/cmu_cgspeed/16_27.bvh", dir / "flam_16_27", labeler, 0);
  EXPECT_EQ(out.scores.size(), 100u);  // 101 states, 100 transitions
  EXPECT_EQ(common::ReadCsv(out.csv).rows.size(), 100u);
}

}  // namespace
}  // namespace flam::reward_service
