// The TD-MPC2 learning agent: world model + target Qs + both optimisers + running scale + planner.
// Plain-C++ facade (the implementation is in agent.cc, the only place it meets torch).
//
// Update order and losses: docs/tdmpc2.md §4 (tdmpc2.py::_update, update_pi). Planning: §6 there.
// Savings that keep the math identical (TdMpc2Config::eval_sampled_q_only, share_first_layer; §9
// there) are on by default; encode_once is off (measured slower).
//
// Randomness: one torch generator (seeded from `seed`) draws, in the reference's order, policy
// noise, Q-head picks and planner noise; std::mt19937_64 draws replay samples. Dropout masks are
// drawn from a generator re-seeded per (update, site, head) with common::DeriveSeed, so a head's
// mask does not depend on which other heads are evaluated; this is what makes the runs with and
// without eval_sampled_q_only identical. All of it is in the checkpoint.
//
// Not thread-safe: one thread owns an Agent.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <span>
#include <string>

#include "learner/tdmpc2/config.h"
#include "learner/tdmpc2/policy.h"
#include "learner/tdmpc2/replay_buffer.h"

namespace flam::learner {

struct EnvDims {
  int obs_dim = 0;
  int action_dim = 0;
  int episode_length = 1000;  // for the discount heuristic
};

enum class UpdateStatus {
  kApplied,
  kSkippedNonFinite,  // NaN/Inf in the batch, the loss or a gradient: weights untouched
  kNoData,            // the buffer has no sub-trajectory of horizon+1 entries yet
};

struct UpdateStats {
  UpdateStatus status = UpdateStatus::kApplied;
  double consistency_loss = 0;
  double reward_loss = 0;
  double value_loss = 0;
  double termination_loss = 0;
  double total_loss = 0;
  double grad_norm = 0;  // before clipping
  double pi_loss = 0;
  double pi_grad_norm = 0;
  double pi_entropy = 0;  // mean -log_prob of the policy samples
  double pi_scale = 1;    // running scale S after this update
};

// What a trainer stores in a checkpoint beside the agent (its counters and RNG states as text).
struct CheckpointExtras {
  std::map<std::string, int64_t> counters;
  std::map<std::string, std::string> text;
};

class Agent {
 public:
  // Throws common::ConfigError for inconsistent settings and std::invalid_argument for an
  // unusable device. Weights are initialised as the reference does (docs/tdmpc2.md §1).
  Agent(const TdMpc2Config& cfg, const EnvDims& env, uint64_t seed);
  ~Agent();
  Agent(const Agent&) = delete;
  Agent& operator=(const Agent&) = delete;

  const TdMpc2Config& config() const;
  const ModelDims& dims() const;
  const PlannerSettings& planner() const;
  int64_t num_parameters() const;  // learnable; the target Qs are not counted
  int64_t num_updates() const;     // updates applied
  int64_t skipped_updates() const;

  // An action in [-1, 1] for `obs` (MPPI, or the prior when mpc is off). t0: first step of an
  // episode. Throws std::invalid_argument for a wrong obs or action size.
  void Act(std::span<const float> obs, bool t0, bool eval_mode, std::span<float> action);

  // One update on a batch sampled (uniformly over valid starts) from `buffer` with the agent's
  // sampling RNG.
  UpdateStats Update(const ReplayBuffer& buffer);
  // One update on a given batch; throws std::invalid_argument when its dims do not match.
  UpdateStats Update(const Batch& batch);

  // Everything needed to continue bit-for-bit, in one file (written to a temp file, then renamed).
  void SaveCheckpoint(const std::filesystem::path& path, const CheckpointExtras& extras = {}) const;
  // Restores a checkpoint of an agent with the same dims. Throws std::runtime_error naming the
  // problem for a missing, corrupt, truncated or foreign file; the agent is unchanged then.
  CheckpointExtras LoadCheckpoint(const std::filesystem::path& path);

  // The acting networks and spec (what PolicyWeights carries).
  ExportedPolicy ExportPolicy() const;
  // Replaces the acting weights (shape-checked) and sets the target Qs to the new Qs; optimiser
  // moments are kept.
  void LoadPolicyWeights(const ExportedPolicy& weights);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The acting weights and spec stored in a checkpoint file written by SaveCheckpoint (or in the
// agent.pt of a checkpoint directory), as PolicyWeights would carry them: for acting with a saved
// agent outside the learner (flam-render). Throws std::runtime_error naming the file and the
// problem, as LoadCheckpoint does.
ExportedPolicy PolicyFromCheckpoint(const std::filesystem::path& path);

}  // namespace flam::learner
