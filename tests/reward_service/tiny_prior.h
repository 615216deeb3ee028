// A small random motion prior built in memory, for tests that need a prior but not a trained one.
#pragma once

#include <torch/torch.h>

#include "reward_service/motion/representation.h"
#include "reward_service/prior/model_file.h"
#include "reward_service/prior/network.h"
#include "reward_service/prior/weights.h"

namespace flam::reward_service::testing {

// A prior whose denoiser is a 1-layer, 16-wide transformer with random (seeded) weights, including
// the output head, so its reconstructions differ from the input and depend on the noise.
inline PriorModelData TinyPrior(uint64_t seed = 3) {
  torch::manual_seed(seed);
  NetworkConfig net;
  net.d_model = 16;
  net.heads = 2;
  net.layers = 1;
  net.ffn = 16;
  net.time_dim = 8;
  Denoiser d(net, kFeatureDim);
  {
    torch::NoGradGuard g;
    for (auto& p : d->named_parameters()) {
      if (p.key().rfind("head", 0) == 0) p.value().normal_(0, 0.02);
    }
  }
  PriorModelData m;
  m.version = "tiny-test";
  m.network = net;
  m.diffusion.train_steps = 20;
  m.diffusion.sample_steps = 3;
  const Skeleton sk = Skeleton::Winter(1.78);
  m.skeleton_height = sk.height();
  m.rest = sk.rest_positions();
  m.features = kFeatureDim;
  m.projection = kProjection;
  m.mean.assign(kFeatureDim, 0.0f);
  m.std.assign(kFeatureDim, 0.5f);
  m.training_json = "{}";
  m.tensors = SaveWeights(*d);
  return m;
}

}  // namespace flam::reward_service::testing
