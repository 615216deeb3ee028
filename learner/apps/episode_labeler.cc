#include "learner/apps/episode_labeler.h"

#include <stdexcept>

namespace flam::learner {

FlamEpisodeLabeler::FlamEpisodeLabeler(const FlamRewardSettings& settings,
                                       const std::string& task_id, uint64_t run_seed)
    : settings_(settings), run_seed_(run_seed) {
  if (!reward::LookupTask(settings.reward.equations, task_id, params_)) {
    throw common::ConfigError("task '" + task_id +
                              "' is in neither reward.locomotion_tasks nor "
                              "reward.manipulation_tasks, so it has no Eq. 7 constants (q)");
  }
  if (settings.lambda >= 0) params_.lambda = settings.lambda;
  prior_ = reward::MotionPrior::Load(settings.reward.prior);
  labeler_ = std::make_unique<reward::SegmentLabeler>(*prior_, settings.reward.equations);
}

FlamEpisodeLabeler::~FlamEpisodeLabeler() = default;

std::string FlamEpisodeLabeler::prior_version() const { return prior_->version(); }

double FlamEpisodeLabeler::Label(uint64_t episode, std::span<const float> poses,
                                 std::span<const float> task_reward, std::span<float> reward) {
  if (reward.size() != task_reward.size()) {
    throw std::invalid_argument("FlamEpisodeLabeler: task rewards and rewards disagree");
  }
  reward::EpisodeLabels labels;
  reward::LabelEpisode(*labeler_, poses, {}, task_reward, params_, run_seed_, /*actor_id=*/0,
                       episode, settings_.segment_steps, labels);
  double stab_return = 0;
  for (size_t t = 0; t < reward.size(); ++t) {
    reward[t] = labels.reward[t];
    stab_return += labels.stab_reward[t];
  }
  return stab_return;
}

}  // namespace flam::learner
