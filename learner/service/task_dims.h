// The sizes the learner needs before any data arrives: observation and action dims (the network
// shapes) and the episode length (discount heuristic, seed_steps). Explicit learner.obs_dim /
// action_dim / episode_length win; the rest come from the task catalogue (tasks/catalogue.h), so
// the learner needs no simulator.
#pragma once

#include <string>

#include "learner/service/learner_config.h"

namespace flam::learner {

struct TaskDims {
  int obs_dim = 0;
  int action_dim = 0;
  int episode_length = 0;
};

// Throws common::ConfigError naming the missing keys when a size is 0 and the task is not
// catalogued.
TaskDims ResolveTaskDims(const LearnerSettings& settings, const std::string& task);

}  // namespace flam::learner
