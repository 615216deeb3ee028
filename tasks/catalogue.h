// The task catalogue: every task id the project runs, with what every process needs to know about
// it, in one place (docs/architecture.md §4). Actors build their envs from it (the env checks that
// the model gives the catalogued sizes), the reward service takes Eq. 7's constants from it, and
// the learner its network sizes and episode length, without linking the simulator.
//
// Plain data, no MuJoCo: the robots' physics stay in the model files, the reward terms in the
// task classes (actors/sim/locomotion_tasks.cc, manipulation_tasks.cc).
#pragma once

#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace flam::tasks {

// Locomotion and manipulation are Humanoid-Bench's two groups (they get different Eq. 7 q);
// control is the DMC task TD-MPC2 is anchored on, which has no stabilizing reward.
enum class Kind { kLocomotion, kManipulation, kControl };

std::string_view KindName(Kind k);

// What a task is, whatever robot performs it (docs/humanoid_bench.md).
struct TaskDef {
  std::string_view name;  // "walk"
  Kind kind;
  int episode_length;  // env steps until truncation
  double success_bar;  // the episode return Humanoid-Bench counts as solving the task
  // Shaping: the target speed (m/s) of the task's move term, for the tasks that have one
  // (stand 0, walk 1, run 5); 0 elsewhere.
  double move_speed = 0;
  // Eq. 7 (paper §IV-A, docs/reward.md §8): lambda, and q, the expected return; q = 0 means the
  // task has no stabilizing reward.
  double lambda = 0;
  double q = 0;
};

// A task id: a task on a robot, with the sizes its model gives.
struct TaskEntry {
  std::string id;     // "h1-walk-v0"
  std::string robot;  // "h1", "h1hand", "h1strong", "dmc"
  const TaskDef* def;
  int obs_dim;
  int action_dim;
};

class UnknownTask : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// Every task id, sorted by id.
std::span<const TaskEntry> AllTasks();

// The entry of `id`; throws UnknownTask naming the known ids.
const TaskEntry& FindTask(std::string_view id);
// The entry of `id`, or nullptr.
const TaskEntry* TryFindTask(std::string_view id);

// The definition of task `name` ("walk"); throws UnknownTask.
const TaskDef& FindTaskDef(std::string_view name);

// The names of the tasks of one kind, in the catalogue's order.
std::vector<std::string_view> TaskNames(Kind kind);

// "h1-walk-v0, h1-stand-v0, ...": every id, for error messages.
std::string KnownIds();

}  // namespace flam::tasks
