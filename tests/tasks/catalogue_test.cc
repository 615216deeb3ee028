#include "tasks/catalogue.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>

namespace flam::tasks {
namespace {

TEST(TaskCatalogueTest, HoldsTheThirtySixIdsTheProjectRunsEachOnce) {
  std::set<std::string> ids;
  for (const TaskEntry& e : AllTasks()) {
    EXPECT_TRUE(ids.insert(e.id).second) << e.id;
    EXPECT_EQ(e.id, e.robot + "-" + std::string(e.def->name) + "-v0");
    EXPECT_GT(e.obs_dim, 0) << e.id;
    EXPECT_GT(e.action_dim, 0) << e.id;
  }
  // 14 locomotion tasks on h1 and h1hand, 7 manipulation tasks, cart-pole.
  EXPECT_EQ(ids.size(), 36u);
  EXPECT_EQ(TaskNames(Kind::kLocomotion).size(), 14u);
  EXPECT_EQ(TaskNames(Kind::kManipulation).size(), 7u);
  EXPECT_TRUE(std::is_sorted(AllTasks().begin(), AllTasks().end(),
                             [](const auto& a, const auto& b) { return a.id < b.id; }));
}

TEST(TaskCatalogueTest, FindsIdsAndNamesTheKnownOnesForAnUnknownId) {
  const TaskEntry& walk = FindTask("h1-walk-v0");
  EXPECT_EQ(walk.robot, "h1");
  EXPECT_EQ(walk.def->name, "walk");
  EXPECT_EQ(&FindTaskDef("walk"), walk.def);
  EXPECT_EQ(TryFindTask("h1-juggle-v0"), nullptr);
  try {
    FindTask("h1-juggle-v0");
    FAIL() << "an unknown id was found";
  } catch (const UnknownTask& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("h1-juggle-v0"), std::string::npos) << what;
    EXPECT_NE(what.find("h1hand-push-v0"), std::string::npos) << what;
  }
  EXPECT_THROW(FindTaskDef("juggle"), UnknownTask);
}

TEST(TaskCatalogueTest, EquationSevenConstantsAreThePapers) {
  // Paper §IV-A: lambda 1, 0.5 for crawl and the sit tasks; q 750 for locomotion, 350 for
  // manipulation.
  for (const TaskEntry& e : AllTasks()) {
    const TaskDef& d = *e.def;
    if (d.kind == Kind::kControl) {
      EXPECT_EQ(d.q, 0) << e.id << ": the control task has no stabilizing reward";
      continue;
    }
    const bool reduced = d.name == "crawl" || d.name == "sit_simple" || d.name == "sit_hard";
    EXPECT_EQ(d.lambda, reduced ? 0.5 : 1.0) << e.id;
    EXPECT_EQ(d.q, d.kind == Kind::kLocomotion ? 750 : 350) << e.id;
  }
}

TEST(TaskCatalogueTest, ShapingAndLengthsAreHumanoidBenchs) {
  // Humanoid-Bench's Stand/Walk/Run speeds (0, 1, 5 m/s) and bars (800, 700, 700); push and
  // basketball are its two 500-step tasks; cart-pole is DMC's 500 steps of action repeat 2.
  EXPECT_EQ(FindTaskDef("stand").move_speed, 0);
  EXPECT_EQ(FindTaskDef("walk").move_speed, 1);
  EXPECT_EQ(FindTaskDef("run").move_speed, 5);
  EXPECT_EQ(FindTaskDef("stand").success_bar, 800);
  EXPECT_EQ(FindTaskDef("walk").success_bar, 700);
  EXPECT_EQ(FindTaskDef("run").success_bar, 700);
  for (const TaskEntry& e : AllTasks()) {
    const bool short_episodes =
        e.def->name == "push" || e.def->name == "basketball" || e.def->kind == Kind::kControl;
    EXPECT_EQ(e.def->episode_length, short_episodes ? 500 : 1000) << e.id;
  }
}

}  // namespace
}  // namespace flam::tasks
