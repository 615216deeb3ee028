// TD-MPC2 settings: one flat struct whose keys are the official config.yaml's names
// (nicklashansen/tdmpc2; docs/tdmpc2.md §1-§7), plus the few keys this
// implementation adds (savings switches, device and threads). Plain C++: no torch here.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "common/config.h"

namespace flam::learner {

// Network settings no size preset changes (docs/tdmpc2.md §1, §3): part of the config and of
// ModelDims.
struct HeadSettings {
  int simnorm_dim = 8;
  int num_bins = 101;
  double vmin = -10.0;
  double vmax = 10.0;
  double dropout = 0.01;
  double log_std_min = -10.0;
  double log_std_max = 2.0;
  bool episodic = false;
  friend bool operator==(const HeadSettings&, const HeadSettings&) = default;
};

// MPPI settings used as given (docs/tdmpc2.md §6): part of the config and of PlannerSettings.
struct MppiSettings {
  bool mpc = true;
  int num_samples = 512;
  int num_elites = 64;
  int num_pi_trajs = 24;
  double min_std = 0.05;
  double max_std = 2.0;
  double temperature = 0.5;
  // Savings that keep the math identical (docs/tdmpc2.md §9).
  bool eval_sampled_q_only = true;  // evaluate only the 2 randomly chosen Q heads
  bool share_first_layer = true;    // planning: W_z z at t=0 is computed once for all samples
  friend bool operator==(const MppiSettings&, const MppiSettings&) = default;
};

struct TdMpc2Config : HeadSettings, MppiSettings {
  // Architecture (docs/tdmpc2.md §1-§2). Dims left at 0 come from model_size; a non-zero value
  // overrides.
  std::string model_size = "5";
  int num_enc_layers = 0;
  int enc_dim = 0;
  int mlp_dim = 0;
  int latent_dim = 0;
  int num_q = 0;

  // Update (docs/tdmpc2.md §4).
  int batch_size = 256;
  int horizon = 3;
  double rho = 0.5;
  double consistency_coef = 20.0;
  double reward_coef = 0.1;
  double value_coef = 0.1;
  double termination_coef = 1.0;
  double lr = 3e-4;
  double enc_lr_scale = 0.3;
  double grad_clip_norm = 20.0;
  double tau = 0.01;
  double entropy_coef = 1e-4;
  // "current": HEAD's scaled entropy -log_prob * A*g / log_prob (the tanh Jacobian cancels);
  // "paper": the paper-era term log_pi = A*(sum residual - log(2pi)/2) - sum log(1 - tanh^2 +
  // 1e-6).
  std::string entropy_version = "current";
  double discount_denom = 5.0;
  double discount_min = 0.95;
  double discount_max = 0.995;
  double discount = 0.0;  // 0: the heuristic from the episode length; else this value

  // Planning (docs/tdmpc2.md §6); the other MPPI keys are in MppiSettings.
  int iterations = 6;  // +2 when action_dim >= 20, as the reference does

  // Update: one encoder pass over obs[0..H] with grad instead of obs[1..H] without + obs[0] with
  // (same math). Off by default: autograd then runs the encoder's backward over all H+1 rows
  // (zero gradient on H of them), which measured 0-9% slower per 5M update than the two passes.
  bool encode_once = false;

  // Runtime.
  std::string device = "cpu";
  int threads = 0;       // torch intra-op threads; 0: every core this process may use
  int blas_threads = 0;  // 0: chosen so that BLAS x torch threads never exceed the cores

