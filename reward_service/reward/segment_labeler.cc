#include "reward_service/reward/segment_labeler.h"

#include <algorithm>
#include <stdexcept>

#include "common/seed.h"

namespace flam::reward_service {

uint64_t SegmentSeed(uint64_t run_seed, uint32_t actor_id, uint64_t episode_id,
                     uint32_t segment_index) {
  return common::DeriveSeed(run_seed, {actor_id, episode_id, segment_index});
}

namespace {
std::vector<BodyState> MapRows(const RobotToHuman& mapping, std::span<const float> rows) {
  const size_t n = rows.size() / msg::kRobotPoseDim;
  std::vector<BodyState> states(n);
  BodyPose pose;
  for (size_t r = 0; r < n; ++r) {
    mapping.Map(rows.subspan(r * msg::kRobotPoseDim, msg::kRobotPoseDim), pose, states[r]);
  }
  return states;
}
}  // namespace

SegmentLabeler::SegmentLabeler(MotionPrior& prior, const RewardConfig& config, int max_batch)
    : prior_(prior),
      scorer_(prior, config),
      mapping_(prior.skeleton(), MappingOptions{config.official_quirks}),
      max_batch_(max_batch) {}

void SegmentLabeler::RunJobs(const std::vector<std::vector<BodyState>>& states,
                             const std::vector<Job>& jobs, const std::vector<uint64_t>& seeds,
                             std::vector<std::vector<FrameScore>>& per_row,
                             std::vector<std::vector<FrameView>>* views_per_row) {
  std::vector<std::vector<BodyState>> windows;
  std::vector<std::vector<FrameScore>> scores;
  std::vector<std::vector<FrameView>> views;
  for (size_t at = 0; at < jobs.size(); at += static_cast<size_t>(max_batch_)) {
    const size_t n = std::min(jobs.size() - at, static_cast<size_t>(max_batch_));
    windows.resize(n);
    for (size_t i = 0; i < n; ++i) {
      const Job& job = jobs[at + i];
      const auto& s = states[job.owner];
      windows[i].assign(s.begin() + job.span.start, s.begin() + job.span.start + job.span.length);
    }
    scorer_.Score(windows, std::span<const uint64_t>(&seeds[at], n), scores,
                  views_per_row != nullptr ? &views : nullptr);
    for (size_t i = 0; i < n; ++i) {
      const Job& job = jobs[at + i];
      for (int f = job.span.first_scored; f < job.span.start + job.span.length; ++f) {
        const auto in_window = static_cast<size_t>(f - job.span.start);
        per_row[job.owner][static_cast<size_t>(f)] = scores[i][in_window];
        if (views_per_row != nullptr) {
          (*views_per_row)[job.owner][static_cast<size_t>(f)] = views[i][in_window];
        }
      }
    }
  }
}

void SegmentLabeler::Label(std::span<const SegmentRequest> requests,
                           std::vector<SegmentLabels>& out) {
  const int window = prior_.frames();
  std::vector<std::vector<BodyState>> states(requests.size());
  std::vector<std::vector<FrameScore>> per_row(requests.size());
  std::vector<std::vector<FrameView>> views_per_row(keep_views_ ? requests.size() : 0);
  std::vector<Job> jobs;
  std::vector<uint64_t> seeds;
  for (size_t i = 0; i < requests.size(); ++i) {
    const auto& r = requests[i];
    const size_t rows = static_cast<size_t>(r.n_steps) + 1;
    const bool sizes_ok =
        r.pose.empty() ? r.states.size() == rows : r.pose.size() == rows * msg::kRobotPoseDim;
    if (r.n_steps < 1 || !sizes_ok || r.task_reward.size() != static_cast<size_t>(r.n_steps)) {
      throw std::invalid_argument("SegmentLabeler: segment sizes do not match n_steps");
    }
    states[i] = r.pose.empty() ? std::vector<BodyState>(r.states.begin(), r.states.end())
                               : MapRows(mapping_, r.pose);
    per_row[i].resize(rows);
    if (keep_views_) views_per_row[i].resize(rows);
    // Rows 1..n need scores; a short segment is one window over rows 0..n.
    const int begin = r.n_steps + 1 <= window ? 0 : 1;
    int k = 0;
    for (const auto& span : TileWindows(begin, r.n_steps + 1, window)) {
      jobs.push_back({i, span});
      seeds.push_back(common::DeriveSeed(r.seed, {static_cast<uint64_t>(k++)}));
    }
  }
  RunJobs(states, jobs, seeds, per_row, keep_views_ ? &views_per_row : nullptr);
  out.resize(requests.size());
  for (size_t i = 0; i < requests.size(); ++i) {
    const auto& r = requests[i];
    auto& o = out[i];
    const size_t n = static_cast<size_t>(r.n_steps);
    o.stab_reward.resize(n);
    o.reward.resize(n);
    o.similar_joints.resize(n);
    o.f_s.resize(n);
    if (keep_views_) {
      o.views.assign(views_per_row[i].begin() + 1, views_per_row[i].end());
    } else {
      o.views.clear();
    }
    for (size_t t = 0; t < n; ++t) {
      const FrameScore& s = per_row[i][t + 1];  // the state transition t reached
      o.stab_reward[t] = s.r_s;
      o.f_s[t] = s.f_s;
      o.similar_joints[t] = static_cast<uint8_t>(s.similar_joints);
      o.reward[t] = static_cast<float>(CombinedReward(r.task_reward[t], r.params, s.r_s));
    }
  }
}

void LabelEpisode(SegmentLabeler& labeler, std::span<const float> poses,
                  std::span<const BodyState> states, std::span<const float> task_reward,
                  const TaskRewardParams& params, uint64_t run_seed, uint32_t actor_id,
                  uint64_t episode_id, int segment_steps, EpisodeLabels& out) {
  constexpr size_t kDim = msg::kRobotPoseDim;
  const auto steps = static_cast<int>(task_reward.size());
  const size_t rows = task_reward.size() + 1;
  if ((poses.empty() ? states.size() : poses.size() / kDim) != rows || poses.size() % kDim != 0 ||
      segment_steps < 1) {
    throw std::invalid_argument("LabelEpisode: poses or states, task rewards and steps disagree");
  }
  std::vector<SegmentRequest> requests;
  for (int start = 0, k = 0; start < steps; start += segment_steps, ++k) {
    const int n = std::min(segment_steps, steps - start);
    SegmentRequest& r = requests.emplace_back();
    const auto first = static_cast<size_t>(start), count = static_cast<size_t>(n + 1);
    if (poses.empty()) {
      r.states = states.subspan(first, count);
    } else {
      r.pose = poses.subspan(first * kDim, count * kDim);
    }
    r.task_reward = task_reward.subspan(first, static_cast<size_t>(n));
    r.n_steps = n;
    r.params = params;
    r.seed = SegmentSeed(run_seed, actor_id, episode_id, static_cast<uint32_t>(k));
  }
  std::vector<SegmentLabels> labels;
  labeler.Label(requests, labels);
  out.stab_reward.clear();
  out.reward.clear();
  out.f_s.clear();
  out.similar_joints.clear();
  out.views.clear();
  for (const auto& l : labels) {
    out.views.insert(out.views.end(), l.views.begin(), l.views.end());
    out.stab_reward.insert(out.stab_reward.end(), l.stab_reward.begin(), l.stab_reward.end());
    out.reward.insert(out.reward.end(), l.reward.begin(), l.reward.end());
    out.f_s.insert(out.f_s.end(), l.f_s.begin(), l.f_s.end());
    out.similar_joints.insert(out.similar_joints.end(), l.similar_joints.begin(),
                              l.similar_joints.end());
  }
}

}  // namespace flam::reward_service
