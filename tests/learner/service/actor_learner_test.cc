// flam-learner and flam-actor as child processes with a tiny model on the cart-pole, joined by a
// fake labeller (R = R_T) in the test, all on loopback in the test's own partition: segments flow
// to the learner, updates run, and the weights version the actor acts with rises; both processes
// stop cleanly on SIGTERM and the learner leaves a checkpoint.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/child_process.h"
#include "tests/learner/service/process_test_support.h"
#include "tests/learner/service/test_dir.h"
#include "tests/transport/test_samples.h"

namespace flam::learner {
namespace {

using namespace std::chrono_literals;
using testing::MetricOf;
namespace fs = std::filesystem;

constexpr auto kWait = 120s;  // generous: ctest -j2 on a loaded 2-core machine

std::string Describe(const std::optional<msg::ProcessStatus>& s) {
  if (!s) return "no status";
  std::string out = s->state().to_string() + ", weights " + std::to_string(s->weights_version());
  for (const auto& m : s->metrics()) {
    out += ", " + m.name().to_string() + " " + std::to_string(m.value());
  }
  return out;
}

TEST(ActorLearnerTest, UpdatesRunAndTheActorsWeightsVersionRises) {
  const std::string run = transport::testing::UniqueRunName("actor-learner");
  const testing::TestDir tmp("flam-actor-learner");
  const fs::path run_dir = tmp.path() / "run";
  const std::vector<std::string> common = {
      "--run", run,       "--domain", std::to_string(transport::testing::kTestDomain),
      "--dds", "fastdds", "--set",    "run.task=dmc-cartpole-swingup-v0"};

  auto peer = transport::Participant::Create(transport::testing::TestConfig("fastdds", run));
  testing::StatusWatcher watcher(peer);
  testing::FakeLabeller labeller(peer);
  std::vector<std::string> learner_argv = {FLAM_LEARNER_EXE,
                                           "--run-dir",
                                           run_dir.string(),
                                           "--set",
                                           "learner.seed_steps=500",  // one episode
                                           "--set",
                                           "learner.publish_every=20",
                                           "--set",
                                           "learner.steps=0",
                                           "--set",
                                           "learner.status_period_ms=100"};
  learner_argv.insert(learner_argv.end(), common.begin(), common.end());
  const auto tiny = testing::TinyAgentArgs();
  learner_argv.insert(learner_argv.end(), tiny.begin(), tiny.end());
  common::ChildProcess learner(learner_argv);
  std::vector<std::string> actor_argv = {FLAM_ACTOR_EXE,
                                         "--actor-id",
                                         "1",
                                         "--set",
                                         "run.segment_steps=50",
                                         "--set",
                                         "actor.status_period_ms=100",
                                         "--set",
                                         "actor.max_steps_per_s=0",
                                         "--set",
                                         "actor.wait_for_readers=1"};
  actor_argv.insert(actor_argv.end(), common.begin(), common.end());
  common::ChildProcess actor(actor_argv);

  const auto trained = watcher.WaitFor(
      "learner", 0, [](const auto& s) { return MetricOf(s, "updates") > 500.0; }, kWait);
  EXPECT_TRUE(trained.has_value()) << "the learner never got past its seed burst: "
                                   << Describe(watcher.WaitFor(
                                          "learner", 0, [](const auto&) { return true; }, 1s));
  const auto acting = watcher.WaitFor(
      "actor", 1,
      [](const auto& s) { return s.weights_version() >= 3 && s.state().to_string() == "running"; },
      kWait);
  EXPECT_TRUE(acting.has_value()) << "the actor never acted with trained weights: "
                                  << Describe(watcher.WaitFor(
                                         "actor", 1, [](const auto&) { return true; }, 1s));

  EXPECT_EQ(actor.Terminate(kWait), 0);
  EXPECT_EQ(learner.Terminate(kWait), 0);
  EXPECT_GT(labeller.labelled(), 0u);
  EXPECT_TRUE(fs::exists(run_dir / "checkpoints" / "checkpoint-000001" / "agent.pt"));
  EXPECT_TRUE(fs::exists(run_dir / "log.csv"));
}

}  // namespace
}  // namespace flam::learner
