#include "learner/service/task_dims.h"

#include "tasks/catalogue.h"

namespace flam::learner {

TaskDims ResolveTaskDims(const LearnerSettings& s, const std::string& task) {
  TaskDims dims{s.obs_dim, s.action_dim, s.episode_length};
  if (dims.obs_dim > 0 && dims.action_dim > 0 && dims.episode_length > 0) return dims;
  const tasks::TaskEntry* entry = tasks::TryFindTask(task);
  if (entry == nullptr) {
    throw common::ConfigError(
        "task '" + task +
        "' is not in the task catalogue (tasks/catalogue.cc; known ids: " + tasks::KnownIds() +
        "): set learner.obs_dim, learner.action_dim and "
        "learner.episode_length for it");
  }
  if (dims.obs_dim == 0) dims.obs_dim = entry->obs_dim;
  if (dims.action_dim == 0) dims.action_dim = entry->action_dim;
  if (dims.episode_length == 0) dims.episode_length = entry->def->episode_length;
  return dims;
}

}  // namespace flam::learner
