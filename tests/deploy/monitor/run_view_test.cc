#include "deploy/monitor/run_view.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "idl/status_names.h"

namespace flam::monitor {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

msg::ProcessStatus Status(const std::string& role, uint32_t id, uint32_t weights,
                          const std::vector<std::pair<std::string, double>>& metrics = {}) {
  msg::ProcessStatus s;
  s.role(role);
  s.process_id(id);
  s.host("hostA");
  s.pid(100 + id);
  s.state("running");
  s.weights_version(weights);
  for (const auto& [name, value] : metrics) {
    msg::Metric m;
    m.name(name);
    m.value(value);
    s.metrics().push_back(m);
  }
  return s;
}

TEST(RunViewTest, OrdersRolesAndComputesActorStaleness) {
  RunView view;
  view.Update(Status("actor", 1, 3, {{"env_steps_per_s", 120}}), 0.0);
  view.Update(Status("actor", 0, 5, {{"env_steps_per_s", 100}}), 0.0);
  view.Update(Status("reward", 0, 0, {{"queue_depth", 2}, {"rejected.size_mismatch", 4}}), 0.0);
  view.Update(Status("learner", 0, 5), 0.0);
  const auto procs = view.Processes();
  ASSERT_EQ(procs.size(), 4u);
  EXPECT_EQ(procs[0]->role, "learner");
  EXPECT_EQ(procs[1]->role, "reward");
  EXPECT_EQ(procs[2]->id, 0u);
  EXPECT_EQ(procs[3]->id, 1u);
  EXPECT_EQ(view.Staleness(*procs[2]), 0);
  EXPECT_EQ(view.Staleness(*procs[3]), 2);
  const auto json = view.ToJson("r1", 1.0);
  EXPECT_EQ(json["alive"], 4);
  EXPECT_DOUBLE_EQ(json["totals"]["env_steps_per_s"].get<double>(), 220.0);
  EXPECT_DOUBLE_EQ(json["totals"]["rejected"].get<double>(), 4.0);
  EXPECT_EQ(json["processes"][3]["staleness"], 2);
}

// Shown as it is: an actor on a version no learner reports (forged weights) is not "up to date".
TEST(RunViewTest, AnActorAheadOfEveryLearnerHasNegativeStaleness) {
  RunView view;
  view.Update(Status("learner", 0, 5), 0.0);
  view.Update(Status("actor", 0, 200'005), 0.0);
  const auto procs = view.Processes();
  ASSERT_EQ(procs.size(), 2u);
  EXPECT_EQ(view.Staleness(*procs[1]), -200'000);
  EXPECT_EQ(view.ToJson("r1", 1.0)["processes"][1]["staleness"], -200'000);
}

// A flood of statuses from processes the run did not start (flam-top was blinded by 10,000 of
// them): the run's own stay first and alive, the invented ones are marked, bounded per host and
// left out of the totals and of the actors' staleness.
TEST(RunViewTest, InventedProcessesAreMarkedBoundedAndNeverBlindTheRunsOwn) {
  RunView view(5.0, Membership::Of([] {
                 common::RunSection run;
                 run.actor_ids = "0-1";
                 return run;
               }()));
  view.Update(Status("learner", 0, 5), 0.0);
  view.Update(Status("actor", 0, 5, {{"env_steps_per_s", 100}}), 0.0);
  view.Update(Status("actor", 1, 5, {{"env_steps_per_s", 100}}), 0.0);
  for (uint32_t id = 2; id < 10'002; ++id) {
    msg::ProcessStatus fake = Status("actor", id, 9, {{"env_steps_per_s", 1e6}});
    fake.host("intruder");
    view.Update(fake, 0.5);
  }
  msg::ProcessStatus fake_learner = Status("learner", 9, 4'000'000'000u);
  fake_learner.state("stopping");
  view.Update(fake_learner, 0.5);
  const auto procs = view.Processes();
  ASSERT_EQ(procs.size(), 3 + 1 + kUnknownPerHost);  // + the fake learner, 8 of intruder
  EXPECT_EQ(procs[0]->role, "learner");
  EXPECT_TRUE(procs[0]->member);
  EXPECT_EQ(procs[1]->id, 0u);
  EXPECT_EQ(procs[2]->id, 1u);
  for (size_t i = 3; i < procs.size(); ++i) EXPECT_FALSE(procs[i]->member) << i;
  EXPECT_EQ(view.Staleness(*procs[1]), 0) << "an unknown learner's version is not the run's";
  EXPECT_EQ(view.unknown_dropped(), 10'000 - kUnknownPerHost);
  const auto json = view.ToJson("r1", 1.0);
  EXPECT_EQ(json["alive"], 3);
  EXPECT_EQ(json["unknown_alive"], 1 + kUnknownPerHost);
  EXPECT_DOUBLE_EQ(json["totals"]["env_steps_per_s"].get<double>(), 200.0);
  EXPECT_EQ(json["processes"][3]["member"], false);
  const std::string table = view.RenderTable("r1", 1.0, 200, false);
  EXPECT_THAT(table, HasSubstr("processes alive: 3/3"));
  EXPECT_THAT(table, HasSubstr("?actor"));
  EXPECT_THAT(table, HasSubstr("more not shown"));
}

TEST(RunViewTest, UnknownHostsAreBoundedToo) {
  RunView view;
  for (uint32_t h = 0; h < 100; ++h) {
    msg::ProcessStatus fake = Status("learner", 1000 + h, 1);
    fake.host("host" + std::to_string(h));
    view.Update(fake, static_cast<double>(h));
  }
  EXPECT_EQ(view.Processes().size(), kUnknownHosts);
  EXPECT_EQ(view.unknown_dropped(), 100 - kUnknownHosts);
  EXPECT_EQ(view.Processes().back()->host, "host99") << "the newest hosts are kept";
}

TEST(RunViewTest, ProcessesWithoutRecentStatusAreShownAsLost) {
  RunView view(/*lost_after_s=*/5.0);
  view.Update(Status("actor", 0, 1), 0.0);
  view.Update(Status("actor", 1, 1), 8.0);
  EXPECT_EQ(view.AliveCount(10.0), 1u);
  const std::string table = view.RenderTable("r1", 10.0, 200, /*color=*/false);
  EXPECT_THAT(table, HasSubstr("LOST"));
  EXPECT_THAT(table, HasSubstr("processes alive: 1/2"));
  EXPECT_FALSE(view.ToJson("r1", 10.0)["processes"][0]["alive"].get<bool>());
}

TEST(RunViewTest, NewerStatusReplacesTheOld) {
  RunView view;
  view.Update(Status("learner", 0, 1, {{"updates_per_s", 1}}), 0.0);
  view.Update(Status("learner", 0, 2, {{"updates_per_s", 3}}), 1.0);
  ASSERT_EQ(view.Processes().size(), 1u);
  EXPECT_EQ(view.Processes()[0]->weights_version, 2u);
  EXPECT_DOUBLE_EQ(view.Processes()[0]->Metric("updates_per_s"), 3.0);
  EXPECT_THAT(view.RenderTable("r", 1.0, 200, false), HasSubstr("3.00"));
}

TEST(RunViewTest, ALearnerHoldingAnActorToItsFairShareSaysSo) {
  RunView view;
  view.Update(Status("learner", 0, 1), 0.0);
  EXPECT_THAT(view.RenderTable("r", 0.0, 200, false), Not(HasSubstr("fair share")));
  view.Update(Status("learner", 0, 2, {{"segments_over_share", 4700}}), 1.0);
  EXPECT_THAT(view.RenderTable("r", 1.0, 200, false),
              HasSubstr("learner 0: 4700 segment(s) of actors beyond their fair share"));
}

TEST(RunViewTest, EmptyRunSaysHowToFindIt) {
  RunView view;
  EXPECT_THAT(view.RenderTable("r", 0.0, 120, false), HasSubstr("--run"));
}

}  // namespace
}  // namespace flam::monitor
