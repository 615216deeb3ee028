// Whether the stabilizing reward pays the robot for being stable, measured on the H1 itself
// (docs/reward.md, "Measuring the reward"). Every rollout is labelled the way the reward service
// labels an actor's segments (reward_service::LabelEpisode: segments of 145 steps, R_S of a
// transition is that of the state it reached):
//  - the Humanoid-Bench keyframe held still for 145 steps;
//  - random upright, feet-flat postures (reward/prior/stable_windows.h), each held for 145 steps;
//  - supported rollouts: the simulated H1 with its base held by a support and small scripted
//    motions (actors/sim/scripted_motion.h): stable by construction;
//  - falls: the simulated H1 without support under zero and random actions until it terminates;
//    its frames are binned by torso tilt and pelvis height, "fallen" being tilt > 45 deg or
//    pelvis < 0.5 m;
//  - optionally, held-out human clips (reward_service::EvaluateSeparation), per motion type.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "reward_service/prior/motion_prior.h"
#include "reward_service/reward/stabilizing_reward.h"

namespace flam::bench {

struct QualityOptions {
  int postures = 16;           // random upright postures
  int supported_episodes = 6;  // supported rollouts
  int supported_steps = 435;   // steps each (3 segments)
  int falls_per_policy = 4;    // unsupported rollouts per policy (zero, random)
  std::string mocap_dir;       // held-out human clips from here (empty: skipped)
  int heldout_windows = 24;    // per motion type
  uint64_t seed = 2024;        // rollouts, postures and the labels' run seed
};

// Fractions and AUROCs of one distance: JSON with keyframe, postures, supported, falls (bins,
// fallen_rewarded, auroc_stable_vs_fallen) and, with a mocap dir, human_heldout.
nlohmann::json MeasureRewardQuality(reward_service::MotionPrior& prior,
                                    const reward_service::RewardConfig& config,
                                    const QualityOptions& options);

// The thresholds the default distance must meet (docs/reward.md): keyframe, postures and
// supported frames rewarded >= 0.8, fallen frames <= 0.05, AUROC stable vs fallen >= 0.9, and with
// human clips: clean rewarded >= 0.95, AUROC against the test corruptions >= 0.97 pooled and per
// type. Returns the failed checks ("" when all pass).
std::string CheckRewardQuality(const nlohmann::json& quality);

}  // namespace flam::bench
