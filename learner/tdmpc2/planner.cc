#include "learner/tdmpc2/planner.h"

#include <ATen/CPUGeneratorImpl.h>

#include <cstring>
#include <numeric>
#include <stdexcept>

namespace flam::learner {

RandomSource RandomSource::Create(torch::Device device, uint64_t seed) {
  RandomSource r{at::make_generator<at::CPUGeneratorImpl>(seed),
                 at::make_generator<at::CPUGeneratorImpl>(seed)};
  r.device = r.cpu;
  if (device.is_cuda()) {
    r.device = at::globalContext().defaultGenerator(device);
    r.device.set_current_seed(seed);
  }
  return r;
}

Planner::Planner(const PlannerSettings& settings, const ModelDims& dims, torch::Device device)
    : s_(settings), d_(dims) {
  const auto opt = torch::TensorOptions().dtype(torch::kFloat32).device(device);
  const int64_t h = s_.horizon;
  const int64_t a = d_.action_dim;
  actions_ = torch::zeros({h, s_.num_samples, a}, opt);
  noise_ = torch::zeros({h, s_.num_samples - s_.num_pi_trajs, a}, opt);
  mean_ = torch::zeros({h, a}, opt);
  std_ = torch::zeros({h, a}, opt);
  prev_mean_ = torch::zeros({h, a}, opt);
}

torch::Tensor Planner::SharedFirstLinear(const Mlp& mlp, const torch::Tensor& zw,
                                         const torch::Tensor& a, int latent_dim) {
  const torch::Tensor& w = mlp.first().weight;
  return torch::addmm(zw, a, w.narrow(1, latent_dim, w.size(1) - latent_dim).t());
}

torch::Tensor Planner::EstimateValue(const WorldModel& m, const torch::Tensor& z,
                                     RandomSource& rng) {
  const int64_t n = s_.num_samples;
  const int latent = d_.latent_dim;
  torch::Tensor g;
  torch::Tensor zt;
  torch::Tensor alive;  // 1 - termination (episodic only)
  double discount = 1.0;
  for (int t = 0; t < s_.horizon; ++t) {
    const torch::Tensor at = actions_[t];
    torch::Tensor reward_logits;
    if (t == 0 && s_.share_first_layer) {
      reward_logits = m.reward().ForwardFromFirstLinear(
          SharedFirstLinear(m.reward(), zw_reward_, at, latent), nullptr, false);
      zt = m.dynamics().ForwardFromFirstLinear(
          SharedFirstLinear(m.dynamics(), zw_dynamics_, at, latent), nullptr, false);
    } else {
      const torch::Tensor za = torch::cat({t == 0 ? z.expand({n, latent}) : zt, at}, -1);
      reward_logits = m.reward().Forward(za);
      zt = m.dynamics().Forward(za);
    }
    torch::Tensor r = m.codec().Decode(reward_logits) * discount;
    if (alive.defined()) r = r * alive;
    g = t == 0 ? r : g + r;
    discount *= s_.discount;
    if (d_.episodic) {
      // termination = clip(termination + (sigmoid(logit) > 0.5), max=1), i.e. alive *= logit <= 0.
      const torch::Tensor still = (m.TerminationLogit(zt) <= 0).to(torch::kFloat32);
      alive = alive.defined() ? alive * still : still;
    }
  }
  const torch::Tensor eps = torch::randn({n, d_.action_dim}, rng.device, zt.options());
  const torch::Tensor a_pi = PolicyAction(m.PiHead(zt), eps, d_);
  const std::array<int64_t, 2> pick = PickTwoHeads(d_.num_q, rng.cpu);
  torch::Tensor q = TwoHeadValue(m.qs(), torch::cat({zt, a_pi}, -1), pick, QReduce::kAvg,
                                 s_.eval_sampled_q_only, m.codec(), {}, false) *
                    discount;
  if (alive.defined()) q = q * alive;
  return g + q;
}

torch::Tensor Planner::Plan(const WorldModel& m, const torch::Tensor& obs, bool t0, bool eval_mode,
                            RandomSource& rng) {
  c10::InferenceMode inference;
  const int64_t p = s_.num_pi_trajs;
  const int latent = d_.latent_dim;
  const int64_t a_dim = d_.action_dim;
  const torch::Tensor z = m.Encode(obs);  // 1 x L
  if (s_.share_first_layer) {
    for (auto [mlp, out] : {std::pair{&m.reward(), &zw_reward_}, {&m.dynamics(), &zw_dynamics_}}) {
      const Layer& l0 = mlp->first();
      *out = torch::addmm(l0.bias, z, l0.weight.narrow(1, 0, latent).t());
    }
  }

  // Policy trajectories (fixed for all iterations).
  if (p > 0) {
    torch::Tensor zp;
    for (int t = 0; t < s_.horizon; ++t) {
      torch::Tensor head;
      if (t == 0) {
        head = s_.share_first_layer ? m.PiHead(z).expand({p, 2 * a_dim})
                                    : m.PiHead(z.expand({p, latent}));
      } else {
        head = m.PiHead(zp);
      }
      const torch::Tensor eps = torch::randn({p, a_dim}, rng.device, z.options());
      const torch::Tensor a = PolicyAction(head, eps, d_);
      actions_[t].narrow(0, 0, p).copy_(a);
      if (t + 1 == s_.horizon) break;
      if (t == 0 && s_.share_first_layer) {
        zp = m.dynamics().ForwardFromFirstLinear(
            SharedFirstLinear(m.dynamics(), zw_dynamics_, a, latent), nullptr, false);
      } else {
        zp = m.Next(t == 0 ? z.expand({p, latent}) : zp, a);
      }
    }
  }

  mean_.zero_();
  if (!t0 && s_.horizon > 1)
    mean_.narrow(0, 0, s_.horizon - 1).copy_(prev_mean_.narrow(0, 1, s_.horizon - 1));
  std_.fill_(s_.max_std);

  torch::Tensor score;
  torch::Tensor elite_actions;
  for (int it = 0; it < s_.iterations; ++it) {
    noise_.normal_(0.0, 1.0, rng.device);
    noise_.mul_(std_.unsqueeze(1)).add_(mean_.unsqueeze(1)).clamp_(-1.0, 1.0);
    actions_.narrow(1, p, s_.num_samples - p).copy_(noise_);

    const torch::Tensor value = EstimateValue(m, z, rng).nan_to_num_(0.0);
    last_values_ = value;
    const torch::Tensor elite_idx = std::get<1>(torch::topk(value.squeeze(1), s_.num_elites, 0));
    const torch::Tensor elite_value = value.index_select(0, elite_idx);  // K x 1
    elite_actions = actions_.index_select(1, elite_idx);                 // H x K x A

    const torch::Tensor max_value = std::get<0>(elite_value.max(0));
    score = torch::exp(s_.temperature * (elite_value - max_value));
    score = score / score.sum(0);
    const torch::Tensor w = score.unsqueeze(0);  // 1 x K x 1
    const torch::Tensor denom = score.sum(0) + 1e-9;
    mean_.copy_((w * elite_actions).sum(1) / denom);
    std_.copy_(((w * (elite_actions - mean_.unsqueeze(1)).square()).sum(1) / denom)
                   .sqrt()
                   .clamp(s_.min_std, s_.max_std));
  }

  // Gumbel-max draw of one elite from the final scores (math.py::gumbel_softmax_sample).
  const torch::Tensor logits = score.squeeze(1).log();
  const torch::Tensor gumbel = -torch::empty_like(logits).exponential_(1.0, rng.device).log();
  const int64_t pick = (logits + gumbel).argmax(-1).item<int64_t>();
  torch::Tensor a = elite_actions[0][pick].clone();
  if (!eval_mode) a.add_(std_[0] * torch::randn({a_dim}, rng.device, a.options()));
  prev_mean_.copy_(mean_);
  return a.clamp_(-1.0, 1.0);
}

torch::Tensor Planner::ActWithPrior(const WorldModel& m, const torch::Tensor& obs, bool eval_mode,
                                    RandomSource& rng) const {
  c10::InferenceMode inference;
  const torch::Tensor head = m.PiHead(m.Encode(obs));
  const torch::Tensor eps = torch::randn({1, d_.action_dim}, rng.device, head.options());
  if (eval_mode) return torch::tanh(head.narrow(-1, 0, d_.action_dim))[0];
  return PolicyAction(head, eps, d_)[0];
}

torch::Tensor Planner::Act(const WorldModel& m, const torch::Tensor& obs, bool t0, bool eval_mode,
                           RandomSource& rng) {
  return s_.mpc ? Plan(m, obs, t0, eval_mode, rng) : ActWithPrior(m, obs, eval_mode, rng);
}

torch::Tensor ObsTensor(std::span<const float> obs, int obs_dim, torch::Device device) {
  if (static_cast<int64_t>(obs.size()) != obs_dim) {
    throw std::invalid_argument("observation has " + std::to_string(obs.size()) +
                                " values; the model expects obs_dim " + std::to_string(obs_dim));
  }
  const torch::Tensor host =
      torch::from_blob(const_cast<float*>(obs.data()), {1, obs_dim}, torch::kFloat32);
  return device.is_cpu() ? host : host.to(device);
}

void CopyAction(const torch::Tensor& action, std::span<float> out) {
  if (static_cast<int64_t>(out.size()) != action.numel()) {
    throw std::invalid_argument("action buffer has " + std::to_string(out.size()) +
                                " values; the model's action_dim is " +
                                std::to_string(action.numel()));
  }
  const torch::Tensor cpu = action.to(torch::kCPU).contiguous();
  std::memcpy(out.data(), cpu.data_ptr<float>(), out.size() * sizeof(float));
}

}  // namespace flam::learner
