// The 14 Humanoid-Bench locomotion tasks of the FLAM paper (docs/humanoid_bench.md §10), each a
// Task with the reference's observation, reward terms, termination and randomisation.
#pragma once

#include <memory>
#include <string_view>
#include <vector>

#include "actors/sim/task.h"

namespace flam::sim {

// The task named `name` (one of tasks::TaskNames(tasks::Kind::kLocomotion), tasks/catalogue.h),
// unbound. Throws std::invalid_argument otherwise.
std::unique_ptr<Task> MakeLocomotionTask(std::string_view name);

}  // namespace flam::sim