  template <class V>
  void Visit(V& v) {
    using common::Range;
    v.Choice("model_size", model_size, "TD-MPC2 model size in millions of parameters",
             {"1", "5", "19", "48", "317", "custom"});
    v.Field("num_enc_layers", num_enc_layers, "encoder layers (0: from model_size)",
            Range<int>{0, 16});
    v.Field("enc_dim", enc_dim, "encoder hidden width (0: from model_size)", Range<int>{0, 16384});
    v.Field("mlp_dim", mlp_dim, "hidden width of dynamics/reward/pi/Q (0: from model_size)",
            Range<int>{0, 16384});
    v.Field("latent_dim", latent_dim, "latent size, a multiple of simnorm_dim (0: from model_size)",
            Range<int>{0, 16384});
    v.Field("num_q", num_q, "Q ensemble size (0: from model_size)", Range<int>{0, 32});
    v.Field("simnorm_dim", simnorm_dim, "SimNorm simplex size", Range<int>{1, 256});
    v.Field("num_bins", num_bins, "bins of the two-hot reward/value regression",
            Range<int>{2, 1001});
    v.Field("vmin", vmin, "lowest bin centre, in symlog space", Range<double>{-100, 0});
    v.Field("vmax", vmax, "highest bin centre, in symlog space", Range<double>{0, 100});
    v.Field("dropout", dropout, "dropout after the first layer of each Q head",
            Range<double>{0, 0.9});
    v.Field("log_std_min", log_std_min, "policy log-std lower bound", Range<double>{-30, 0});
    v.Field("log_std_max", log_std_max, "policy log-std upper bound", Range<double>{-5, 10});
    v.Field("episodic", episodic,
            "learn a termination head and stop bootstrapping at terminations (reference: false)");

    v.Field("batch_size", batch_size, "sub-trajectories per update", Range<int>{1, 65536});
    v.Field("horizon", horizon, "model rollout and planning horizon H", Range<int>{1, 64});
    v.Field("rho", rho, "per-step loss weight rho^t", Range<double>{0, 1});
    v.Field("consistency_coef", consistency_coef, "latent consistency loss weight",
            Range<double>{0, 1e6});
    v.Field("reward_coef", reward_coef, "reward loss weight", Range<double>{0, 1e6});
    v.Field("value_coef", value_coef, "value loss weight", Range<double>{0, 1e6});
    v.Field("termination_coef", termination_coef, "termination loss weight (episodic only)",
            Range<double>{0, 1e6});
    v.Field("lr", lr, "Adam learning rate", Range<double>{0, 1});
    v.Field("enc_lr_scale", enc_lr_scale, "encoder learning rate = lr * enc_lr_scale",
            Range<double>{0, 10});
    v.Field("grad_clip_norm", grad_clip_norm, "global gradient-norm clip",
            Range<double>{1e-6, 1e9});
    v.Field("tau", tau, "Polyak rate of the target Qs and of the running scale",
            Range<double>{0, 1});
    v.Field("entropy_coef", entropy_coef, "policy entropy weight", Range<double>{0, 10});
    v.Choice("entropy_version", entropy_version,
             "entropy term: current (HEAD, Jacobian cancels) or paper (paper-era, keeps it)",
             {"current", "paper"});
    v.Field("discount_denom", discount_denom, "discount heuristic: frac = episode_length / this",
            Range<double>{1e-3, 1e6});
    v.Field("discount_min", discount_min, "discount heuristic lower clip", Range<double>{0, 1});
    v.Field("discount_max", discount_max, "discount heuristic upper clip", Range<double>{0, 1});
    v.Field("discount", discount, "fixed discount (0: use the heuristic)", Range<double>{0, 1});

    v.Field("mpc", mpc, "plan with MPPI (false: act with the policy prior)");
    v.Field("iterations", iterations, "MPPI iterations (+2 when action_dim >= 20)",
            Range<int>{1, 100});
    v.Field("num_samples", num_samples, "MPPI action sequences per iteration",
            Range<int>{2, 65536});
    v.Field("num_elites", num_elites, "MPPI elites", Range<int>{1, 65536});
    v.Field("num_pi_trajs", num_pi_trajs, "MPPI sequences from the policy prior",
            Range<int>{0, 65536});
    v.Field("min_std", min_std, "MPPI std lower clip", Range<double>{0, 10});
    v.Field("max_std", max_std, "MPPI initial std and upper clip", Range<double>{1e-6, 10});
    v.Field("temperature", temperature, "MPPI score = exp(temperature * (V - V_max))",
            Range<double>{1e-6, 1e6});

    v.Field("eval_sampled_q_only", eval_sampled_q_only,
            "evaluate only the 2 sampled Q heads (same math, fewer FLOPs)");
    v.Field("share_first_layer", share_first_layer,
            "planning: compute the latent part of the t=0 first layer once (same math)");
    v.Field(
        "encode_once", encode_once,
        "update: one encoder pass over obs[0..H] (same math; slower with autograd, see README)");

    v.Choice("device", device, "torch device", {"cpu", "cuda"});
    v.Field("threads", threads, "torch intra-op threads (0: all usable cores)",
            Range<int>{0, 1024});
    v.Field("blas_threads", blas_threads, "BLAS threads (0: automatic, see README)",
            Range<int>{0, 1024});
  }
};

// Sets model_size "custom" with these widths (small models for tests and quick runs).
void SetCustomModel(TdMpc2Config& cfg, int enc_dim, int mlp_dim, int latent_dim, int num_q,
                    int num_enc_layers = 2);

// Network sizes after model_size and the explicit dims are resolved, for given env sizes.
struct ModelDims : HeadSettings {
  int obs_dim = 0;
  int action_dim = 0;
  int num_enc_layers = 0;
  int enc_dim = 0;
  int mlp_dim = 0;
  int latent_dim = 0;
  int num_q = 0;

  // Encoder hidden widths: max(num_enc_layers - 1, 1) x enc_dim (docs/tdmpc2.md §1).
  std::vector<int> EncoderHidden() const;
  double BinSize() const { return (vmax - vmin) / (num_bins - 1); }
  friend bool operator==(const ModelDims&, const ModelDims&) = default;
};

// What the MPPI planner needs besides the weights (docs/tdmpc2.md §6).
// Resolved from a TdMpc2Config by ResolvePlannerSettings (or read from an exported policy): the
// config owns every default, so the resolved fields start at 0.
struct PlannerSettings : MppiSettings {
  int horizon = 0;      // TdMpc2Config::horizon
  int iterations = 0;   // TdMpc2Config::iterations, +2 for large action spaces
  double discount = 0;  // from the episode length (DiscountFor)
  friend bool operator==(const PlannerSettings&, const PlannerSettings&) = default;
};

// One row of the reference's MODEL_SIZE table (common/__init__.py).
struct ModelSizePreset {
  std::string_view name;
  int enc_dim;
  int mlp_dim;
  int latent_dim;
  int num_enc_layers;
  int num_q;
};

// The 1/5/19/48/317 presets; nullptr for an unknown name.
const ModelSizePreset* FindModelSize(std::string_view name);

// Resolves the network sizes; throws common::ConfigError naming the key when a dim is missing
// (model_size custom) or inconsistent (latent_dim not a multiple of simnorm_dim).
ModelDims ResolveModelDims(const TdMpc2Config& cfg, int obs_dim, int action_dim);

// gamma = clip((T/denom - 1) / (T/denom), discount_min, discount_max) (tdmpc2.py::_get_discount),
// or cfg.discount when it is set.
double DiscountFor(const TdMpc2Config& cfg, int episode_length);

// The reference's iterations heuristic: cfg.iterations + 2 when action_dim >= 20.
int PlanningIterations(const TdMpc2Config& cfg, int action_dim);

// Planner settings for an env; throws common::ConfigError when elites/pi trajectories do not fit
// in num_samples.
PlannerSettings ResolvePlannerSettings(const TdMpc2Config& cfg, int action_dim, int episode_length);

}  // namespace flam::learner
