#include "learner/service/learner_config.h"

namespace flam::learner {

LearnerProcessConfig LoadLearnerConfig(const std::string& yaml_path,
                                       const std::vector<std::string>& overrides) {
  LearnerProcessConfig config;
  common::LoadConfig(config, yaml_path, overrides);
  if (config.learner.agent.model_size == "custom") return config;
  // A preset was chosen: load again from defaults without the main job's widths, so that only the
  // widths the file or the overrides set themselves replace the preset's.
  LearnerProcessConfig preset;
  TdMpc2Config& agent = preset.learner.agent;
  agent.num_enc_layers = 0;
  agent.enc_dim = 0;
  agent.mlp_dim = 0;
  agent.latent_dim = 0;
  agent.num_q = 0;
  common::LoadConfig(preset, yaml_path, overrides);
  return preset;
}

}  // namespace flam::learner
