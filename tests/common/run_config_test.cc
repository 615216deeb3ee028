#include "common/run_config.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string_view>

#include "common/config.h"

namespace flam::common {
namespace {

// A process's view of the shared run file: its own sections, the others ignored.
struct ActorView {
  RunSection run;
  int envs = 1;
  template <class V>
  void Visit(V& v) {
    v.Section("run", run);
    v.Field("envs", envs, "environments");
    v.Ignore("learner");
  }
};

TEST(RunConfigTest, TheRunSectionLoadsTaskAndSeed) {
  ActorView view;
  LoadConfigFromString(view, "run: {task: h1-walk-v0, seed: 9}\nlearner: {steps: 3}\n",
                       {"run.seed=11"});
  EXPECT_EQ(view.run.task, "h1-walk-v0");
  EXPECT_EQ(view.run.seed, 11u);
  EXPECT_THROW(LoadConfigFromString(view, "run: {tsak: x}\n"), ConfigError);
}

// A process that reads the run section and ignores every other one through the one section list.
struct RunOnlyView {
  RunSection run;
  template <class V>
  void Visit(V& v) {
    v.Section("run", run);
    IgnoreOtherSections(v, {"run"});
  }
};

TEST(RunConfigTest, OtherSectionsAreIgnoredButTheOwnOnesStayStrict) {
  RunOnlyView view;
  LoadConfigFromString(view,
                       "run: {seed: 4}\ntransport: {dds: cyclone}\nactor: {envs: 2}\n"
                       "reward: {workers: 1}\nlearner: {steps: 3}\nlaunch: {actors: 2}\n",
                       {"learner.steps=9"});  // another process's override does nothing here
  EXPECT_EQ(view.run.seed, 4u);
  EXPECT_THROW(LoadConfigFromString(view, "", {"run.sede=3"}), ConfigError);
  EXPECT_THROW(LoadConfigFromString(view, "runs: {seed: 4}\n"), ConfigError);
  struct Ignorer {
    void Ignore(std::string_view) {}
  } ignorer;
  EXPECT_THROW(IgnoreOtherSections(ignorer, {"runn"}), std::logic_error);
}

TEST(RunConfigTest, AdmittedActorIdsAreAnIdListCheckedWhereverTheyAreSet) {
  ActorView view;
  LoadConfigFromString(view, "run: {actor_ids: '8-15, 0-3,4'}\n");
  const IdSet admitted = view.run.AdmittedActors();
  EXPECT_EQ(admitted.ToString(), "0-4,8-15");
  EXPECT_TRUE(admitted.Contains(4));
  EXPECT_FALSE(admitted.Contains(5));
  EXPECT_TRUE(admitted.Contains(15));
  EXPECT_FALSE(admitted.Contains(16));
  // The default admits deploy/flam's actors and its evaluation actor (100000 + the id base).
  const IdSet defaults = RunSection{}.AdmittedActors();
  EXPECT_TRUE(defaults.Contains(0) && defaults.Contains(255) && defaults.Contains(100000));
  EXPECT_FALSE(defaults.Contains(256) || defaults.Contains(900) || defaults.Contains(99999));
  for (const char* bad : {"run.actor_ids=", "run.actor_ids=3-1", "run.actor_ids=1,,2",
                          "run.actor_ids=x", "run.actor_ids=0-4294967296", "run.actor_ids=-3"}) {
    try {
      LoadConfigFromString(view, "", {bad});
      ADD_FAILURE() << bad << " was accepted";
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("'run.actor_ids'"), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(LoadConfigFromString(view, "run: {actor_ids: '7-'}\n"), ConfigError);
}

TEST(IdSetTest, MergesAdjacentRangesAndCoversTheWholeIdSpace) {
  EXPECT_EQ(IdSet::Parse("0-1,2-3,5").ToString(), "0-3,5");
  EXPECT_EQ(IdSet::Parse("0-1,2-3,5").size(), 5u);
  const IdSet all = IdSet::Parse("0-4294967295");
  EXPECT_TRUE(all.Contains(0) && all.Contains(4294967295u));
  EXPECT_EQ(all.size(), uint64_t{1} << 32);
  EXPECT_FALSE(IdSet::Parse("7").Contains(6));
  EXPECT_FALSE(IdSet::Parse("7").Contains(8));
}

TEST(RunConfigTest, OverridesOfIgnoredSectionsAreAcceptedAndChangeNothing) {
  ActorView view;
  LoadConfigFromString(view, "", {"learner.steps=5", "envs=3"});
  EXPECT_EQ(view.envs, 3);
  // Only whole sections are ignored: a key that merely starts with the section name is unknown.
  EXPECT_THROW(LoadConfigFromString(view, "", {"learnerx.a=1"}), ConfigError);
  EXPECT_THROW(LoadConfigFromString(view, "", {"learner=3"}), ConfigError);
  EXPECT_THROW(LoadConfigFromString(view, "", {"reward.lambda=1"}), ConfigError);
}

}  // namespace
}  // namespace flam::common
