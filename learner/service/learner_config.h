// flam-learner's configuration: the `learner` section of the shared run file (the TD-MPC2 keys of
// learner/tdmpc2/config.h, flat, plus the process's own), and the `run` and `transport` sections
// every process reads. The other processes' sections are ignored.
//
// The defaults are sized for a CPU without a GPU: the small custom model of MainJobAgent and a
// modest step budget. The main job (deploy/main-job.yaml, what `deploy/flam run` starts without
// --config) adds its shorter seed phase and the actors' pacing to these.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "common/config.h"
#include "common/flam_reward.h"
#include "common/run_config.h"
#include "learner/tdmpc2/config.h"
#include "transport/transport.h"

namespace flam::learner {

struct LearnerSettings {
  TdMpc2Config agent = MainJobAgent();
  int64_t steps = 8'000;      // env steps to ingest, then finish (0: run until stopped)
  double update_ratio = 1.0;  // updates per ingested env step (paper, Alg. 1 step d)
  int64_t seed_steps = 0;     // 0: max(1000, 5 * episode length), as the reference
  int64_t buffer_size = 1'000'000;
  int64_t max_update_lag = 1000;  // owed updates at which ingest pauses (0: never pauses)
  int publish_every = 50;         // updates between weights publications
  // Every 1.5 minutes: a restarted learner recovers what it had ingested from the newest checkpoint
  // and what came after from the writers' history, which holds the newest kSegmentHistory (64)
  // segments per actor: 93 s of an actor at 100 env steps/s (docs/reliability.md).
  double checkpoint_minutes = 1.5;
  int keep_checkpoints = 2;
  int checkpoint_retries = 3;  // consecutive failed periodic checkpoints before the learner stops
  bool linger = false;         // after the budget: keep the final weights published until stopped
  double lambda = common::kTaskLambda;  // < 0: the reward service's R (the task's lambda)
  int obs_dim = 0;                      // 0: from the task registry (needs the sim library)
  int action_dim = 0;
  int episode_length = 0;
  std::string run_dir;  // --run-dir; "": runs/<run>/learner
  bool resume = false;  // --resume
  int status_period_ms = 1000;
  int recent_returns = 20;
  double open_piece_timeout_s = 600;  // an episode piece not extended this long is dropped
  // An actor may train on at most this many times the mean step rate of the other actors
  // (ShareGate, learner/service/ingest.h; 0: no bound). 3: two equal actors, one slowed down by a
  // busy host, both pass; a writer that floods gets at most 3 / (n + 3) of the steps beside n
  // actors.
  double fair_share_factor = 3;

  // The learner's default TD-MPC2 settings (the main job's): the reference's 1M size at about half
  // its widths (2 encoder layers, encoder 128 / MLPs 256 / latent 64 / 2 Q heads against 256 /
  // 384 / 128 / 2, docs/tdmpc2.md §7), batches of 128 (reference 256), one torch thread (the actors
  // and the reward service share the cores); everything else as the reference. The widths are
  // defaults of model_size "custom" only: LoadLearnerConfig drops them when the run file or an
  // override picks a preset (model_size: "5"), so that the preset's widths apply.
  static TdMpc2Config MainJobAgent() {
    TdMpc2Config c;
    c.model_size = "custom";
    c.num_enc_layers = 2;
    c.enc_dim = 128;
    c.mlp_dim = 256;
    c.latent_dim = 64;
    c.num_q = 2;
    c.batch_size = 128;
    c.threads = 1;
    return c;
  }

  template <class V>
  void Visit(V& v) {
    using common::Range;
    agent.Visit(v);
    v.Field("steps", steps, "env steps to ingest before finishing (0: run until stopped)",
            Range<int64_t>{0, int64_t{1} << 50});
    v.Field("update_ratio", update_ratio, "updates per ingested env step",
            Range<double>{1e-6, 1024});
    v.Field("seed_steps", seed_steps,
            "random-action env steps, then a burst of as many updates (0: max(1000, 5 x episode "
            "length))",
            Range<int64_t>{0, int64_t{1} << 40});
    v.Field("buffer_size", buffer_size, "replay capacity in entries",
            Range<int64_t>{16, int64_t{1} << 34});
    v.Field("max_update_lag", max_update_lag,
            "stop taking segments while this many allowed updates are not done yet (0: never): "
            "back-pressure then holds the actors back, so the data trained on were acted by "
            "recent weights",
            Range<int64_t>{0, int64_t{1} << 40});
    v.Field("publish_every", publish_every, "updates between weights publications",
            Range<int>{1, 1'000'000});
    v.Field("checkpoint_minutes", checkpoint_minutes, "minutes between checkpoints",
            Range<double>{0.01, 1e6});
    v.Field("keep_checkpoints", keep_checkpoints, "newest checkpoints kept in run_dir",
            Range<int>{1, 1000});
    v.Field("linger", linger,
            "after the step budget and the final checkpoint, keep the final weights published "
            "until the learner is stopped, for evaluation actors (deploy/flam run sets it)");
    v.Field("checkpoint_retries", checkpoint_retries,
            "failed periodic checkpoints in a row that are retried (the previous checkpoint is "
            "kept) before the learner stops with an error (0: stop at the first)",
            Range<int>{0, 1'000'000});
    common::VisitLambda(v, lambda);
    v.Field("obs_dim", obs_dim, "observation size (0: from the task registry)",
            Range<int>{0, static_cast<int>(msg::kMaxObsDim)});
    v.Field("action_dim", action_dim, "action size (0: from the task registry)",
            Range<int>{0, static_cast<int>(msg::kMaxActionDim)});
    v.Field("episode_length", episode_length, "episode step limit (0: from the task registry)",
            Range<int>{0, 1'000'000});
    v.Field("run_dir", run_dir, "checkpoints, log.csv, learning_curve.png (--run-dir)");
    v.Field("resume", resume, "continue from the newest checkpoint in run_dir (--resume)");
    v.Field("status_period_ms", status_period_ms, "status publication period (ms)",
            Range<int>{50, 600'000});
    v.Field("recent_returns", recent_returns, "episode returns kept in the status",
            Range<int>{1, static_cast<int>(msg::kMaxRecentReturns)});
    v.Field("open_piece_timeout_s", open_piece_timeout_s,
            "seconds after which an episode piece that stopped growing is dropped",
            Range<double>{1, 1e9});
    v.Field("fair_share_factor", fair_share_factor,
            "an actor starts no new training episode while its recent env steps exceed this many "
            "times the mean of the other actors' (0: no bound)",
            Range<double>{0, 1e6});
  }
};

struct LearnerProcessConfig {
  common::RunSection run;
  transport::TransportConfig transport;
  LearnerSettings learner;

  template <class V>
  void Visit(V& v) {
    v.Section("run", run);
    v.Section("transport", transport);
    v.Section("learner", learner);
    common::IgnoreOtherSections(v, {"run", "transport", "learner"});
  }
};

// Loads flam-learner's config from `yaml_path` ("" for none) and the overrides (key=value, in
// order). With model_size left at "custom" the result has MainJobAgent's widths wherever the file
// and overrides set none; with a preset it has the preset's widths except the ones the file or
// overrides set explicitly. Throws common::ConfigError naming the key.
LearnerProcessConfig LoadLearnerConfig(const std::string& yaml_path,
                                       const std::vector<std::string>& overrides);

}  // namespace flam::learner
