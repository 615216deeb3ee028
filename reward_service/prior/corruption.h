// Corruptions of clean motion: what the prior learns to undo during training, and what the
// separation test applies to held-out clips. All act on local joint rotations (and the root) of a
// window of poses; randomness comes from the caller's generator only.
//
// The training mix (docs/reward.md, "Training data") keeps what is plausible: most corrupted
// windows carry small noise only (as RoHM trains with 1-2 deg and 1-3 cm), so the prior learns to
// return a plausible window as it is; the rest are what a stable body never does: tipping or
// falling over, joints turned where no human joint turns (thighs twisted, knees and elbows bent
// sideways), and per-frame jitter. Nothing plausible (a bent elbow, a raised arm, bent knees) is
// ever a corruption, so the prior has no reason to rebuild it.
#pragma once

#include <random>
#include <string_view>
#include <vector>

#include "common/config.h"
#include "reward_service/skeleton/skeleton.h"

namespace flam::reward_service {

struct CorruptionConfig {
  double p_clean = 0.25;  // windows left as they are
  // Relative weights of the corruption kinds (a corrupted window draws one, and a second with
  // p_second).
  double w_small_noise = 0.45;
  double w_tip = 0.25;
  double w_impossible = 0.15;
  double w_jitter = 0.15;
  double p_second = 0.2;
  double small_noise_min_deg = 0.5;  // joint noise std U(min, max), smooth or per frame
  double small_noise_max_deg = 3;
  double root_noise_max_m = 0.03;  // root position offset U(0, max) per axis
  double tip_min_deg = 30;         // tipped or falling body: angle U(min, max)
  double tip_max_deg = 110;
  double impossible_min_deg = 45;  // twisted thigh, sideways knee or elbow: U(min, max)
  double impossible_max_deg = 90;
  double jitter_min_deg = 8;  // per-frame noise std U(min, max) on every driven joint
  double jitter_max_deg = 25;

  template <class V>
  void Visit(V& v) {
    using common::Range;
    v.Field("p_clean", p_clean, "fraction of training windows left uncorrupted",
            Range<double>{0, 1});
    v.Field("w_small_noise", w_small_noise, "weight of small joint and root noise",
            Range<double>{0, 100});
    v.Field("w_tip", w_tip, "weight of a tipped or falling body", Range<double>{0, 100});
    v.Field("w_impossible", w_impossible,
            "weight of joints turned where no human joint turns (thigh twist, sideways knee/elbow)",
            Range<double>{0, 100});
    v.Field("w_jitter", w_jitter, "weight of per-frame jitter", Range<double>{0, 100});
    v.Field("p_second", p_second, "probability of a second corruption", Range<double>{0, 1});
    v.Field("small_noise_min_deg", small_noise_min_deg, "smallest small-noise std (deg)",
            Range<double>{0, 90});
    v.Field("small_noise_max_deg", small_noise_max_deg, "largest small-noise std (deg)",
            Range<double>{0, 90});
    v.Field("root_noise_max_m", root_noise_max_m, "largest root offset per axis (m)",
            Range<double>{0, 1});
    v.Field("tip_min_deg", tip_min_deg, "smallest body tip (deg)", Range<double>{0, 180});
    v.Field("tip_max_deg", tip_max_deg, "largest body tip (deg)", Range<double>{0, 180});
    v.Field("impossible_min_deg", impossible_min_deg, "smallest impossible joint turn (deg)",
            Range<double>{0, 180});
    v.Field("impossible_max_deg", impossible_max_deg, "largest impossible joint turn (deg)",
            Range<double>{0, 180});
    v.Field("jitter_min_deg", jitter_min_deg, "smallest jitter std (deg)", Range<double>{0, 90});
    v.Field("jitter_max_deg", jitter_max_deg, "largest jitter std (deg)", Range<double>{0, 90});
  }
};

// The corruptions the separation test reports (legs twisted, body tipped over, joints shaken).
enum class TestCorruption { kLegsTwisted, kBodyTipped, kJointsShaken };
inline constexpr TestCorruption kTestCorruptions[] = {
    TestCorruption::kLegsTwisted, TestCorruption::kBodyTipped, TestCorruption::kJointsShaken};
std::string_view TestCorruptionName(TestCorruption c);

// Training corruption: with probability p_clean nothing, else one kind drawn by weight (and a
// second with p_second). Only the first `valid` frames are touched.
void CorruptForTraining(std::vector<BodyPose>& window, int valid, const CorruptionConfig& config,
                        std::mt19937_64& rng);

// Test corruption: legs twisted 60-90 deg about the thighs, body tipped 60-90 deg about a random
// horizontal axis, or every robot-driven joint shaken with 20 deg per-frame noise.
void CorruptForTest(std::vector<BodyPose>& window, int valid, TestCorruption kind,
                    std::mt19937_64& rng);

}  // namespace flam::reward_service
