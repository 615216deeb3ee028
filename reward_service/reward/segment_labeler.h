// Labels trajectory segments with the stabilizing reward: F_M on every robot pose row, the prior on
// windows of the mapped motion, Eqs. 3-5 per state, Eq. 7 per transition.
//
// A segment of n steps carries n + 1 pose rows (the states o_t .. o_{t+n}); the R_S of transition t
// is that of the state it reached (row t + 1). Rows 1..n are covered by consecutive prior windows
// (the last aligned to the end); a segment shorter than the window (an episode's last) is scored as
// one window of rows 0..n, padded by holding the last pose, so every step still gets a reward.
//
// Determinism: the prior's noise for window k of a segment is seeded by DeriveSeed(seed, {k}), with
// `seed` derived from the segment's identity by the caller, so a segment always gets the same
// rewards.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "reward_service/mapping/robot_to_human.h"
#include "reward_service/reward/window_scorer.h"

namespace flam::reward_service {

// Seed of a segment's prior noise, from the run seed and the segment's identity only (the reward
// service and flam-train-local label alike with it).
uint64_t SegmentSeed(uint64_t run_seed, uint32_t actor_id, uint64_t episode_id,
                     uint32_t segment_index);

struct SegmentRequest {
  std::span<const float> pose;         // (n_steps + 1) x msg::kRobotPoseDim
  std::span<const BodyState> states;   // or the n_steps + 1 states already mapped (pose empty)
  std::span<const float> task_reward;  // n_steps
  int n_steps = 0;
  TaskRewardParams params;
  uint64_t seed = 0;
};

struct SegmentLabels {
  std::vector<float> stab_reward;  // n_steps: R_S (Eq. 5)
  std::vector<float> reward;       // n_steps: R (Eq. 7)
  std::vector<uint8_t> similar_joints;
  std::vector<float> f_s;        // n_steps: F_S (Eq. 3)
  std::vector<FrameView> views;  // n_steps, with SegmentLabeler::set_keep_views only
};

struct EpisodeLabels {
  std::vector<float> stab_reward, reward, f_s;  // one per transition (steps)
  std::vector<uint8_t> similar_joints;
  std::vector<FrameView> views;  // with SegmentLabeler::set_keep_views only
};

class SegmentLabeler;

// Labels a whole episode (steps + 1 pose rows, or states) the way the reward service labels the
// segments an actor cuts from it: segments of `segment_steps` transitions (n + 1 rows each,
// consecutive segments sharing a row, the last one shorter), segment k seeded by
// SegmentSeed(run_seed, actor_id, episode_id, k). flam-train-local and flam-reward --score label
// with it. `poses` or `states` is given, the other is empty.
void LabelEpisode(SegmentLabeler& labeler, std::span<const float> poses,
                  std::span<const BodyState> states, std::span<const float> task_reward,
                  const TaskRewardParams& params, uint64_t run_seed, uint32_t actor_id,
                  uint64_t episode_id, int segment_steps, EpisodeLabels& out);

class SegmentLabeler {
 public:
  // `max_batch`: windows per prior call.
  SegmentLabeler(MotionPrior& prior, const RewardConfig& config, int max_batch = 32);

  // Labels every request (batched across segments). Throws std::invalid_argument when a request's
  // sizes are inconsistent (callers validate samples first).
  void Label(std::span<const SegmentRequest> requests, std::vector<SegmentLabels>& out);

  const Skeleton& skeleton() const { return prior_.skeleton(); }
  MotionPrior& prior() { return prior_; }
  const RewardConfig& config() const { return scorer_.config(); }
  // Also return what every reward was computed from (SegmentLabels::views; the reward view).
  void set_keep_views(bool keep) { keep_views_ = keep; }

 private:
  struct Job {
    size_t owner;     // request index
    WindowSpan span;  // rows of the request's states
  };
  void RunJobs(const std::vector<std::vector<BodyState>>& states, const std::vector<Job>& jobs,
               const std::vector<uint64_t>& seeds, std::vector<std::vector<FrameScore>>& per_row,
               std::vector<std::vector<FrameView>>* views_per_row);

  MotionPrior& prior_;
  WindowScorer scorer_;
  RobotToHuman mapping_;
  int max_batch_;
  bool keep_views_ = false;
};

}  // namespace flam::reward_service
