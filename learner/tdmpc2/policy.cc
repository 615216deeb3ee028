// ActingPolicy (policy.h) and the export and checked import of a world model's acting networks.
#include "learner/tdmpc2/policy.h"

#include <cstring>
#include <stdexcept>
#include <string>

#include "learner/tdmpc2/planner.h"
#include "learner/tdmpc2/world_model.h"

namespace flam::learner {
namespace {

std::string ShapeText(c10::IntArrayRef shape) {
  std::string s = "[";
  for (size_t i = 0; i < shape.size(); ++i) s += (i ? ", " : "") + std::to_string(shape[i]);
  return s + "]";
}

}  // namespace

ExportedPolicy ExportWorldModel(const WorldModel& m, const PlannerSettings& planner) {
  ModelSpec spec;
  spec.dims = m.dims();
  spec.planner = planner;
  spec.tensor_names = m.ParameterNames();
  ExportedPolicy out;
  const std::vector<torch::Tensor> params = m.Parameters();
  int64_t total = 0;
  for (const auto& t : params) total += t.numel();
  out.data.resize(total);
  float* dst = out.data.data();
  for (const auto& t : params) {
    spec.tensor_shapes.push_back(t.sizes().vec());
    out.tensor_numel.push_back(static_cast<uint32_t>(t.numel()));
    const torch::Tensor cpu = t.detach().to(torch::kCPU).contiguous();
    std::memcpy(dst, cpu.data_ptr<float>(), cpu.numel() * sizeof(float));
    dst += cpu.numel();
  }
  out.model_spec = ModelSpecToJson(spec);
  return out;
}

void ImportWorldModel(const ExportedPolicy& weights, WorldModel& m) {
  const ModelSpec spec = ParseModelSpec(weights.model_spec);
  if (!(spec.dims == m.dims())) {
    throw std::invalid_argument(
        "policy weights: the spec's dims (obs " + std::to_string(spec.dims.obs_dim) + ", action " +
        std::to_string(spec.dims.action_dim) + ", latent " + std::to_string(spec.dims.latent_dim) +
        ", mlp " + std::to_string(spec.dims.mlp_dim) + ", ...) differ from this model's (obs " +
        std::to_string(m.dims().obs_dim) + ", action " + std::to_string(m.dims().action_dim) +
        ", latent " + std::to_string(m.dims().latent_dim) + ", mlp " +
        std::to_string(m.dims().mlp_dim) + ", ...)");
  }
  const std::vector<torch::Tensor> params = m.Parameters();
  const std::vector<std::string> names = m.ParameterNames();
  if (spec.tensor_names.size() != params.size() || spec.tensor_shapes.size() != params.size() ||
      weights.tensor_numel.size() != params.size()) {
    throw std::invalid_argument("policy weights: " + std::to_string(weights.tensor_numel.size()) +
                                " tensors given (" + std::to_string(spec.tensor_names.size()) +
                                " in the spec), the model has " + std::to_string(params.size()));
  }
  size_t total = 0;
  for (size_t i = 0; i < params.size(); ++i) {
    const auto expected = params[i].sizes();
    if (spec.tensor_names[i] != names[i]) {
      throw std::invalid_argument("policy weights: tensor " + std::to_string(i) + " is '" +
                                  spec.tensor_names[i] + "', the model expects '" + names[i] + "'");
    }
    if (c10::IntArrayRef(spec.tensor_shapes[i]) != expected ||
        weights.tensor_numel[i] != static_cast<uint32_t>(params[i].numel())) {
      throw std::invalid_argument("policy weights: tensor '" + names[i] + "' has shape " +
                                  ShapeText(spec.tensor_shapes[i]) + " (" +
                                  std::to_string(weights.tensor_numel[i]) +
                                  " values), the model expects " + ShapeText(expected));
    }
    total += weights.tensor_numel[i];
  }
  if (total != weights.data.size()) {
    throw std::invalid_argument("policy weights: data has " + std::to_string(weights.data.size()) +
                                " floats, the tensor sizes add up to " + std::to_string(total));
  }
  torch::NoGradGuard no_grad;
  const float* src = weights.data.data();
  for (const auto& p : params) {
    const torch::Tensor host =
        torch::from_blob(const_cast<float*>(src), p.sizes(), torch::kFloat32);
    p.copy_(host);
    src += p.numel();
  }
}

struct ActingPolicy::Impl {
  Impl(const ExportedPolicy& weights, uint64_t seed)
      : spec(ParseModelSpec(weights.model_spec)),
        model(spec.dims, torch::kCPU),
        planner(spec.planner, spec.dims, torch::kCPU),
        rng(RandomSource::Create(torch::kCPU, seed)) {
    ImportWorldModel(weights, model);
  }
  ModelSpec spec;
  WorldModel model;
  Planner planner;
  RandomSource rng;
};

ActingPolicy::ActingPolicy(const ExportedPolicy& weights, uint64_t seed)
    : impl_(std::make_unique<Impl>(weights, seed)) {}
ActingPolicy::~ActingPolicy() = default;

int ActingPolicy::obs_dim() const { return impl_->spec.dims.obs_dim; }
int ActingPolicy::action_dim() const { return impl_->spec.dims.action_dim; }
const ModelDims& ActingPolicy::dims() const { return impl_->spec.dims; }
const PlannerSettings& ActingPolicy::planner() const { return impl_->spec.planner; }

void ActingPolicy::LoadWeights(const ExportedPolicy& weights) {
  ImportWorldModel(weights, impl_->model);
}

void ActingPolicy::Act(std::span<const float> obs, bool t0, bool eval_mode,
                       std::span<float> action) {
  CopyAction(impl_->planner.Act(impl_->model, ObsTensor(obs, obs_dim(), torch::kCPU), t0, eval_mode,
                                impl_->rng),
             action);
}

void ActingPolicy::Plan(std::span<const float> obs, bool t0, bool eval_mode,
                        std::span<float> action) {
  CopyAction(impl_->planner.Plan(impl_->model, ObsTensor(obs, obs_dim(), torch::kCPU), t0,
                                 eval_mode, impl_->rng),
             action);
}

void ActingPolicy::ActWithPrior(std::span<const float> obs, bool eval_mode,
                                std::span<float> action) {
  CopyAction(impl_->planner.ActWithPrior(impl_->model, ObsTensor(obs, obs_dim(), torch::kCPU),
                                         eval_mode, impl_->rng),
             action);
}

}  // namespace flam::learner
