#include "learner/apps/episode_labeler.h"

#include <stdexcept>

namespace flam::learner {

double EffectiveLambda(double lambda, const std::string& task_id) {
  if (lambda >= 0) return lambda;
  reward_service::TaskRewardParams p;
  return reward_service::LookupTask(task_id, p) ? p.lambda : 0.0;
}

FlamEpisodeLabeler::FlamEpisodeLabeler(const FlamRewardSettings& settings,
                                       const std::string& task_id, int segment_steps,
                                       uint64_t run_seed)
    : settings_(settings), segment_steps_(segment_steps), run_seed_(run_seed) {
  if (!reward_service::LookupTask(task_id, params_)) {
    throw common::ConfigError("task '" + task_id +
                              "' has no stabilizing reward (no Eq. 7 q in the task catalogue, "
                              "tasks/catalogue.cc); train it with --lambda 0");
  }
  params_.lambda = EffectiveLambda(settings.lambda, task_id);
  prior_ = reward_service::MotionPrior::Load(settings.reward.prior);
  labeler_ = std::make_unique<reward_service::SegmentLabeler>(*prior_, settings.reward.equations);
}

FlamEpisodeLabeler::~FlamEpisodeLabeler() = default;

std::string FlamEpisodeLabeler::prior_version() const { return prior_->version(); }

double FlamEpisodeLabeler::Label(uint64_t episode, std::span<const float> poses,
                                 std::span<const float> task_reward, std::span<float> reward) {
  if (reward.size() != task_reward.size()) {
    throw std::invalid_argument("FlamEpisodeLabeler: task rewards and rewards disagree");
  }
  reward_service::EpisodeLabels labels;
  reward_service::LabelEpisode(*labeler_, poses, {}, task_reward, params_, run_seed_,
                               /*actor_id=*/0, episode, segment_steps_, labels);
  double stab_return = 0;
  for (size_t t = 0; t < reward.size(); ++t) {
    reward[t] = labels.reward[t];
    stab_return += labels.stab_reward[t];
  }
  return stab_return;
}

}  // namespace flam::learner
