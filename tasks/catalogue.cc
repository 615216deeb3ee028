#include "tasks/catalogue.h"

#include <algorithm>
#include <array>

namespace flam::tasks {
namespace {

constexpr Kind kLoco = Kind::kLocomotion;
constexpr Kind kManip = Kind::kManipulation;

// Episode lengths and success bars: Humanoid-Bench's env registrations (docs/humanoid_bench.md
// §10-§12); move speeds: its Stand/Walk/Run classes (§10); lambda 0.5 for crawl and the sit tasks,
// 1 elsewhere, q 750 for locomotion and 350 for manipulation: paper §IV-A (docs/reward.md §8).
// Cart-pole: TD-MPC2's DMC task (500 steps of action repeat 2); its bar is the return the official
// runs reach by 100k steps (docs/tdmpc2.md §10).
constexpr std::array kDefs = {
    TaskDef{"stand", kLoco, 1000, 800, 0, 1, 750},
    TaskDef{"walk", kLoco, 1000, 700, 1, 1, 750},
    TaskDef{"run", kLoco, 1000, 700, 5, 1, 750},
    TaskDef{"reach", kLoco, 1000, 12000, 0, 1, 750},
    TaskDef{"hurdle", kLoco, 1000, 700, 0, 1, 750},
    TaskDef{"crawl", kLoco, 1000, 700, 0, 0.5, 750},
    TaskDef{"maze", kLoco, 1000, 1200, 0, 1, 750},
    TaskDef{"sit_simple", kLoco, 1000, 750, 0, 0.5, 750},
    TaskDef{"sit_hard", kLoco, 1000, 750, 0, 0.5, 750},
    TaskDef{"balance_simple", kLoco, 1000, 800, 0, 1, 750},
    TaskDef{"balance_hard", kLoco, 1000, 800, 0, 1, 750},
    TaskDef{"stair", kLoco, 1000, 700, 0, 1, 750},
    TaskDef{"slide", kLoco, 1000, 700, 0, 1, 750},
    TaskDef{"pole", kLoco, 1000, 700, 0, 1, 750},
    TaskDef{"door", kManip, 1000, 600, 0, 1, 350},
    TaskDef{"push", kManip, 500, 700, 0, 1, 350},
    TaskDef{"cabinet", kManip, 1000, 2500, 0, 1, 350},
    TaskDef{"truck", kManip, 1000, 3000, 0, 1, 350},
    TaskDef{"package", kManip, 1000, 1500, 0, 1, 350},
    TaskDef{"basketball", kManip, 500, 1200, 0, 1, 350},
    TaskDef{"highbar_hard", kManip, 1000, 750, 0, 1, 350},
    TaskDef{"cartpole-swingup", Kind::kControl, 500, 800, 0, 0, 0},
};

// Observation sizes: qpos + qvel of the robot (h1 51, h1hand and h1strong 151) and whatever the
// task adds (a goal, objects, a table); action sizes: the robot's actuators (19 / 61).
struct Row {
  const char* robot;
  const char* task;
  int obs_dim;
  int action_dim;
};
constexpr std::array kRows = {
    Row{"dmc", "cartpole-swingup", 5, 1},  // cart, cos/sin of the pole angle, two velocities
    Row{"h1", "stand", 51, 19},
    Row{"h1", "walk", 51, 19},
    Row{"h1", "run", 51, 19},
    Row{"h1", "reach", 57, 19},
    Row{"h1", "hurdle", 51, 19},
    Row{"h1", "crawl", 51, 19},
    Row{"h1", "maze", 51, 19},
    Row{"h1", "sit_simple", 51, 19},
    Row{"h1", "sit_hard", 64, 19},
    Row{"h1", "balance_simple", 64, 19},
    Row{"h1", "balance_hard", 77, 19},
    Row{"h1", "stair", 51, 19},
    Row{"h1", "slide", 51, 19},
    Row{"h1", "pole", 51, 19},
    Row{"h1hand", "stand", 151, 61},
    Row{"h1hand", "walk", 151, 61},
    Row{"h1hand", "run", 151, 61},
    Row{"h1hand", "reach", 157, 61},
    Row{"h1hand", "hurdle", 151, 61},
    Row{"h1hand", "crawl", 151, 61},
    Row{"h1hand", "maze", 151, 61},
    Row{"h1hand", "sit_simple", 151, 61},
    Row{"h1hand", "sit_hard", 164, 61},
    Row{"h1hand", "balance_simple", 164, 61},
    Row{"h1hand", "balance_hard", 177, 61},
    Row{"h1hand", "stair", 151, 61},
    Row{"h1hand", "slide", 151, 61},
    Row{"h1hand", "pole", 151, 61},
    Row{"h1hand", "door", 155, 61},
    Row{"h1hand", "push", 163, 61},
    Row{"h1hand", "cabinet", 213, 61},
    Row{"h1hand", "truck", 216, 61},
    Row{"h1hand", "package", 173, 61},
    Row{"h1hand", "basketball", 164, 61},
    // Humanoid-Bench runs highbar_hard only on h1strong (stronger arm motors).
    Row{"h1strong", "highbar_hard", 151, 61},
};

const std::vector<TaskEntry>& Entries() {
  static const std::vector<TaskEntry> entries = [] {
    std::vector<TaskEntry> out;
    for (const Row& r : kRows) {
      const TaskDef& def = FindTaskDef(r.task);
      const std::string id = std::string(r.robot) + "-" + r.task + "-v0";
      out.push_back({id, r.robot, &def, r.obs_dim, r.action_dim});
    }
    std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.id < b.id; });
    return out;
  }();
  return entries;
}

}  // namespace

std::string_view KindName(Kind k) {
  switch (k) {
    case Kind::kLocomotion:
      return "locomotion";
    case Kind::kManipulation:
      return "manipulation";
    case Kind::kControl:
      return "control";
  }
  return "?";
}

std::span<const TaskEntry> AllTasks() { return Entries(); }

const TaskEntry* TryFindTask(std::string_view id) {
  const auto& e = Entries();
  const auto it = std::lower_bound(e.begin(), e.end(), id,
                                   [](const TaskEntry& a, std::string_view b) { return a.id < b; });
  return it != e.end() && it->id == id ? &*it : nullptr;
}

const TaskEntry& FindTask(std::string_view id) {
  if (const TaskEntry* e = TryFindTask(id)) return *e;
  throw UnknownTask("unknown task id '" + std::string(id) + "'; known ids: " + KnownIds());
}

const TaskDef& FindTaskDef(std::string_view name) {
  for (const TaskDef& d : kDefs) {
    if (d.name == name) return d;
  }
  throw UnknownTask("unknown task '" + std::string(name) + "'");
}

std::vector<std::string_view> TaskNames(Kind kind) {
  std::vector<std::string_view> out;
  for (const TaskDef& d : kDefs) {
    if (d.kind == kind) out.push_back(d.name);
  }
  return out;
}

std::string KnownIds() {
  std::string known;
  for (const TaskEntry& e : Entries()) known += (known.empty() ? "" : ", ") + e.id;
  return known;
}

}  // namespace flam::tasks
