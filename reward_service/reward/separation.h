// How well the prior separates stable from unstable motion: held-out clean windows against the
// same windows corrupted (legs twisted, body tipped over, joints shaken, and the instability
// corruptions of the training mix), scored per frame, pooled and per motion type.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "reward_service/motion/clip.h"
#include "reward_service/prior/corruption.h"
#include "reward_service/reward/window_scorer.h"

namespace flam::reward_service {

struct SeparationGroup {
  int64_t frames = 0;         // frames per condition
  double clean_rewarded = 0;  // fraction of clean frames with R_S > 0
  double clean_mean_f_s = 0;
  std::array<double, 3> corrupted_rewarded{};  // per TestCorruption
  std::array<double, 3> auroc{};               // AUROC of F_S, clean vs each corruption
  double auroc_all = 0;                        // clean vs all three
  double training_mix_rewarded = 0;            // the training mix's tip/impossible/jitter kinds
  double auroc_training_mix = 0;
};

struct SeparationResult {
  SeparationGroup pooled;
  std::map<std::string, SeparationGroup> by_type;  // Clip::motion_type ("" -> "other")
  std::string ToJson() const;
};

// AUROC of scores: P(positive > negative) + P(tie) / 2.
double Auroc(const std::vector<float>& positive, const std::vector<float>& negative);

// Samples `windows` full-length windows per motion type from `clips` (seeded by `seed`), scores
// them clean, under each test corruption and under `training_mix` without its clean share and its
// small noise (what the prior is trained to keep).
SeparationResult EvaluateSeparation(WindowScorer& scorer, const std::vector<Clip>& clips,
                                    int windows, uint64_t seed,
                                    const CorruptionConfig& training_mix = {});

}  // namespace flam::reward_service
