// The base of every Humanoid-Bench task on an H1 (locomotion_tasks.h, manipulation_tasks.h): the
// named robot quantities (HumanoidView), small_control, the term names and the success bar, and the
// stand-and-move terms most rewards share (docs/humanoid_bench.md §9).
#pragma once

#include <mujoco/mujoco.h>

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "actors/sim/humanoid.h"
#include "actors/sim/task.h"
#include "actors/sim/tolerance.h"
#include "tasks/catalogue.h"

namespace flam::sim {

class HumanoidTask : public Task {
 public:
  // `name`: the task's catalogue name (tasks/catalogue.h), which owns its episode length and bar.
  HumanoidTask(std::vector<std::string> terms, std::string_view name)
      : terms_(std::move(terms)), def_(tasks::FindTaskDef(name)) {}

  void Bind(const mjModel& m) override { view_.emplace(m); }
  const std::vector<std::string>& TermNames() const override { return terms_; }
  double SuccessBar() const override { return def_.success_bar; }
  int MaxEpisodeSteps() const override { return def_.episode_length; }

 protected:
  const HumanoidView& view() const { return *view_; }

  // The terms most tasks share (docs/humanoid_bench.md §9): standing, upright, their product,
  // small_control, move.
  struct StandMove {
    double standing, upright, stand_reward, small_control, move;
  };
  StandMove ComputeStandMove(const mjModel& m, const mjData& d, const Tolerance& standing,
                             const Tolerance& upright, const Tolerance& move) const {
    StandMove t;
    t.standing = standing(view().HeadHeight(d));
    t.upright = upright(view().TorsoUpright(d));
    t.stand_reward = t.standing * t.upright;
    t.small_control = small_control_(m, d);
    t.move = hb::MoveBonus(move(view().ComVelocity(d)[0]));
    return t;
  }

  std::optional<HumanoidView> view_;
  hb::SmallControl small_control_;
  std::vector<std::string> terms_;
  const tasks::TaskDef& def_;
};

// True if any contact satisfies `hit(geom1, geom2)` (the contact list is that of the last
// substep's forward pass, docs/humanoid_bench.md §8).
template <class Pred>
bool AnyContact(const mjData& d, Pred hit) {
  for (int i = 0; i < d.ncon; ++i) {
    if (hit(d.contact[i].geom1, d.contact[i].geom2)) return true;
  }
  return false;
}

}  // namespace flam::sim
