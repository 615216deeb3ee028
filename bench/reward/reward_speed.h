// Labelling throughput of the reward service's computation on one core (bench/reward): segments per
// second with the default prior at batch 1, 8 and 32, latency per batch, and in the same run one
// forward pass of a network of RoHM's published PoseNet size (8-layer transformer, d 512, 4 heads,
// FFN 1024, 144 tokens, 294 features; 17.8 M parameters, docs/motion_prior.md §1) as the reference
// point: RoHM needs 2,200 such calls per clip.
#pragma once

#include <nlohmann/json.hpp>

#include "reward_service/prior/motion_prior.h"
#include "reward_service/reward/stabilizing_reward.h"

namespace flam::bench {

// Measures each batch size for `seconds`; JSON with "batches", the reference and the ratios.
nlohmann::json MeasureRewardSpeed(reward_service::MotionPrior& prior,
                                  const reward_service::RewardConfig& config, double seconds);

}  // namespace flam::bench
