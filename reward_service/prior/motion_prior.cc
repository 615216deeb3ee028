#include "reward_service/prior/motion_prior.h"

#include <torch/script.h>

#include <cstring>
#include <optional>

#include "common/data_path.h"
#include "reward_service/motion/representation.h"
#include "reward_service/prior/diffusion.h"
#include "reward_service/prior/network.h"
#include "reward_service/prior/weights.h"

namespace flam::reward_service {

struct MotionPrior::Impl {
  PriorModelData data;
  Skeleton skeleton;
  Denoiser net{nullptr};
  std::optional<torch::jit::Module> external;
  std::vector<double> alpha_bar;
  std::vector<int> timesteps;
  torch::Tensor mean, std;
  bool checked_external = false;
  int start_step = 0;

  torch::Tensor Denoise(const torch::Tensor& x, int step, const torch::Tensor& cond,
                        const torch::Tensor& cond_emb) {
    const int64_t b = x.size(0);
    if (!external) {
      return net->forward(x, torch::full({b}, static_cast<float>(step)), cond, cond_emb);
    }
    auto out = external->forward({x, torch::full({b}, step, torch::kInt64), cond});
    if (!out.isTensor()) throw ModelFileError("external denoiser did not return a tensor");
    auto t = out.toTensor();
    if (!checked_external) {
      if (t.sizes() != x.sizes() || t.scalar_type() != torch::kFloat32) {
        throw ModelFileError("external denoiser returned " + std::string(t.toString()) + " " +
                             c10::str(t.sizes()) + ", the contract is float32 " +
                             c10::str(x.sizes()));
      }
      checked_external = true;
    }
    return t;
  }
};

void SetTorchThreads(int threads) { torch::set_num_threads(threads); }

MotionPrior::MotionPrior(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
MotionPrior::~MotionPrior() = default;

std::unique_ptr<MotionPrior> MotionPrior::FromData(const PriorModelData& data, int sample_steps,
                                                   int start_step) {
  if (data.features != kFeatureDim) {
    throw ModelFileError(
        "motion prior '" + data.version + "' has " + std::to_string(data.features) +
        " features per frame; this build's representation has " + std::to_string(kFeatureDim));
  }
  auto impl = std::make_unique<Impl>();
  impl->data = data;
  impl->skeleton = data.MakeSkeleton();
  try {
    impl->net = Denoiser(data.network, kFeatureDim);
  } catch (const c10::Error& e) {
    throw ModelFileError("motion prior '" + data.version + "': " + e.what_without_backtrace());
  }
  LoadWeights(*impl->net, data.tensors, data.version);
  impl->net->eval();
  impl->alpha_bar = CosineAlphaBar(data.diffusion.train_steps);
  if (start_step >= data.diffusion.train_steps) {
    throw ModelFileError("motion prior '" + data.version + "': start_step " +
                         std::to_string(start_step) + " is not below its " +
                         std::to_string(data.diffusion.train_steps) + " diffusion steps");
  }
  impl->start_step = start_step;
  impl->timesteps = DdimTimesteps(start_step > 0 ? start_step + 1 : data.diffusion.train_steps,
                                  sample_steps > 0 ? sample_steps : data.diffusion.sample_steps);
  impl->mean = torch::tensor(data.mean);
  impl->std = torch::tensor(data.std);
  return std::unique_ptr<MotionPrior>(new MotionPrior(std::move(impl)));
}

std::unique_ptr<MotionPrior> MotionPrior::Load(const PriorOptions& options) {
  const std::filesystem::path file = options.model_file.empty()
                                         ? common::FindDataFile(kDefaultPriorFile)
                                         : std::filesystem::path(options.model_file);
  auto prior = FromData(ReadModelFile(file), options.sample_steps, options.start_step);
  if (!options.torchscript.empty()) {
    try {
      prior->impl_->external = torch::jit::load(options.torchscript);
      prior->impl_->external->eval();
    } catch (const c10::Error& e) {
      throw ModelFileError("cannot load TorchScript denoiser '" + options.torchscript +
                           "': " + e.what_without_backtrace());
    }
    // The contract is checked now, on one window of the mean motion, not at the first segment.
    const int64_t f = prior->frames();
    auto x = torch::zeros({1, f, kFeatureDim});
    try {
      torch::NoGradGuard no_grad;
      const auto out = prior->impl_->Denoise(x, 0, x, {});
      if (!torch::isfinite(out).all().item<bool>()) {
        throw ModelFileError("returned non-finite values for the mean motion");
      }
    } catch (const std::exception& e) {
      throw ModelFileError("TorchScript denoiser '" + options.torchscript +
                           "' does not meet the contract forward(x_t: float32 [B, " +
                           std::to_string(f) + ", " + std::to_string(kFeatureDim) +
                           "], t: int64 [B], cond: same) -> float32 [B, " + std::to_string(f) +
                           ", " + std::to_string(kFeatureDim) + "]: " + e.what());
    }
    prior->impl_->data.version +=
        "+ts:" + std::filesystem::path(options.torchscript).filename().string();
  }
  return prior;
}

const std::string& MotionPrior::version() const { return impl_->data.version; }
const Skeleton& MotionPrior::skeleton() const { return impl_->skeleton; }
const PriorModelData& MotionPrior::data() const { return impl_->data; }
int MotionPrior::frames() const { return impl_->data.network.frames; }
int MotionPrior::sample_steps() const { return static_cast<int>(impl_->timesteps.size()); }
int MotionPrior::start_step() const { return impl_->start_step; }
int64_t MotionPrior::parameter_count() const {
  int64_t n = 0;
  for (const auto& p : impl_->net->parameters()) n += p.numel();
  return n;
}

void MotionPrior::Reconstruct(std::span<const float> cond_in, std::span<const uint64_t> seeds,
                              std::span<float> out) {
  Impl& m = *impl_;
  const int64_t b = static_cast<int64_t>(seeds.size()), f = frames();
  const size_t n = static_cast<size_t>(b * f * kFeatureDim);
  if (cond_in.size() != n || out.size() != n) {
    throw std::invalid_argument("MotionPrior::Reconstruct: buffer sizes do not match the batch");
  }
  torch::NoGradGuard no_grad;
  auto raw = torch::from_blob(const_cast<float*>(cond_in.data()), {b, f, kFeatureDim});
  auto cond = (raw - m.mean) / m.std;
  // Initial noise from each window's own seed, so a window's result does not depend on the batch.
  std::vector<torch::Tensor> noise;
  for (int64_t i = 0; i < b; ++i) {
    auto gen = at::detail::createCPUGenerator(seeds[static_cast<size_t>(i)]);
    noise.push_back(torch::randn({f, kFeatureDim}, gen, torch::kFloat32));
  }
  auto x = torch::stack(noise);
  if (m.start_step > 0) {
    // SDEdit: the condition itself, noised to the first step.
    const double ab = m.alpha_bar[m.start_step];
    x = std::sqrt(ab) * cond + std::sqrt(1 - ab) * x;
  }
  torch::Tensor cond_emb;
  if (!m.external) cond_emb = m.net->EncodeCondition(cond);
  torch::Tensor x0;
  for (size_t i = 0; i < m.timesteps.size(); ++i) {
    const int t = m.timesteps[i];
    x0 = m.Denoise(x, t, cond, cond_emb);
    if (i + 1 < m.timesteps.size()) {
      // DDIM (eta = 0): x_{t'} = sqrt(ab') x0 + sqrt(1 - ab') eps, eps from x_t and x0.
      const double ab = m.alpha_bar[t], ab_next = m.alpha_bar[m.timesteps[i + 1]];
      auto eps = (x - std::sqrt(ab) * x0) / std::sqrt(1 - ab);
      x = std::sqrt(ab_next) * x0 + std::sqrt(1 - ab_next) * eps;
    }
  }
  auto result = (x0 * m.std + m.mean).contiguous();
  std::memcpy(out.data(), result.data_ptr<float>(), n * sizeof(float));
}

}  // namespace flam::reward_service
