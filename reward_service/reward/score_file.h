// Offline scoring (flam-reward --score FILE): the stabilizing reward of every transition of a
// recorded robot segment file (common/segment_file.h; flam-env --write-segments writes one) or of a
// human mocap clip (.bvh, or .amc with its NN.asf beside it), labelled exactly as the reward
// service labels the segments an actor cuts from the same episodes (LabelEpisode: segments of l_s
// steps, actor 0, the episode ids of the file, the run seed), so the reward of a transition is that
// of the state it reached and an episode's first row gets none. Written as CSV and a PNG plot.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include "reward_service/reward/segment_labeler.h"

namespace flam::reward_service {

struct ScoreOutput {
  std::filesystem::path csv;
  std::filesystem::path png;       // empty when no PNG could be drawn (no matplotlib)
  std::vector<FrameScore> scores;  // one per transition, episodes in file order
  std::vector<uint64_t> episode;   // per transition: its episode id
  std::vector<size_t> step;        // per transition: the step of the state it reached
  std::vector<FrameView> views;    // per transition, when the labeler keeps views
  double rewarded_fraction = 0;    // transitions with R_S > 0
};

// Scores `input`, writing `<out_prefix>.csv` (episode, step, time_s, similar_joints, f_s, r_s; one
// row per transition, `step` the state it reached) and `<out_prefix>.png` (drawn with matplotlib,
// common/plot.h; without it a warning and no PNG). `segment_steps` is l_s, `run_seed` the run's
// seed. Throws on unreadable input.
ScoreOutput ScoreFile(const std::filesystem::path& input, const std::filesystem::path& out_prefix,
                      SegmentLabeler& labeler, uint64_t run_seed, int segment_steps = 145);

}  // namespace flam::reward_service
