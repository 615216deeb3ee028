#include "learner/apps/episode_labeler.h"

#include <algorithm>
#include <vector>

#include "idl/robot_pose.h"

namespace flam::learner {

FlamEpisodeLabeler::FlamEpisodeLabeler(const FlamRewardSettings& settings,
                                       const std::string& task_id, int max_episode_steps,
                                       uint64_t run_seed)
    : settings_(settings), run_seed_(run_seed) {
  if (!reward::LookupTask(settings.reward.equations, task_id, params_)) {
    throw common::ConfigError("task '" + task_id +
                              "' is in neither reward.locomotion_tasks nor "
                              "reward.manipulation_tasks, so it has no Eq. 7 constants (q)");
  }
  if (settings.lambda >= 0) params_.lambda = settings.lambda;
  // l_e of Eq. 7 is the task's own episode length (500 for push and basketball).
  params_.max_episode_length = max_episode_steps;
  prior_ = reward::MotionPrior::Load(settings.reward.prior);
  labeler_ = std::make_unique<reward::SegmentLabeler>(*prior_, settings.reward.equations);
}

FlamEpisodeLabeler::~FlamEpisodeLabeler() = default;

std::string FlamEpisodeLabeler::prior_version() const { return prior_->version(); }

double FlamEpisodeLabeler::Label(uint64_t episode, std::span<const float> poses,
                                 std::span<const float> task_reward, std::span<float> reward) {
  constexpr size_t kDim = msg::kRobotPoseDim;
  const auto steps = static_cast<int>(task_reward.size());
  if (poses.size() != (task_reward.size() + 1) * kDim || reward.size() != task_reward.size()) {
    throw std::invalid_argument("FlamEpisodeLabeler: poses, task rewards and rewards disagree");
  }
  std::vector<reward::SegmentRequest> requests;
  for (int start = 0, k = 0; start < steps; start += settings_.segment_steps, ++k) {
    const int n = std::min(settings_.segment_steps, steps - start);
    reward::SegmentRequest& r = requests.emplace_back();
    r.pose = poses.subspan(static_cast<size_t>(start) * kDim, static_cast<size_t>(n + 1) * kDim);
    r.task_reward = task_reward.subspan(static_cast<size_t>(start), static_cast<size_t>(n));
    r.n_steps = n;
    r.params = params_;
    r.seed = reward::SegmentSeed(run_seed_, /*actor_id=*/0, episode, static_cast<uint32_t>(k));
  }
  std::vector<reward::SegmentLabels> labels;
  labeler_->Label(requests, labels);
  double stab_return = 0;
  for (size_t i = 0, t = 0; i < labels.size(); ++i) {
    for (int j = 0; j < requests[i].n_steps; ++j, ++t) {
      reward[t] = labels[i].reward[static_cast<size_t>(j)];
      stab_return += labels[i].stab_reward[static_cast<size_t>(j)];
    }
  }
  return stab_return;
}

}  // namespace flam::learner
