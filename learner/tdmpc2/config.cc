#include "learner/tdmpc2/config.h"

#include <algorithm>
#include <array>

namespace flam::learner {
namespace {

using common::ConfigError;

// common/__init__.py::MODEL_SIZE of nicklashansen/tdmpc2 (docs/tdmpc2.md §2).
constexpr std::array<ModelSizePreset, 5> kModelSizes = {{
    {"1", 256, 384, 128, 2, 2},
    {"5", 256, 512, 512, 2, 5},
    {"19", 1024, 1024, 768, 3, 5},
    {"48", 1792, 1792, 768, 4, 5},
    {"317", 4096, 4096, 1376, 5, 8},
}};

int Pick(int explicit_value, const ModelSizePreset* preset, int ModelSizePreset::*member,
         const char* key) {
  if (explicit_value > 0) return explicit_value;
  if (preset == nullptr) {
    throw ConfigError(std::string("config key '") + key +
                      "': must be set (> 0) when model_size is 'custom'");
  }
  return preset->*member;
}

}  // namespace

std::vector<int> ModelDims::EncoderHidden() const {
  return std::vector<int>(std::max(num_enc_layers - 1, 1), enc_dim);
}

const ModelSizePreset* FindModelSize(std::string_view name) {
  for (const auto& p : kModelSizes) {
    if (p.name == name) return &p;
  }
  return nullptr;
}

void SetCustomModel(TdMpc2Config& cfg, int enc_dim, int mlp_dim, int latent_dim, int num_q,
                    int num_enc_layers) {
  cfg.model_size = "custom";
  cfg.enc_dim = enc_dim;
  cfg.mlp_dim = mlp_dim;
  cfg.latent_dim = latent_dim;
  cfg.num_q = num_q;
  cfg.num_enc_layers = num_enc_layers;
}

ModelDims ResolveModelDims(const TdMpc2Config& cfg, int obs_dim, int action_dim) {
  if (obs_dim <= 0 || action_dim <= 0) {
    throw ConfigError("model dims: obs_dim (" + std::to_string(obs_dim) + ") and action_dim (" +
                      std::to_string(action_dim) + ") must be positive");
  }
  const ModelSizePreset* preset = FindModelSize(cfg.model_size);
  if (preset == nullptr && cfg.model_size != "custom") {
    throw ConfigError("config key 'model_size': value '" + cfg.model_size + "' is not known");
  }
  ModelDims d;
  static_cast<HeadSettings&>(d) = cfg;
  d.obs_dim = obs_dim;
  d.action_dim = action_dim;
  d.enc_dim = Pick(cfg.enc_dim, preset, &ModelSizePreset::enc_dim, "enc_dim");
  d.mlp_dim = Pick(cfg.mlp_dim, preset, &ModelSizePreset::mlp_dim, "mlp_dim");
  d.latent_dim = Pick(cfg.latent_dim, preset, &ModelSizePreset::latent_dim, "latent_dim");
  d.num_enc_layers =
      Pick(cfg.num_enc_layers, preset, &ModelSizePreset::num_enc_layers, "num_enc_layers");
  d.num_q = Pick(cfg.num_q, preset, &ModelSizePreset::num_q, "num_q");
  if (d.latent_dim % d.simnorm_dim != 0) {
    throw ConfigError("config key 'latent_dim': value " + std::to_string(d.latent_dim) +
                      " is not a multiple of simnorm_dim (" + std::to_string(d.simnorm_dim) + ")");
  }
  if (d.num_q < 2) {
    throw ConfigError("config key 'num_q': value " + std::to_string(d.num_q) +
                      " is too small; the TD target takes the min of 2 distinct heads");
  }
  if (!(d.vmin < d.vmax)) throw ConfigError("config keys 'vmin'/'vmax': vmin must be < vmax");
  if (!(d.log_std_min < d.log_std_max)) {
    throw ConfigError("config keys 'log_std_min'/'log_std_max': log_std_min must be < log_std_max");
  }
  return d;
}

double DiscountFor(const TdMpc2Config& cfg, int episode_length) {
  if (cfg.discount > 0) return cfg.discount;
  const double frac = episode_length / cfg.discount_denom;
  return std::min(std::max((frac - 1) / frac, cfg.discount_min), cfg.discount_max);
}

int PlanningIterations(const TdMpc2Config& cfg, int action_dim) {
  return cfg.iterations + (action_dim >= 20 ? 2 : 0);
}

PlannerSettings ResolvePlannerSettings(const TdMpc2Config& cfg, int action_dim,
                                       int episode_length) {
  if (cfg.num_elites > cfg.num_samples) {
    throw ConfigError("config key 'num_elites': value " + std::to_string(cfg.num_elites) +
                      " exceeds num_samples (" + std::to_string(cfg.num_samples) + ")");
  }
  if (cfg.num_pi_trajs >= cfg.num_samples) {
    throw ConfigError("config key 'num_pi_trajs': value " + std::to_string(cfg.num_pi_trajs) +
                      " must be below num_samples (" + std::to_string(cfg.num_samples) + ")");
  }
  if (cfg.min_std > cfg.max_std) {
    throw ConfigError("config keys 'min_std'/'max_std': min_std must be <= max_std");
  }
  if (episode_length <= 0) {
    throw ConfigError("episode length " + std::to_string(episode_length) + " must be positive");
  }
  PlannerSettings p;
  static_cast<MppiSettings&>(p) = cfg;
  p.horizon = cfg.horizon;
  p.iterations = PlanningIterations(cfg, action_dim);
  p.discount = DiscountFor(cfg, episode_length);
  return p;
}

}  // namespace flam::learner
