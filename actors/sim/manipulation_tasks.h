// The Humanoid-Bench manipulation tasks of the FLAM paper on the H1 with hands
// (docs/humanoid_bench.md §11; humanoid_bench/envs/<task>.py): door, push, cabinet, truck, package,
// basketball and highbar_hard, each a Task with the reference's observation, reward terms,
// termination, episode length and randomisation (drawn from the env's seed).
//
// Reference quirks that change returns are kept: cabinet's stage-5 reward of 1000 per step is never
// paid (the episode ends in the step that completes stage 4); basketball switches to its throwing
// reward on the ball's first contact with anything, the floor included; truck's event loops skip
// the package after one that changes list in the same step (Python's remove-while-iterating).
// Fixed, because they make an episode depend on the ones before it: truck's bookkeeping (packages
// on the truck, picked up, on the table; initial heights) is reset with every episode, where the
// reference keeps it for the env's lifetime; highbar_hard never adds reset noise, where the
// reference adds it to the first episode only (it zeroes `randomness` inside its own reset).
// Package's first observation sees the newly drawn destination (the reference's is stale: it moves
// the body after the last mj_forward of its reset).
#pragma once

#include <memory>
#include <string_view>
#include <vector>

#include "actors/sim/task.h"

namespace flam::sim {

// The task named `name` (one of tasks::TaskNames(tasks::Kind::kManipulation), tasks/catalogue.h),
// unbound. Throws std::invalid_argument otherwise.
std::unique_ptr<Task> MakeManipulationTask(std::string_view name);

}  // namespace flam::sim
