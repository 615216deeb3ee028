// F_R (paper Eq. 2): the motion prior at inference. Reconstructs plausible, stable windows from
// mapped (possibly unstable) ones by DDIM sampling of the conditional diffusion model, with the
// initial noise drawn from a per-window seed so the same window always gets the same output.
//
// The denoiser is either the built-in network of a model file, or an external TorchScript module
// (`torchscript`), which then uses the model file only for its normalisation, skeleton and
// schedule. External tensor contract: forward(x_t: float32 [B, F, 200], t: int64 [B], cond: float32
// [B, F, 200]) -> x0: float32 [B, F, 200], where F = the model's frames (145), features are the
// representation of representation.h normalised as (x - mean) / std with the model file's
// statistics, t is the step index of the model's cosine schedule (0 .. train_steps-1), and x0 is
// the predicted clean window in the same normalised space.
//
// Threads: an instance is used by one thread at a time; give each worker its own (Load is cheap).
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <span>
#include <string>

#include "reward_service/prior/model_file.h"

namespace flam::reward_service {

struct PriorOptions {
  std::string model_file;  // empty: the committed default (reward_service/models/default.flamprior)
  std::string torchscript;  // optional external denoiser
  int sample_steps = 0;     // DDIM steps; 0 = the model's default
  int start_step = 0;       // 0: sample from pure noise; t > 0: from the condition noised to t

  template <class V>
  void Visit(V& v) {
    v.Field("model_file", model_file, "motion prior model file (empty: the project default)");
    v.Field("torchscript", torchscript, "external TorchScript denoiser (empty: built-in)");
    v.Field("sample_steps", sample_steps, "DDIM steps (0: the model's default)",
            common::Range<int>{0, 1000});
    v.Field("start_step", start_step,
            "0: DDIM from pure noise; t > 0: from the condition noised to step t (SDEdit)",
            common::Range<int>{0, 100000});
  }
};

// Sets libtorch's intra-op threads for this process (1 on shared CPUs: docs/motion_prior.md §6,
// a 6 ms per-op OpenMP overhead at 2 threads).
void SetTorchThreads(int threads);

// The default model file shipped with the project, relative to the repository root.
inline constexpr const char* kDefaultPriorFile = "reward_service/models/default.flamprior";

class MotionPrior {
 public:
  // Throws ModelFileError (bad or missing file, an external module that does not load or violates
  // the contract on one window of the mean motion: checked here, before any segment arrives).
  static std::unique_ptr<MotionPrior> Load(const PriorOptions& options);
  // From an in-memory model (trainer, tests). Throws ModelFileError when start_step is not below
  // the model's train_steps.
  static std::unique_ptr<MotionPrior> FromData(const PriorModelData& data, int sample_steps = 0,
                                               int start_step = 0);
  ~MotionPrior();
  MotionPrior(const MotionPrior&) = delete;
  MotionPrior& operator=(const MotionPrior&) = delete;

  const std::string& version() const;
  const Skeleton& skeleton() const;
  const PriorModelData& data() const;
  int frames() const;
  int sample_steps() const;
  int start_step() const;
  int64_t parameter_count() const;

  // cond: batch x frames x kFeatureDim features (not normalised); out: the reconstruction, same
  // layout. seeds: one per window.
  void Reconstruct(std::span<const float> cond, std::span<const uint64_t> seeds,
                   std::span<float> out);

 private:
  struct Impl;
  explicit MotionPrior(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace flam::reward_service
