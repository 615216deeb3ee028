#include "reward_service/prior/network.h"

#include <cmath>

namespace flam::reward_service {

DenoiserImpl::DenoiserImpl(const NetworkConfig& c, int features)
    : config_(c), features_(features), tokens_(c.frames / c.patch) {
  TORCH_CHECK(c.frames % c.patch == 0, "network.frames must be a multiple of network.patch");
  TORCH_CHECK(c.d_model % c.heads == 0, "network.d_model must be a multiple of network.heads");
  const int in = c.patch * features;
  in_x_ = register_module("in_x", torch::nn::Linear(in, c.d_model));
  in_cond_ = register_module("in_cond", torch::nn::Linear(in, c.d_model));
  time1_ = register_module("time1", torch::nn::Linear(c.time_dim, c.d_model));
  time2_ = register_module("time2", torch::nn::Linear(c.d_model, c.d_model));
  pos_ = register_parameter("pos", torch::randn({1, tokens_, c.d_model}) * 0.02);
  for (int l = 0; l < c.layers; ++l) {
    norm1_->push_back(torch::nn::LayerNorm(torch::nn::LayerNormOptions({c.d_model})));
    norm2_->push_back(torch::nn::LayerNorm(torch::nn::LayerNormOptions({c.d_model})));
    qkv_->push_back(torch::nn::Linear(c.d_model, 3 * c.d_model));
    proj_->push_back(torch::nn::Linear(c.d_model, c.d_model));
    ff1_->push_back(torch::nn::Linear(c.d_model, c.ffn));
    ff2_->push_back(torch::nn::Linear(c.ffn, c.d_model));
  }
  register_module("norm1", norm1_);
  register_module("norm2", norm2_);
  register_module("qkv", qkv_);
  register_module("proj", proj_);
  register_module("ff1", ff1_);
  register_module("ff2", ff2_);
  final_norm_ =
      register_module("final_norm", torch::nn::LayerNorm(torch::nn::LayerNormOptions({c.d_model})));
  head_ = register_module("head", torch::nn::Linear(c.d_model, in));
  torch::NoGradGuard no_grad;
  head_->weight.zero_();
  head_->bias.zero_();
}

torch::Tensor DenoiserImpl::Tokens(const torch::Tensor& x) const {
  return x.reshape({x.size(0), tokens_, config_.patch * features_});
}

torch::Tensor DenoiserImpl::EncodeCondition(const torch::Tensor& cond) {
  return in_cond_->forward(Tokens(cond)) + pos_;
}

torch::Tensor DenoiserImpl::forward(const torch::Tensor& x_t, const torch::Tensor& t,
                                    const torch::Tensor& cond,
                                    const torch::Tensor& cond_embedding) {
  const int64_t b = x_t.size(0), n = tokens_, d = config_.d_model, heads = config_.heads;
  // Sinusoidal embedding of the step index (Vaswani et al.; as DDPM's timestep embedding).
  const int half = config_.time_dim / 2;
  auto freqs = torch::exp(torch::arange(half, torch::kFloat32) * (-std::log(10000.0) / half));
  auto angles = t.to(torch::kFloat32).unsqueeze(1) * freqs.unsqueeze(0);
  auto temb = torch::cat({torch::sin(angles), torch::cos(angles)}, 1);
  temb = time2_->forward(torch::silu(time1_->forward(temb))).unsqueeze(1);

  auto h = in_x_->forward(Tokens(x_t)) + cond_embedding + temb;
  const double scale = 1.0 / std::sqrt(static_cast<double>(d / heads));
  for (int l = 0; l < config_.layers; ++l) {
    auto a = norm1_[l]->as<torch::nn::LayerNorm>()->forward(h);
    auto qkv = qkv_[l]->as<torch::nn::Linear>()->forward(a).reshape({b, n, 3, heads, d / heads});
    qkv = qkv.permute({2, 0, 3, 1, 4});  // [3, B, H, N, dh]
    auto att = torch::softmax(torch::matmul(qkv[0], qkv[1].transpose(-2, -1)) * scale, -1);
    auto o = torch::matmul(att, qkv[2]).transpose(1, 2).reshape({b, n, d});
    h = h + proj_[l]->as<torch::nn::Linear>()->forward(o);
    auto f = norm2_[l]->as<torch::nn::LayerNorm>()->forward(h);
    f = ff2_[l]->as<torch::nn::Linear>()->forward(
        torch::gelu(ff1_[l]->as<torch::nn::Linear>()->forward(f)));
    h = h + f;
  }
  auto out = head_->forward(final_norm_->forward(h));
  return cond + out.reshape({b, config_.frames, features_});
}

}  // namespace flam::reward_service
