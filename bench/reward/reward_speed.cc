#include "bench/reward/reward_speed.h"

#include <torch/torch.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>

#include "common/statistics.h"
#include "reward_service/reward/segment_labeler.h"

namespace flam::bench {

namespace {

using Clock = std::chrono::steady_clock;

// A walking-like H1 trajectory (kinematic): legs and arms swing at 1 Hz, the base moves at 1 m/s.
std::vector<float> Trajectory(int rows, double phase) {
  std::vector<float> out;
  for (int r = 0; r < rows; ++r) {
    const double t = r / 50.0, s = std::sin(2 * std::numbers::pi * t + phase);
    std::vector<float> q(msg::kRobotPoseDim, 0.0f);
    q[msg::kPoseBasePos] = static_cast<float>(t);
    q[msg::kPoseBasePos + 2] = 0.98f;
    q[msg::kPoseBaseQuat] = 1;
    auto set = [&](std::string_view j, double v) { q[msg::PoseIndex(j)] = static_cast<float>(v); };
    set("left_hip_pitch", -0.4 + 0.4 * s);
    set("right_hip_pitch", -0.4 - 0.4 * s);
    set("left_knee", 0.8 + 0.3 * s);
    set("right_knee", 0.8 - 0.3 * s);
    set("left_ankle", -0.4);
    set("right_ankle", -0.4);
    set("left_shoulder_pitch", -0.3 * s);
    set("right_shoulder_pitch", 0.3 * s);
    out.insert(out.end(), q.begin(), q.end());
  }
  return out;
}

struct RohmSizedPoseNet : torch::nn::Module {
  torch::nn::Linear in_x{nullptr}, in_cond{nullptr}, t1{nullptr}, t2{nullptr}, out{nullptr};
  torch::nn::TransformerEncoder body{nullptr};
  RohmSizedPoseNet() {
    in_x = register_module("in_x", torch::nn::Linear(294, 512));
    in_cond = register_module("in_cond", torch::nn::Linear(294, 512));
    t1 = register_module("t1", torch::nn::Linear(512, 512));
    t2 = register_module("t2", torch::nn::Linear(512, 512));
    auto layer =
        torch::nn::TransformerEncoderLayer(torch::nn::TransformerEncoderLayerOptions(512, 4)
                                               .dim_feedforward(1024)
                                               .dropout(0.0)
                                               .activation(torch::kGELU));
    body = register_module("body", torch::nn::TransformerEncoder(layer, 8));
    out = register_module("out", torch::nn::Linear(512, 272));
  }
  // NOLINTNEXTLINE(readability-identifier-naming): torch modules are called through forward()
  torch::Tensor forward(const torch::Tensor& x, const torch::Tensor& c, const torch::Tensor& temb) {
    auto h = in_x(x) + in_cond(c);                      // [T, B, 512]
    auto tok = t2(torch::silu(t1(temb))).unsqueeze(0);  // [1, B, 512]
    return out(body(torch::cat({tok, h}, 0)));
  }
};

double Seconds(Clock::time_point a) {
  return std::chrono::duration<double>(Clock::now() - a).count();
}

}  // namespace

nlohmann::json MeasureRewardSpeed(reward_service::MotionPrior& prior,
                                  const reward_service::RewardConfig& config, double seconds) {
  reward_service::SegmentLabeler labeler(prior, config, 32);
  nlohmann::json j;
  j["segment_steps"] = 145;
  std::vector<std::vector<float>> poses, rewards;
  for (int i = 0; i < 32; ++i) {
    poses.push_back(Trajectory(146, 0.3 * i));
    rewards.emplace_back(145, 1.0f);
  }
  reward_service::TaskRewardParams walk;  // Eq. 7's constants of a locomotion task
  reward_service::LookupTask("h1-walk-v0", walk);
  double best_rate = 0;
  for (int batch : {1, 8, 32}) {
    std::vector<reward_service::SegmentRequest> req(static_cast<size_t>(batch));
    for (int i = 0; i < batch; ++i) {
      auto& r = req[static_cast<size_t>(i)];
      r.pose = poses[static_cast<size_t>(i)];
      r.task_reward = rewards[static_cast<size_t>(i)];
      r.n_steps = 145;
      r.params = walk;
      r.seed = static_cast<uint64_t>(i);
    }
    std::vector<reward_service::SegmentLabels> out;
    labeler.Label(req, out);  // warm-up
    int64_t segments = 0;
    std::vector<double> latency;
    const auto t0 = Clock::now();
    while (Seconds(t0) < seconds) {
      const auto t = Clock::now();
      labeler.Label(req, out);
      latency.push_back(Seconds(t));
      segments += batch;
    }
    const double rate = static_cast<double>(segments) / Seconds(t0);
    best_rate = std::max(best_rate, rate);
    j["batches"].push_back({{"batch", batch},
                            {"segments_per_s", rate},
                            {"ms_per_segment", 1000 / rate},
                            {"batch_latency_ms_median", 1000 * flam::common::Median(latency)},
                            {"env_steps_per_s_covered", rate * 145}});
  }
  // Reference: one forward of a RoHM-PoseNet-sized network, batch 1, T = 143 frames + 1 token.
  torch::manual_seed(0);
  RohmSizedPoseNet rohm;
  rohm.eval();
  int64_t rohm_params = 0;
  for (const auto& p : rohm.parameters()) rohm_params += p.numel();
  torch::NoGradGuard no_grad;
  auto x = torch::randn({143, 1, 294}), c = torch::randn({143, 1, 294}),
       te = torch::randn({1, 512});
  rohm.forward(x, c, te);
  int calls = 0;
  const auto t0 = Clock::now();
  while (Seconds(t0) < seconds || calls < 3) {
    rohm.forward(x, c, te);
    ++calls;
  }
  const double rohm_ms = 1000 * Seconds(t0) / calls;
  const double ours_ms = 1000 / best_rate;
  j["reference_rohm_posenet_sized"] = {{"parameters", rohm_params},
                                       {"forward_ms_batch1", rohm_ms},
                                       {"calls_per_clip", 2200},
                                       {"clip_s_estimate", 2200 * rohm_ms / 1000}};
  j["ratio_our_segment_to_one_rohm_forward"] = ours_ms / rohm_ms;
  j["ratio_rohm_clip_to_our_segment"] = 2200 * rohm_ms / ours_ms;
  j["best_segments_per_s"] = best_rate;
  j["target_segments_per_s"] = 20;
  j["meets_target"] = best_rate >= 20;
  return j;
}

}  // namespace flam::bench
