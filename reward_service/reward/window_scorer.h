// Eqs. 2-5 over windows of human motion: canonicalise, reconstruct with the prior (batched), and
// score every frame against its reconstruction. Windows shorter than the prior's length are padded
// by repeating their last frame (a held pose); padded frames get no score.
#pragma once

#include <array>
#include <span>
#include <vector>

#include "reward_service/prior/motion_prior.h"
#include "reward_service/reward/stabilizing_reward.h"

namespace flam::reward_service {

// What the prior made of one frame, for pictures (the reward view): joint positions of the mapped
// pose and of its reconstruction in the window's canonical frame (x, y relative to the pelvis of
// the frame, z height above the floor; m), and Eq. 4's verdict per joint.
struct FrameView {
  std::array<Vec3, kNumJoints> mapped{};
  std::array<Vec3, kNumJoints> reconstructed{};
  JointMarks marks{};
};

class WindowScorer {
 public:
  // Throws common::ConfigError for an inconsistent config (ParseDistance).
  WindowScorer(MotionPrior& prior, RewardConfig config)
      : prior_(prior), config_(std::move(config)), distance_(ParseDistance(config_)) {}

  // windows[i]: 1..frames states (the mapped motion); seeds[i]: its noise seed.
  // out[i][f]: the score of windows[i][f]; views (when given) [i][f] what it was computed from.
  void Score(const std::vector<std::vector<BodyState>>& windows, std::span<const uint64_t> seeds,
             std::vector<std::vector<FrameScore>>& out,
             std::vector<std::vector<FrameView>>* views = nullptr);

  const RewardConfig& config() const { return config_; }
  MotionPrior& prior() { return prior_; }

 private:
  MotionPrior& prior_;
  RewardConfig config_;
  Distance distance_;
  std::vector<float> cond_, recon_;  // reused across calls
};

// Frame ranges that cover frames [begin, end) of a sequence with windows of `window` frames:
// consecutive windows, the last one aligned to the end (overlapping its predecessor) when the
// sequence is longer than one window; a single short window otherwise. Each frame is scored by the
// first window that covers it.
struct WindowSpan {
  int start;         // first frame of the window
  int length;        // frames in it (<= window)
  int first_scored;  // frames before this one were scored by an earlier window
};
std::vector<WindowSpan> TileWindows(int begin, int end, int window);

}  // namespace flam::reward_service
