// TD-MPC2 world model in libtorch (docs/tdmpc2.md §1-§3). INTERNAL: this header pulls
// in <torch/torch.h>; only the learner's own torch translation units and its tests include it.
// Other components use the plain-C++ facades agent.h and policy.h.
#pragma once

#include <torch/torch.h>

#include <array>
#include <functional>
#include <string>
#include <vector>

#include "learner/tdmpc2/config.h"

namespace flam::learner {

// --- Discrete regression in symlog space (common/math.py) ---------------------------------------

torch::Tensor Symlog(const torch::Tensor& x);
torch::Tensor Symexp(const torch::Tensor& x);

// Two-hot targets, soft cross-entropy and decoding over num_bins bins spaced bin_size apart in
// [vmin, vmax] (symlog space). Holds the bin centres so decoding allocates nothing extra.
class TwoHotCodec {
 public:
  TwoHotCodec(const ModelDims& d, const torch::TensorOptions& options);
  // x: (..., 1) scalars -> (..., num_bins); weight 1-delta on bin k and delta on (k+1) mod bins.
  torch::Tensor Encode(const torch::Tensor& x) const;
  // -sum(two_hot(x) * log_softmax(logits)) over the bins: (..., num_bins), (..., 1) -> (..., 1).
  torch::Tensor SoftCrossEntropy(const torch::Tensor& logits, const torch::Tensor& x) const;
  // symexp(sum(softmax(logits) * bins)): (..., num_bins) -> (..., 1).
  torch::Tensor Decode(const torch::Tensor& logits) const;

 private:
  int num_bins_;
  double vmin_;
  double vmax_;
  double bin_size_;
  torch::Tensor bins_;
};

// Softmax inside consecutive groups of `group` entries of the last dim (layers.py::SimNorm).
torch::Tensor SimNorm(const torch::Tensor& x, int group);

// --- Gaussian policy prior with tanh squash (world_model.py::pi) --------------------------------

struct PolicySample {
  torch::Tensor action;   // tanh(mu + eps * exp(log_std)), in (-1, 1)
  torch::Tensor mean;     // tanh(mu)
  torch::Tensor log_std;  // in [log_std_min, log_std_max]
  torch::Tensor entropy;  // -log_prob of the squashed sample (reported, current version)
  // The entropy bonus E of the policy loss -(entropy_coef * E + Q / S):
  // current: E = -log_prob * (A * g) / (log_prob + 1e-8), g the unsquashed Gaussian log-prob;
  // paper:   E = -(A * (sum_i(-eps_i^2/2 - log_std_i) - log(2 pi)/2) - sum_i log(1-tanh^2+1e-6)).
  torch::Tensor entropy_bonus;
};

enum class EntropyVersion { kCurrent, kPaper };
EntropyVersion ParseEntropyVersion(const std::string& name);

// From the raw pi head output (..., 2A) and standard-normal noise eps (..., A).
PolicySample PolicyFromHead(const torch::Tensor& head, const torch::Tensor& eps, const ModelDims& d,
                            EntropyVersion version);

// Only the sampled action tanh(mu + eps * exp(log_std)) (planning needs nothing else).
torch::Tensor PolicyAction(const torch::Tensor& head, const torch::Tensor& eps, const ModelDims& d);

// --- Layers (layers.py) --------------------------------------------------------------------------

// y = x W^T + b, then (hidden layers) LayerNorm + Mish, or (the output of the encoder and of the
// dynamics) LayerNorm + SimNorm, or (other outputs) nothing. Weights are (out, in) as in PyTorch.
struct Layer {
  torch::Tensor weight;
  torch::Tensor bias;
  torch::Tensor ln_weight;  // undefined for a plain output Linear
  torch::Tensor ln_bias;
};

enum class OutputAct { kNone, kSimNorm };

class Mlp {
 public:
  Mlp() = default;
  // One normed hidden layer per entry of `hidden`, then the output layer. Tensors are allocated
  // uninitialised; call Initialize().
  Mlp(int in, const std::vector<int>& hidden, int out, OutputAct act, int simnorm_dim,
      const torch::TensorOptions& options);

  // Weights ~ N(0, 0.02) (trunc_normal_ at +-2 absolute is plain normal here), biases 0, LN (1, 0);
  // with `zero_output`, the output weight is 0 (reward head and every Q head).
  void Initialize(at::Generator& gen, bool zero_output);

  // `dropout_mask` (optional, already scaled by 1/(1-p)) multiplies the first Linear's output
  // before its LayerNorm. With `detach`, the parameters take part without receiving gradients.
  torch::Tensor Forward(const torch::Tensor& x, const torch::Tensor* dropout_mask = nullptr,
                        bool detach = false) const;
  // Same, continuing from a given first-Linear output (x W1^T + b1, computed by the caller).
  torch::Tensor ForwardFromFirstLinear(torch::Tensor first, const torch::Tensor* dropout_mask,
                                       bool detach) const;

