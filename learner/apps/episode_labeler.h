// FLAM's training reward in flam-train-local (no DDS): each finished episode is cut into segments
// of segment_steps steps as an actor would publish them (never spanning episodes), every segment is
// labelled by the stabilizing-reward library exactly as the reward service labels it (same prior,
// Eqs. 3-5 and 7 with l_e = 1000 for every task, the same per-segment noise seed for actor 0;
// reward_service::LabelEpisode), and the learner's reward is R_T + lambda * q / l_e * R_S. lambda 0
// is plain TD-MPC2 (nothing is labelled unless stab_metrics asks for R_S to be logged).
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "common/config.h"
#include "learner/train/trainer.h"
#include "reward_service/prior/motion_prior.h"
#include "reward_service/reward/segment_labeler.h"
#include "reward_service/reward/stabilizing_reward.h"
#include "reward_service/service/reward_config.h"

namespace flam::learner {

// The FLAM keys of flam-train-local's config: lambda and stab_metrics in the `learner` section
// (Visit), the prior and the Eq. 3-5 constants in the `reward` section (`reward`), under the run
// file's names.
struct FlamRewardSettings {
  // `reward:` — the same keys as the run file's reward section (prior, Eq. 3-5 constants).
  struct Reward {
    // The reward service's DDIM step count, so both label alike.
    reward_service::PriorOptions prior = [] {
      reward_service::PriorOptions p;
      p.sample_steps = reward_service::kServiceSampleSteps;
      return p;
    }();
    reward_service::RewardConfig equations;
    template <class V>
    void Visit(V& v) {
      v.Section("prior", prior);
      equations.Visit(v);
    }
  };
  double lambda = common::kTaskLambda;
  bool stab_metrics = false;  // label with lambda 0 too, to log R_S (not trained on)
  Reward reward;

  // The `learner` section's FLAM keys.
  template <class V>
  void Visit(V& v) {
    common::VisitLambda(v, lambda);
    v.Field("stab_metrics", stab_metrics,
            "compute and log R_S (train.csv stab_return) also when lambda is 0; the training "
            "reward stays R_T");
  }
};

// The lambda a run trains with: `lambda` itself when >= 0, else the task's (0 for a task without
// a stabilizing reward).
double EffectiveLambda(double lambda, const std::string& task_id);

class FlamEpisodeLabeler final : public EpisodeLabeler {
 public:
  // Labels episodes in segments of `segment_steps` (run.segment_steps, l_s). Throws
  // common::ConfigError when the task has no Eq. 7 constants, reward_service::ModelFileError for a
  // bad prior.
  FlamEpisodeLabeler(const FlamRewardSettings& settings, const std::string& task_id,
                     int segment_steps, uint64_t run_seed);
  ~FlamEpisodeLabeler() override;

  double Label(uint64_t episode, std::span<const float> poses, std::span<const float> task_reward,
               std::span<float> reward) override;

  const reward_service::TaskRewardParams& params() const { return params_; }
  std::string prior_version() const;

 private:
  FlamRewardSettings settings_;
  reward_service::TaskRewardParams params_;
  int segment_steps_;
  uint64_t run_seed_;
  std::unique_ptr<reward_service::MotionPrior> prior_;
  std::unique_ptr<reward_service::SegmentLabeler> labeler_;
};

}  // namespace flam::learner
