#include "reward_service/reward/score_file.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "common/csv.h"
#include "common/log.h"
#include "common/plot.h"
#include "common/segment_file.h"
#include "reward_service/motion/retarget.h"

namespace flam::reward_service {

ScoreOutput ScoreFile(const std::filesystem::path& input, const std::filesystem::path& out_prefix,
                      SegmentLabeler& labeler, uint64_t run_seed, int segment_steps) {
  std::string ext = input.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
  ScoreOutput out;
  std::string what;
  EpisodeLabels labels;
  auto collect = [&](uint64_t episode) {
    for (size_t t = 0; t < labels.stab_reward.size(); ++t) {
      out.scores.push_back({labels.similar_joints[t], labels.f_s[t], labels.stab_reward[t]});
      out.episode.push_back(episode);
      out.step.push_back(t + 1);
    }
    out.views.insert(out.views.end(), labels.views.begin(), labels.views.end());
  };
  const TaskRewardParams params;  // R_S only: Eq. 7's bonus is not written
  if (ext == ".csv") {
    const common::SegmentFile f = common::ReadSegmentFile(input);
    for (const auto& [first, last] : f.Episodes()) {
      if (last - first < 2) continue;  // a reset state alone has no transition
      std::vector<float> rt;
      for (size_t r = first + 1; r < last; ++r) {
        rt.push_back(std::isfinite(f.task_reward[r]) ? static_cast<float>(f.task_reward[r]) : 0.0f);
      }
      const std::span<const float> poses(&f.pose[first * msg::kRobotPoseDim],
                                         (last - first) * msg::kRobotPoseDim);
      LabelEpisode(labeler, poses, {}, rt, params, run_seed, 0, f.episode[first], segment_steps,
                   labels);
      collect(f.episode[first]);
    }
    what = "robot segments";
  } else if (ext == ".bvh" || ext == ".amc") {
    Clip clip = LoadClip(input, labeler.skeleton());
    // The prior's domain: human motion projected onto what the robot can do.
    for (auto& fr : clip.frames) ProjectToRobotJoints(labeler.skeleton(), fr);
    const auto states = ComputeStates(labeler.skeleton(), clip);
    if (states.size() < 2) throw std::runtime_error(input.string() + ": fewer than 2 frames");
    const std::vector<float> rt(states.size() - 1, 0.0f);
    LabelEpisode(labeler, {}, states, rt, params, run_seed, 0, 0, segment_steps, labels);
    collect(0);
    what = "human clip (retargeted, 50 Hz)";
  } else {
    throw std::runtime_error("cannot score '" + input.string() +
                             "': expected a .bvh or .amc mocap clip or a .csv segment file");
  }
  out.csv = out_prefix.string() + ".csv";
  out.png = out_prefix.string() + ".png";
  common::CsvWriter csv(out.csv, {"episode", "step", "time_s", "similar_joints", "f_s", "r_s"});
  common::Series rs{.label = "R_S (Eq. 5)"}, fs{.label = "F_S (Eq. 3)"};
  int64_t rewarded = 0;
  for (size_t f = 0; f < out.scores.size(); ++f) {
    const auto& s = out.scores[f];
    const double t = static_cast<double>(f + 1) / kControlRateHz;  // across episodes, for the plot
    csv.Row({static_cast<double>(out.episode[f]), static_cast<double>(out.step[f]),
             static_cast<double>(out.step[f]) / kControlRateHz,
             static_cast<double>(s.similar_joints), s.f_s, s.r_s});
    fs.x.push_back(t);
    fs.y.push_back(s.f_s);
    rs.x.push_back(t);
    rs.y.push_back(s.r_s);
    rewarded += s.r_s > 0;
  }
  out.rewarded_fraction =
      out.scores.empty() ? 0
                         : static_cast<double>(rewarded) / static_cast<double>(out.scores.size());
  common::Figure fig;
  fig.set_title("Stabilizing reward: " + input.filename().string() + " (" + what + ")");
  auto& p = fig.panel();
  p.x_label = "time (s)";
  p.y_label = "reward";
  p.y_range.min = 0;
  p.series = {fs, rs};
  p.ref_lines.push_back({.label = "t_s", .y = labeler.config().similarity_threshold});
  try {
    common::SavePng(fig, out.png, 1000, 500);
  } catch (const common::PlotUnavailable& e) {
    spdlog::warn("{}", e.what());  // the CSV holds the same numbers
    out.png.clear();
  }
  return out;
}

}  // namespace flam::reward_service
