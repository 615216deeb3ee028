#include "reward_service/prior/trainer.h"

#include <chrono>
#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>

#include "common/log.h"
#include "common/seed.h"
#include "common/shutdown.h"
#include "reward_service/mapping/robot_to_human.h"
#include "reward_service/motion/representation.h"
#include "reward_service/prior/diffusion.h"
#include "reward_service/prior/motion_prior.h"
#include "reward_service/prior/network.h"
#include "reward_service/prior/weights.h"
#include "reward_service/reward/separation.h"

namespace flam::reward_service {

namespace {

void FitNormalization(const std::vector<float>& feats, int64_t rows, std::vector<float>& mean,
                      std::vector<float>& stdev) {
  mean.assign(kFeatureDim, 0);
  std::vector<double> var(kFeatureDim, 0), m(kFeatureDim, 0);
  for (int64_t r = 0; r < rows; ++r)
    for (int k = 0; k < kFeatureDim; ++k) m[k] += feats[r * kFeatureDim + k];
  for (int k = 0; k < kFeatureDim; ++k) m[k] /= static_cast<double>(rows);
  for (int64_t r = 0; r < rows; ++r)
    for (int k = 0; k < kFeatureDim; ++k) {
      const double d = feats[r * kFeatureDim + k] - m[k];
      var[k] += d * d;
    }
  std::vector<double> sd(kFeatureDim);
  for (int k = 0; k < kFeatureDim; ++k) sd[k] = std::sqrt(var[k] / static_cast<double>(rows));
  // Shared std per block: root xy, 6-D rotations, relative joint x/y, joint heights.
  std::vector<std::vector<int>> blocks(4);
  for (int k = 0; k < kFeatureDim; ++k) {
    if (k < kFeatRot6D)
      blocks[0].push_back(k);
    else if (k < kFeatPos)
      blocks[1].push_back(k);
    else if ((k - kFeatPos) % 3 < 2)
      blocks[2].push_back(k);
    else
      blocks[3].push_back(k);
  }
  stdev.assign(kFeatureDim, 1);
  for (const auto& b : blocks) {
    double s = 0;
    for (int k : b) s += sd[k];
    s = std::max(s / static_cast<double>(b.size()), 1e-3);
    for (int k : b) stdev[k] = static_cast<float>(s);
  }
  for (int k = 0; k < kFeatureDim; ++k) mean[k] = static_cast<float>(m[k]);
}

// A clean window of the training mixture: kinematic H1 motion (p_h1) or mocap, the latter held
// still from a random frame (p_freeze) and with bent elbows (p_forearms); cut short with p_short.
void SampleTrainingWindow(const TrainConfig& c, const Corpus& corpus, const RobotToHuman& mapping,
                          double p_short, std::mt19937_64& rng, WindowPoses& wp) {
  std::uniform_real_distribution<double> u(0, 1);
  const int frames = c.network.frames;
  if (u(rng) < c.stable.p_h1) {
    SampleH1Window(mapping, frames, c.stable.p_sit, rng, wp.clean);
    wp.valid = frames;
    if (u(rng) < p_short) {
      wp.valid = std::uniform_int_distribution<int>(10, frames)(rng);
      FreezeFrom(wp.clean, wp.valid - 1, wp.valid);
    }
    return;
  }
  SampleWindow(corpus.train, frames, p_short, rng, wp);
  if (u(rng) < c.stable.p_freeze) {
    FreezeFrom(wp.clean, std::uniform_int_distribution<int>(0, wp.valid - 1)(rng), wp.valid);
  }
  if (u(rng) < c.stable.p_forearms) BendElbows(wp.clean, wp.valid, rng);
}

PriorModelData MakeModel(const TrainConfig& c, const Skeleton& sk, Denoiser& net,
                         const std::vector<float>& mean, const std::vector<float>& stdev,
                         const nlohmann::json& record) {
  PriorModelData d;
  d.version = c.version;
  d.network = c.network;
  d.diffusion = c.diffusion;
  d.skeleton_height = sk.height();
  d.rest = sk.rest_positions();
  d.features = kFeatureDim;
  d.projection = kProjection;
  d.mean = mean;
  d.std = stdev;
  d.training_json = record.dump();
  d.tensors = SaveWeights(*net);
  return d;
}

}  // namespace

std::string TrainPrior(const TrainConfig& c) {
  torch::set_num_threads(c.threads);
  torch::manual_seed(c.seed);
  const Skeleton skeleton = c.skeleton_rest_file.empty()
                                ? Skeleton::Winter(c.skeleton_height)
                                : Skeleton::FromRestJointsFile(c.skeleton_rest_file);
  const Corpus corpus = LoadCorpus(c.mocap_dir, c.corpus, skeleton);
  const RobotToHuman mapping(skeleton);
  for (const auto& s : corpus.skipped) spdlog::warn("skipped {}", s);
  if (!corpus.duplicates.empty()) {
    spdlog::info("{} files hold trials already read from an earlier folder; not read again",
                 corpus.duplicates.size());
  }
  int64_t train_frames = 0, heldout_frames = 0;
  nlohmann::json record;
  for (const auto& clip : corpus.train) {
    train_frames += static_cast<int64_t>(clip.frames.size());
    if (!clip.mirrored) record["train_clips"].push_back(clip.name);
  }
  for (const auto& clip : corpus.heldout) {
    heldout_frames += static_cast<int64_t>(clip.frames.size());
    record["heldout_clips"].push_back(clip.name);
  }
  spdlog::info(
      "corpus: {} training clips ({} frames at 50 Hz, mirrored copies included), {} "
      "held-out clips ({} frames)",
      corpus.train.size(), train_frames, corpus.heldout.size(), heldout_frames);

  const int frames = c.network.frames;
  const int64_t per = static_cast<int64_t>(frames) * kFeatureDim;
  std::mt19937_64 rng(common::DeriveSeed(c.seed, {1}));

  // Normalisation from clean windows.
  std::vector<float> mean, stdev;
  {
    const int n = 512;
    std::vector<float> feats(static_cast<size_t>(n * per));
    WindowPoses wp;
    BodyState s0;
    for (int i = 0; i < n; ++i) {
      SampleTrainingWindow(c, corpus, mapping, 0, rng, wp);
      skeleton.ForwardKinematics(wp.clean[0], s0);
      EncodeWindow(
          skeleton, wp.clean, wp.valid, s0,
          std::span<float>(&feats[static_cast<size_t>(i * per)], static_cast<size_t>(per)));
    }
    FitNormalization(feats, static_cast<int64_t>(n) * frames, mean, stdev);
  }
  const auto mean_t = torch::tensor(mean), std_t = torch::tensor(stdev);

  Denoiser net(c.network, kFeatureDim);
  int64_t params = 0;
  for (const auto& p : net->parameters()) params += p.numel();
  spdlog::info("denoiser: {} parameters; {} train steps, batch {}, {} DDIM steps at inference",
               params, c.steps, c.batch, c.diffusion.sample_steps);
  torch::optim::AdamW opt(net->parameters(),
                          torch::optim::AdamWOptions(c.lr).weight_decay(c.weight_decay));
  const auto alpha_bar = CosineAlphaBar(c.diffusion.train_steps);
  const auto ab_t = torch::tensor(std::vector<float>(alpha_bar.begin(), alpha_bar.end()));

  std::vector<float> cond(static_cast<size_t>(c.batch * per)), target(cond.size());
  WindowPoses wp;
  BodyState s0;
  const auto t0 = std::chrono::steady_clock::now();
  double ema = 0;
  int step = 0;
  auto checkpoint = [&](const std::string& path, const nlohmann::json& rec) {
    WriteModelFile(path, MakeModel(c, skeleton, net, mean, stdev, rec));
  };
  for (step = 1; step <= c.steps && !common::ShutdownRequested(); ++step) {
    for (int i = 0; i < c.batch; ++i) {
      SampleTrainingWindow(c, corpus, mapping, c.p_short, rng, wp);
      wp.corrupted = wp.clean;
      CorruptForTraining(wp.corrupted, wp.valid, c.corruption, rng);
      for (int f = wp.valid; f < frames; ++f) wp.corrupted[f] = wp.corrupted[wp.valid - 1];
      skeleton.ForwardKinematics(wp.corrupted[0], s0);
      const auto at = static_cast<size_t>(i * per);
      EncodeWindow(skeleton, wp.clean, wp.valid, s0,
                   std::span<float>(&target[at], static_cast<size_t>(per)));
      EncodeWindow(skeleton, wp.corrupted, wp.valid, s0,
                   std::span<float>(&cond[at], static_cast<size_t>(per)));
    }
    auto x0 = (torch::from_blob(target.data(), {c.batch, frames, kFeatureDim}) - mean_t) / std_t;
    auto cn = (torch::from_blob(cond.data(), {c.batch, frames, kFeatureDim}) - mean_t) / std_t;
    auto t = torch::randint(0, c.diffusion.train_steps, {c.batch}, torch::kInt64);
    auto ab = ab_t.index_select(0, t).view({c.batch, 1, 1});
    auto x_t = torch::sqrt(ab) * x0 + torch::sqrt(1 - ab) * torch::randn_like(x0);
    auto pred = net->forward(x_t, t.to(torch::kFloat32), cn, net->EncodeCondition(cn));
    auto loss = torch::mse_loss(pred, x0);
    // Cosine learning-rate schedule with linear warm-up.
    const double progress = static_cast<double>(step) / std::max(1, c.steps);
    double lr = c.lr_min + 0.5 * (c.lr - c.lr_min) * (1 + std::cos(std::numbers::pi * progress));
    if (step <= c.warmup) lr = c.lr * step / std::max(1, c.warmup);
    for (auto& g : opt.param_groups()) static_cast<torch::optim::AdamWOptions&>(g.options()).lr(lr);
    opt.zero_grad();
    loss.backward();
    if (c.grad_clip > 0) torch::nn::utils::clip_grad_norm_(net->parameters(), c.grad_clip);
    opt.step();
    const double l = loss.item<double>();
    ema = step == 1 ? l : 0.98 * ema + 0.02 * l;
    if (step % c.log_every == 0 || step == c.steps) {
      const double secs =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const double rate = step / secs;
      spdlog::info(
          "step {}/{}  loss {:.4f} (ema {:.4f})  lr {:.2e}  {:.2f} steps/s  elapsed {:.0f}s  "
          "eta {:.0f}s",
          step, c.steps, l, ema, lr, rate, secs, (c.steps - step) / rate);
    }
    if (c.checkpoint_every > 0 && step % c.checkpoint_every == 0) {
      record["steps_done"] = step;
      record["final_loss_ema"] = ema;
      checkpoint(c.output, record);
    }
  }
  const int steps_done = step - 1;
  record["steps_done"] = steps_done;
  record["final_loss_ema"] = ema;
  record["seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  record["config"] = common::DumpConfig(const_cast<TrainConfig&>(c));
  net->eval();
  std::string report = "{}";
  if (c.eval_windows > 0 && !corpus.heldout.empty()) {
    auto prior = MotionPrior::FromData(MakeModel(c, skeleton, net, mean, stdev, record));
    WindowScorer scorer(*prior, c.reward);
    const auto sep = EvaluateSeparation(scorer, corpus.heldout, c.eval_windows,
                                        common::DeriveSeed(c.seed, {2}), c.corruption);
    report = sep.ToJson();
    record["heldout_separation"] = nlohmann::json::parse(report);
    spdlog::info("held-out separation: {}", report);
  }
  checkpoint(c.output, record);
  spdlog::info("wrote {} ({} steps)", c.output, steps_done);
  return report;
}

}  // namespace flam::reward_service