  const Layer& first() const { return layers_.front(); }
  int in_dim() const { return static_cast<int>(layers_.front().weight.size(1)); }
  int first_out_dim() const { return static_cast<int>(layers_.front().weight.size(0)); }
  // Parameters in the PyTorch state-dict order (per layer: weight, bias, ln.weight, ln.bias),
  // each named "<prefix>.<layer>.weight" etc.
  void AppendParameters(std::vector<torch::Tensor>& out) const;
  void AppendNames(const std::string& prefix, std::vector<std::string>& out) const;
  // Deep copy that does not require grad (target Qs).
  Mlp CloneDetached() const;
  void SetRequiresGrad(bool requires_grad);

 private:
  std::vector<Layer> layers_;
  OutputAct act_ = OutputAct::kNone;
  int simnorm_dim_ = 8;
};

// --- World model (world_model.py) ----------------------------------------------------------------

// The networks MPPI and the policy prior need: encoder, dynamics, reward, optional termination,
// pi and the online Q ensemble. Target Qs belong to the agent (they are only used for learning).
class WorldModel {
 public:
  // On the meta device nothing is allocated (parameter counting of large sizes).
  WorldModel(const ModelDims& dims, torch::Device device);
  WorldModel(const WorldModel&) = delete;
  WorldModel& operator=(const WorldModel&) = delete;

  void Initialize(at::Generator& gen);

  const ModelDims& dims() const { return dims_; }
  torch::Device device() const { return device_; }
  const TwoHotCodec& codec() const { return codec_; }

  torch::Tensor Encode(const torch::Tensor& obs) const;
  torch::Tensor Next(const torch::Tensor& z, const torch::Tensor& a) const;
  torch::Tensor RewardLogits(const torch::Tensor& z, const torch::Tensor& a) const;
  torch::Tensor TerminationLogit(const torch::Tensor& z) const;
  torch::Tensor PiHead(const torch::Tensor& z) const { return pi_.Forward(z); }

  const Mlp& encoder() const { return encoder_; }
  const Mlp& dynamics() const { return dynamics_; }
  const Mlp& reward() const { return reward_; }
  const Mlp& termination() const { return termination_; }
  const Mlp& pi() const { return pi_; }
  const std::vector<Mlp>& qs() const { return qs_; }

  // Parameter groups as the reference's optimisers see them.
  std::vector<torch::Tensor> EncoderParameters() const;
  // dynamics, reward, termination (episodic), Qs: the lr group of the world-model optimiser.
  std::vector<torch::Tensor> DynamicsRewardQParameters() const;
  std::vector<torch::Tensor> PiParameters() const;
  // Every acting tensor in export order: encoder, dynamics, reward, termination (episodic), pi,
  // Q heads; names alongside.
  std::vector<torch::Tensor> Parameters() const;
  std::vector<std::string> ParameterNames() const;
  int64_t NumParameters() const;

 private:
  ModelDims dims_;
  torch::Device device_;
  TwoHotCodec codec_;
  Mlp encoder_;
  Mlp dynamics_;
  Mlp reward_;
  Mlp termination_;
  Mlp pi_;
  std::vector<Mlp> qs_;
};

// --- Running scale of the policy loss (common/scale.py) ------------------------------------------

// S <- lerp(S, max(p95 - p5, 1), tau), percentiles of a batch of Q values with linear
// interpolation; the policy loss divides Q by S. Starts at 1.
class RunningScale {
 public:
  RunningScale(double tau, const torch::TensorOptions& options);
  void Update(const torch::Tensor& q);  // q: B x 1 (or B)
  const torch::Tensor& value() const { return value_; }
  torch::Tensor& mutable_value() { return value_; }

 private:
  double tau_;
  torch::Tensor value_;  // shape {1}
};

// --- Q ensemble helpers --------------------------------------------------------------------------

enum class QReduce { kMin, kAvg };

// The reference's Q(z, a, return_type=min|avg): decode two distinct heads `pick` and reduce.
// With `sampled_only` only those two heads are evaluated; otherwise every head is, then the two are
// selected (the official code's FLOPs, same values). `dropout_mask` (may be empty: no dropout)
// gives head k's mask; it is called only for the heads that are evaluated.
using DropoutMaskFn = std::function<torch::Tensor(int head)>;
torch::Tensor TwoHeadValue(const std::vector<Mlp>& heads, const torch::Tensor& za,
                           std::array<int64_t, 2> pick, QReduce reduce, bool sampled_only,
                           const TwoHotCodec& codec, const DropoutMaskFn& dropout_mask,
                           bool detach);

// "<prefix><k>", the name prefix of Q head k's tensors.
std::string QHeadName(const char* prefix, size_t k);

// Draws two distinct heads out of num_q (torch.randperm(num_q)[:2]) with a CPU generator.
std::array<int64_t, 2> PickTwoHeads(int num_q, at::Generator& cpu_gen);

}  // namespace flam::learner
