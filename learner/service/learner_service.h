// The learner process (flam-learner): ingests LabelledSegments into the replay buffer, runs TD-MPC2
// updates on the reference's schedule (update_schedule.h), publishes PolicyWeights, checkpoints,
// and writes the CSV log and PNG learning curve (run_log.h) into run_dir.
//
// Threads:
//  * ingest: takes flam/labelled, rejects segments of another task (kUnknownTask) or size
//    (kWrongShape), drops duplicates and starts fresh pieces after gaps (ingest.h), keeps eval
//    segments out of the buffer (their returns are logged), appends the rest, and wakes the
//    update loop;
//  * update (Run's thread): owns the Agent; waits on a condition until the schedule allows an
//    update, so it never overtrains; exports the acting weights every publish_every updates;
//    checkpoints every checkpoint_minutes;
//  * weights: turns the newest export into a PolicyWeights sample and writes it (a 20 MB write
//    never holds up updates);
//  * status (transport/status), and SIGUSR1 -> learning curve (plot_trigger.h).
//
// Weights versions count from 1. Version 1 goes out at start, before any update, with act_randomly
// set: actors learn the model spec and act randomly until a version without it (the first after
// the seed burst). A resumed learner continues its update and replay counters, and its versions
// above every version it published before (run_dir/published_version, rewritten on every
// publication), since actors take only versions newer than the one they hold.
//
// Checkpoints (checkpoint_store.h): the agent (model, optimisers, RNGs), the replay buffer's
// complete episodes, and the counters and de-duplication state, into run_dir/checkpoints every
// checkpoint_minutes, when the budget is spent and on SIGINT/SIGTERM.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>

#include "common/metrics.h"
#include "learner/service/learner_config.h"
#include "transport/transport.h"

namespace flam::learner {

struct LearnerStats {
  int64_t updates = 0;  // update steps done (applied or skipped as non-finite)
  int64_t env_steps_ingested = 0;
  uint32_t weights_version = 0;  // newest published
  int64_t replay_transitions = 0;
  int64_t episodes = 0;       // training episodes completed in the buffer
  int64_t eval_episodes = 0;  // evaluation episodes logged
  int64_t duplicates = 0;
  int64_t gaps = 0;
  bool budget_spent = false;  // stopped because `steps` env steps were ingested
};

class LearnerService {
 public:
  // Resolves the task's sizes, builds the agent and buffer, and with `resume` restores the newest
  // checkpoint in run_dir (throws std::runtime_error when there is none or it does not fit).
  // `registry` must outlive the service.
  LearnerService(const LearnerProcessConfig& config,
                 std::shared_ptr<transport::Participant> participant,
                 common::MetricsRegistry& registry);
  ~LearnerService();
  LearnerService(const LearnerService&) = delete;
  LearnerService& operator=(const LearnerService&) = delete;

  // Runs until the step budget is spent (and its updates done) or shutdown; then writes the final
  // checkpoint, CSV and learning curve and publishes the last weights.
  LearnerStats Run();

  // Counters now (thread-safe).
  LearnerStats Stats() const;
  // Writes the learning curve now (thread-safe; what SIGUSR1 does).
  bool WriteCurve() const;
  std::filesystem::path run_dir() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The seed of the learner's agent (network init, policy noise, replay sampling) in a run of seed
// `run_seed`.
uint64_t AgentSeed(uint64_t run_seed);

// flam-learner's body after the config is loaded. Returns the exit code (0 after a clean stop).
int RunLearnerProcess(const LearnerProcessConfig& config, int metrics_port,
                      const std::string& metrics_bind);

}  // namespace flam::learner
