// The built-in denoiser: a small transformer over patches of frames that predicts the clean
// window x0 from a noisy one x_t, the diffusion step t and the condition (the mapped, possibly
// unstable motion). Layout per sample: [frames, kFeatureDim] normalised features; tokens are
// `patch` consecutive frames. The condition is embedded once per window (EncodeCondition) and added
// to every step's token embedding, as RoHM's PoseNet sums its x_t and condition embeddings; the
// output is a residual on the condition (x0 = cond + head(h)), zero at initialisation.
//
// Cost per step and window at the default size (d 256, 4 layers, 29 tokens): ~76 M multiply-adds.
#pragma once

#include <torch/torch.h>

#include "reward_service/prior/prior_config.h"

namespace flam::reward_service {

class DenoiserImpl : public torch::nn::Module {
 public:
  DenoiserImpl(const NetworkConfig& config, int features);

  // cond [B, frames, F] -> [B, tokens, d_model]
  torch::Tensor EncodeCondition(const torch::Tensor& cond);
  // x_t [B, frames, F], t [B] (float step index), cond [B, frames, F], cond_embedding from
  // EncodeCondition(cond) -> x0 estimate [B, frames, F].
  // NOLINTNEXTLINE(readability-identifier-naming): torch modules are called through forward()
  torch::Tensor forward(const torch::Tensor& x_t, const torch::Tensor& t, const torch::Tensor& cond,
                        const torch::Tensor& cond_embedding);

  const NetworkConfig& config() const { return config_; }

 private:
  torch::Tensor Tokens(const torch::Tensor& x) const;  // [B, frames, F] -> [B, N, patch*F]

  NetworkConfig config_;
  int features_;
  int tokens_;
  torch::nn::Linear in_x_{nullptr}, in_cond_{nullptr}, time1_{nullptr}, time2_{nullptr},
      head_{nullptr};
  torch::Tensor pos_;
  torch::nn::LayerNorm final_norm_{nullptr};
  torch::nn::ModuleList norm1_, norm2_, qkv_, proj_, ff1_, ff2_;
};
TORCH_MODULE(Denoiser);

}  // namespace flam::reward_service
