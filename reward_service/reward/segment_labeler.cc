#include "reward_service/reward/segment_labeler.h"

#include <stdexcept>

#include "common/seed.h"

namespace flam::reward {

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
    : prior_(prior), scorer_(prior, config), mapping_(prior.skeleton()), max_batch_(max_batch) {}

void SegmentLabeler::RunJobs(const std::vector<std::vector<BodyState>>& states,
                             const std::vector<Job>& jobs, const std::vector<uint64_t>& seeds,
                             std::vector<std::vector<FrameScore>>& per_row) {
  std::vector<std::vector<BodyState>> windows;
  std::vector<std::vector<FrameScore>> scores;
  for (size_t at = 0; at < jobs.size(); at += static_cast<size_t>(max_batch_)) {
    const size_t n = std::min(jobs.size() - at, static_cast<size_t>(max_batch_));
    windows.resize(n);
    for (size_t i = 0; i < n; ++i) {
      const Job& job = jobs[at + i];
      const auto& s = states[job.owner];
      windows[i].assign(s.begin() + job.span.start, s.begin() + job.span.start + job.span.length);
    }
    scorer_.Score(windows, std::span<const uint64_t>(&seeds[at], n), scores);
    for (size_t i = 0; i < n; ++i) {
      const Job& job = jobs[at + i];
      for (int f = job.span.first_scored; f < job.span.start + job.span.length; ++f) {
        per_row[job.owner][static_cast<size_t>(f)] =
            scores[i][static_cast<size_t>(f - job.span.start)];
      }
    }
  }
}

void SegmentLabeler::Label(std::span<const SegmentRequest> requests,
                           std::vector<SegmentLabels>& out) {
  const int window = prior_.frames();
  std::vector<std::vector<BodyState>> states(requests.size());
  std::vector<std::vector<FrameScore>> per_row(requests.size());
  std::vector<Job> jobs;
  std::vector<uint64_t> seeds;
  for (size_t i = 0; i < requests.size(); ++i) {
    const auto& r = requests[i];
    const size_t rows = static_cast<size_t>(r.n_steps) + 1;
    if (r.n_steps < 1 || r.pose.size() != rows * msg::kRobotPoseDim ||
        r.task_reward.size() != static_cast<size_t>(r.n_steps)) {
      throw std::invalid_argument("SegmentLabeler: segment sizes do not match n_steps");
    }
    states[i] = MapRows(mapping_, r.pose);
    per_row[i].resize(rows);
    // Rows 1..n need scores; a short segment is one window over rows 0..n.
    const int begin = r.n_steps + 1 <= window ? 0 : 1;
    int k = 0;
    for (const auto& span : TileWindows(begin, r.n_steps + 1, window)) {
      jobs.push_back({i, span});
      seeds.push_back(common::DeriveSeed(r.seed, {static_cast<uint64_t>(k++)}));
    }
  }
  RunJobs(states, jobs, seeds, per_row);
  out.resize(requests.size());
  for (size_t i = 0; i < requests.size(); ++i) {
    const auto& r = requests[i];
    auto& o = out[i];
    const size_t n = static_cast<size_t>(r.n_steps);
    o.stab_reward.resize(n);
    o.reward.resize(n);
    o.similar_joints.resize(n);
    o.f_s.resize(n);
    for (size_t t = 0; t < n; ++t) {
      const FrameScore& s = per_row[i][t + 1];  // the state transition t reached
      o.stab_reward[t] = s.r_s;
      o.f_s[t] = s.f_s;
      o.similar_joints[t] = static_cast<uint8_t>(s.similar_joints);
      o.reward[t] = static_cast<float>(CombinedReward(r.task_reward[t], r.params, s.r_s));
    }
  }
}

std::vector<FrameScore> SegmentLabeler::ScoreStates(const std::vector<BodyState>& s,
                                                    uint64_t seed) {
  std::vector<std::vector<BodyState>> states = {s};
  std::vector<std::vector<FrameScore>> per_row(1, std::vector<FrameScore>(s.size()));
  std::vector<Job> jobs;
  std::vector<uint64_t> seeds;
  int k = 0;
  for (const auto& span : TileWindows(0, static_cast<int>(s.size()), prior_.frames())) {
    jobs.push_back({0, span});
    seeds.push_back(common::DeriveSeed(seed, {static_cast<uint64_t>(k++)}));
  }
  RunJobs(states, jobs, seeds, per_row);
  return per_row[0];
}

std::vector<FrameScore> SegmentLabeler::ScorePoses(std::span<const float> rows, uint64_t seed) {
  if (rows.size() % msg::kRobotPoseDim != 0) {
    throw std::invalid_argument("pose rows must have " + std::to_string(msg::kRobotPoseDim) +
                                " values each");
  }
  return ScoreStates(MapRows(mapping_, rows), seed);
}

}  // namespace flam::reward
