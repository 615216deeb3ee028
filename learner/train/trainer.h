// Single-process TD-MPC2 training loop (trainer/online_trainer.py of the reference): seed_steps of
// uniform random actions, at step == seed_steps a burst of seed_steps updates, then one update per
// env step; an evaluation round every eval_freq steps (at the first episode end after it); a CSV
// log of episodes, losses and evaluations; a progress line; checkpoints at episode boundaries, from
// which --resume continues bit-for-bit. Plain C++ (talks to torch only through Agent).
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "common/metrics.h"
#include "common/run_config.h"
#include "learner/tdmpc2/agent.h"
#include "learner/tdmpc2/config.h"
#include "learner/train/env.h"

namespace flam::learner {

// flam-train-local's training settings: the run's task and seed (the run file's `run` section,
// common/run_config.h), and the `learner` section's keys: every key of the reference's config.yaml
// that matters here (learner/tdmpc2/config.h) plus the trainer's own, under the same names as
// flam-learner's (learner/service/learner_config.h).
struct TrainLocalConfig {
  common::RunSection run;  // run.task, run.seed
  TdMpc2Config agent;
  int64_t steps = 10'000'000;
  int64_t seed_steps = 0;  // 0: max(1000, 5 * episode length), as the reference
  int64_t eval_freq = 50'000;
  int eval_episodes = 10;
  int64_t buffer_size = 1'000'000;
  std::string work_dir;           // "": runs/<task>/seed<seed>
  int64_t checkpoint_freq = 0;    // env steps between checkpoints (0: only at the end)
  bool save_buffer = true;        // write the replay buffer beside each checkpoint
  double progress_interval = 10;  // seconds between progress lines

  // The `learner` section's keys (the run section is visited by the file's owner).
  template <class V>
  void Visit(V& v) {
    using common::Range;
    agent.Visit(v);
    v.Field("steps", steps, "env steps to train", Range<int64_t>{1, int64_t{1} << 40});
    v.Field("seed_steps", seed_steps, "random-action steps (0: max(1000, 5 * episode length))",
            Range<int64_t>{0, int64_t{1} << 40});
    v.Field("eval_freq", eval_freq, "env steps between evaluations",
            Range<int64_t>{1, int64_t{1} << 40});
    v.Field("eval_episodes", eval_episodes, "episodes per evaluation", Range<int>{0, 100000});
    v.Field("buffer_size", buffer_size, "replay capacity in entries",
            Range<int64_t>{16, int64_t{1} << 34});
    v.Field("work_dir", work_dir, "output directory (CSV logs, checkpoint, buffer)");
    v.Field("checkpoint_freq", checkpoint_freq, "env steps between checkpoints (0: at the end)",
            Range<int64_t>{0, int64_t{1} << 40});
    v.Field("save_buffer", save_buffer, "save the replay buffer with each checkpoint");
    v.Field("progress_interval", progress_interval, "seconds between progress lines",
            Range<double>{0.0, 1e6});
  }
};

// Turns a finished training episode's task rewards into the rewards it is trained on, before it
// enters the replay buffer: FLAM's Eq. 7 in flam-train-local (learner/apps/episode_labeler.h).
class EpisodeLabeler {
 public:
  virtual ~EpisodeLabeler() = default;
  // poses: (steps + 1) rows of env.pose_dim() values, the states s_0 .. s_T; task_reward: steps
  // values. Writes `steps` training rewards and returns the episode's sum of R_S.
  virtual double Label(uint64_t episode, std::span<const float> poses,
                       std::span<const float> task_reward, std::span<float> reward) = 0;
};

// Watches evaluation episodes as they are played (flam-train-local's evaluation videos,
// learner/apps/eval_video.h). The env's state is current at every call.
class EvalObserver {
 public:
  virtual ~EvalObserver() = default;
  // Before the first episode of evaluation round `round` (from 0) at env step `step`, right after
  // its Reset: true to watch that episode.
  virtual bool BeginEpisode(int64_t round, int64_t step) = 0;
  // After each step t (from 1): the task reward of the step and the return so far.
  virtual void Frame(int t, double reward, double episode_return) = 0;
  virtual void EndEpisode() = 0;
};

struct EvalRecord {
  int64_t step = 0;
  double mean_return = 0;
  double mean_length = 0;
};

struct TrainResult {
  int64_t env_steps = 0;
  int64_t episodes = 0;
  int64_t updates = 0;
  int64_t updates_waiting = 0;  // owed updates that never found a complete episode
  bool interrupted = false;     // stopped by a shutdown request
  std::vector<EvalRecord> evals;
};

class Trainer {
 public:
  // `env` must outlive the trainer. Creates work_dir. Throws common::ConfigError /
  // std::invalid_argument for bad settings.
  Trainer(const TrainLocalConfig& cfg, Env& env);
  ~Trainer();

  const Agent& agent() const { return *agent_; }
  const std::filesystem::path& work_dir() const { return work_dir_; }
  int64_t seed_steps() const { return seed_steps_; }

  // Publishes progress gauges (env steps, updates, returns, steps/s) into `metrics`, which must
  // outlive the trainer. Optional.
  void set_metrics(common::MetricsRegistry* metrics);

  // Trains on the labeller's rewards instead of the task's (the env must have a pose); the CSV
  // keeps the task return in `return` and adds the R_S sum. Optional; must outlive the trainer.
  void set_labeler(EpisodeLabeler* labeler);

  // Shows the first episode of every evaluation round to `observer` (optional; must outlive the
  // trainer).
  void set_eval_observer(EvalObserver* observer) { eval_observer_ = observer; }

  // Restores the checkpoint (and buffer) in work_dir. Throws std::runtime_error if there is none
  // or it does not fit.
  void Resume();

  // Runs until cfg.steps env steps (or a shutdown request: then it checkpoints and returns with
  // interrupted set; the unfinished episode is dropped).
  TrainResult Run();

 private:
  // End of an episode, at the start of the next loop iteration: evaluation when due, the finished
  // episode into the buffer and the CSV, a checkpoint when due.
  void EpisodeBoundary();
  // With a labeller: appends the env's current pose to ep_pose_.
  void AppendPose();
  EvalRecord Evaluate();
  void Checkpoint();
  void LogProgress(bool force);

  TrainLocalConfig cfg_;
  Env& env_;
  std::filesystem::path work_dir_;
  int64_t seed_steps_ = 0;
  int64_t pending_updates_ = 0;  // updates owed while the buffer had no complete episode
  std::unique_ptr<Agent> agent_;
  std::unique_ptr<ReplayBuffer> buffer_;
  std::mt19937_64 action_rng_;

  // Loop state (saved in checkpoints).
  int64_t step_ = 0;
  int64_t episode_ = 0;
  int64_t eval_round_ = 0;
  bool resumed_ = false;
  bool eval_next_ = false;
  int64_t next_checkpoint_ = 0;

  // Current episode.
  std::vector<float> ep_obs_;
  std::vector<float> ep_action_;
  std::vector<float> ep_reward_;
  std::vector<float> ep_pose_;          // with a labeller: (t + 1) pose rows
  std::vector<float> ep_train_reward_;  // with a labeller: the rewards trained on
  EpisodeLabeler* labeler_ = nullptr;
  EvalObserver* eval_observer_ = nullptr;
  double ep_return_ = 0;
  bool terminated_ = false;
  double last_return_ = 0;
  UpdateStats last_stats_;
  TrainResult result_;

  struct Logs;
  std::unique_ptr<Logs> logs_;
  struct Gauges;
  std::unique_ptr<Gauges> gauges_;
};

}  // namespace flam::learner
