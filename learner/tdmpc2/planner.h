// MPPI planning in the latent space of a TD-MPC2 world model (docs/tdmpc2.md §6, tdmpc2.py::_plan).
// INTERNAL (includes torch): used by agent.cc and policy.cc (the plain-C++ ActingPolicy of
// policy.h).
#pragma once

#include <torch/torch.h>

#include "learner/tdmpc2/config.h"
#include "learner/tdmpc2/policy.h"
#include "learner/tdmpc2/world_model.h"

namespace flam::learner {

// Random streams of one acting/learning object. `device` draws tensor noise on the model's device;
// `cpu` draws host-side choices (which Q heads). On CPU both are the same generator, so the draw
// order matches the reference's single stream.
struct RandomSource {
  at::Generator device;
  at::Generator cpu;
  // Seeds a CPU generator (and, for CUDA, the device's default generator) from `seed`.
  static RandomSource Create(torch::Device device, uint64_t seed);
};

// One planner per acting stream: it keeps the previous mean for the warm start. Buffers are sized
// at construction; a call allocates only the network activations.
class Planner {
 public:
  Planner(const PlannerSettings& settings, const ModelDims& dims, torch::Device device);

  const PlannerSettings& settings() const { return s_; }

  // MPPI from obs (1 x obs_dim) -> action (action_dim), in [-1, 1]. Without t0 the mean starts
  // from the previous call's mean shifted by one step. Train mode adds std[0] noise; eval mode
  // does not (the elite is still drawn at random, as the reference does).
  torch::Tensor Plan(const WorldModel& m, const torch::Tensor& obs, bool t0, bool eval_mode,
                     RandomSource& rng);
  // The policy prior alone: a sample, or tanh(mean) in eval mode.
  torch::Tensor ActWithPrior(const WorldModel& m, const torch::Tensor& obs, bool eval_mode,
                             RandomSource& rng) const;
  // Plan when settings().mpc, else ActWithPrior.
  torch::Tensor Act(const WorldModel& m, const torch::Tensor& obs, bool t0, bool eval_mode,
                    RandomSource& rng);

  // The last iteration's action sequences (H x N x A) and their values (N x 1), for tests.
  const torch::Tensor& last_actions() const { return actions_; }
  const torch::Tensor& last_values() const { return last_values_; }

  // Warm-start state (checkpoints).
  const torch::Tensor& prev_mean() const { return prev_mean_; }
  void set_prev_mean(const torch::Tensor& mean) { prev_mean_.copy_(mean); }

 private:
  // Value of each action sequence in actions_ from latent z (1 x L) (tdmpc2.py::_estimate_value).
  torch::Tensor EstimateValue(const WorldModel& m, const torch::Tensor& z, RandomSource& rng);
  // First Linear of `mlp` on [z, a] given zw = z W_z^T + b, shared by every row of `a`.
  static torch::Tensor SharedFirstLinear(const Mlp& mlp, const torch::Tensor& zw,
                                         const torch::Tensor& a, int latent_dim);

  PlannerSettings s_;
  ModelDims d_;
  torch::Tensor actions_;    // H x N x A; columns [0, P) from the policy prior
  torch::Tensor noise_;      // H x (N - P) x A
  torch::Tensor mean_;       // H x A
  torch::Tensor std_;        // H x A
  torch::Tensor prev_mean_;  // H x A
  torch::Tensor last_values_;
  torch::Tensor zw_reward_;  // 1 x mlp_dim: z part of the reward head's first layer
  torch::Tensor zw_dynamics_;
};

// Converts a float observation to a (1 x obs_dim) tensor on `device`, checking its size.
torch::Tensor ObsTensor(std::span<const float> obs, int obs_dim, torch::Device device);
// Writes a (action_dim) tensor into `out`, checking its size.
void CopyAction(const torch::Tensor& action, std::span<float> out);

}  // namespace flam::learner
