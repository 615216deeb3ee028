// The learner in-process on loopback (its own partition per test) with a tiny model, fed
// LabelledSegments by the test. The test observes it as flam-top would: through its status, its
// weights and its run directory.
#include "learner/service/learner_service.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <thread>

#include "common/csv.h"
#include "common/shutdown.h"
#include "learner/service/ingest.h"
#include "learner/service/update_schedule.h"
#include "tests/learner/service/process_test_support.h"
#include "tests/learner/service/test_dir.h"
#include "tests/transport/test_samples.h"

namespace flam::learner {
namespace {

using namespace std::chrono_literals;
using flam::testing::MetricOf;
namespace fs = std::filesystem;

constexpr const char* kTask = "test-task-v0";
constexpr int kObs = 4;
constexpr int kAct = 2;
constexpr int kEpisode = 40;  // steps per episode in these tests
constexpr auto kWait = 120s;  // generous: ctest -j2 on a loaded 2-core machine

// The segments of one episode of `steps` steps, in pieces of 15; observations chain across
// segments as an actor's do.
std::vector<msg::LabelledSegment> Episode(uint32_t actor, uint64_t episode, bool eval = false,
                                          const std::string& task = kTask, int obs_dim = kObs) {
  std::vector<msg::LabelledSegment> out;
  auto obs_row = [&](int t, std::vector<float>& v) {
    for (int i = 0; i < obs_dim; ++i) v.push_back(std::sin(0.1f * t + i + 0.01f * episode));
  };
  uint32_t index = 0;
  for (int first = 0; first < kEpisode; first += 15) {
    const int n = std::min(15, kEpisode - first);
    msg::LabelledSegment s;
    s.actor_id(actor);
    s.header().format_version(msg::kFormatVersion);
    s.header().episode_id(episode);
    s.header().segment_index(index++);
    s.header().first_step(static_cast<uint64_t>(first));
    s.header().policy_version(1);
    s.header().task_id(task);
    s.n_steps(static_cast<uint32_t>(n));
    s.obs_dim(static_cast<uint32_t>(obs_dim));
    s.action_dim(kAct);
    s.last_in_episode(first + n == kEpisode);
    s.truncated(s.last_in_episode());
    s.eval(eval);
    s.lambda(0);
    s.expected_return(750);
    s.max_episode_length(1000);
    s.prior_version("test");
    for (int t = first; t <= first + n; ++t) obs_row(t, s.obs());
    for (int t = first; t < first + n; ++t) {
      for (int a = 0; a < kAct; ++a) s.action().push_back(std::cos(0.3f * t + a));
      s.task_reward().push_back(0.01f * static_cast<float>(t));
    }
    s.stab_reward(std::vector<float>(n, 0.0f));
    s.reward(s.task_reward());
    s.similar_joints(std::vector<uint8_t>(n, 0));
    out.push_back(std::move(s));
  }
  return out;
}

class LearnerServiceTest : public ::testing::Test {
 protected:
  void SetUp() override {
    common::ResetShutdownForTesting();
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    config_.run.task = kTask;
    config_.run.seed = 3;
    config_.transport = transport::testing::TestConfig(
        "fastdds", transport::testing::UniqueRunName(std::string("learner-") + info->name()));
    LearnerSettings& l = config_.learner;
    l.agent = flam::testing::TinyAgentConfig();
    l.obs_dim = kObs;
    l.action_dim = kAct;
    l.episode_length = kEpisode;
    l.seed_steps = kEpisode;
    l.update_ratio = 1.0;
    l.publish_every = 10;
    l.max_update_lag = 20;  // below the 40-update burst: ingest pauses while it runs
    l.steps = 200;
    l.run_dir = run_dir_.string();
    l.status_period_ms = 100;
    peer_ = transport::Participant::Create(config_.transport);
    writer_ = std::make_unique<transport::Writer<msg::LabelledSegment>>(peer_);
    watcher_ = std::make_unique<flam::testing::StatusWatcher>(peer_);
  }
  void TearDown() override {
    watcher_.reset();
    common::ResetShutdownForTesting();
  }

  void Send(const std::vector<msg::LabelledSegment>& segments) {
    for (auto& s : segments) ASSERT_TRUE(writer_->WriteAsIs(s));
  }
  // Waits until the learner's status has metric `name` == value.
  bool WaitMetric(const std::string& name, double value) {
    return watcher_
        ->WaitFor(
            "learner", 0, [&](const msg::ProcessStatus& s) { return MetricOf(s, name) == value; },
            kWait)
        .has_value();
  }
  // Takes weights until `match` holds for one; returns it.
  std::optional<msg::PolicyWeights> WaitWeights(
      transport::Reader<msg::PolicyWeights>& reader,
      const std::function<bool(const msg::PolicyWeights&)>& match) {
    const auto deadline = std::chrono::steady_clock::now() + kWait;
    std::vector<msg::PolicyWeights> batch;
    while (std::chrono::steady_clock::now() < deadline) {
      batch.clear();
      reader.Take(batch, 200ms);
      for (auto& w : batch) {
        if (match(w)) return std::move(w);
      }
    }
    return std::nullopt;
  }

  flam::testing::TestDir tmp_{"flam-learner"};
  const fs::path run_dir_ = tmp_.path() / "run";
  LearnerProcessConfig config_;
  std::shared_ptr<transport::Participant> peer_;
  std::unique_ptr<transport::Writer<msg::LabelledSegment>> writer_;
  std::unique_ptr<flam::testing::StatusWatcher> watcher_;
  common::MetricsRegistry registry_;
};

TEST_F(LearnerServiceTest, TrainsOnTheSeedScheduleDeduplicatesRejectsAndLogs) {
  transport::Reader<msg::PolicyWeights> weights(peer_);
  LearnerService learner(config_, transport::Participant::Create(config_.transport), registry_);
  LearnerStats stats;
  std::thread run([&] { stats = learner.Run(); });

  // Version 1 at once: the model spec, with act_randomly for the seed phase.
  const auto first = WaitWeights(weights, [](const msg::PolicyWeights&) { return true; });
  ASSERT_TRUE(first.has_value());
  EXPECT_EQ(first->header().policy_version(), 1u);
  EXPECT_TRUE(first->act_randomly());
  EXPECT_EQ(first->learner_updates(), 0u);
  EXPECT_EQ(ParseModelSpec(first->model_spec()).dims.obs_dim, kObs);

  // 30 of the 40 seed steps: no update yet.
  auto a = Episode(1, 100);
  Send({a[0], a[1]});
  ASSERT_TRUE(WaitMetric("env_steps_ingested", 30));
  auto seeding = watcher_->WaitFor(
      "learner", 0, [](const auto&) { return true; }, kWait);
  EXPECT_EQ(MetricOf(*seeding, "updates"), 0.0);
  EXPECT_EQ(seeding->state().to_string(), "seeding");

  // The seed phase's last step: a burst of 40 updates, then weights without act_randomly.
  Send({a[2]});
  ASSERT_TRUE(WaitMetric("updates", 40)) << "the seed burst did not run";
  const auto acting = WaitWeights(weights, [](const auto& w) { return !w.act_randomly(); });
  ASSERT_TRUE(acting.has_value());
  EXPECT_EQ(acting->learner_updates(), 40u);

  // A re-sent episode counts as duplicates and adds nothing.
  Send(a);
  ASSERT_TRUE(WaitMetric("duplicates", 3));
  // Another task, and the right task with other dims: rejected and counted.
  Send({Episode(2, 1, false, "h1-walk-v0")[0]});
  ASSERT_TRUE(WaitMetric("rejected.unknown_task", 1));
  Send({Episode(2, 2, false, kTask, kObs + 1)[0]});
  ASSERT_TRUE(WaitMetric("rejected.wrong_shape", 1));
  // An evaluation episode is logged, never trained on.
  Send(Episode(1, 101, /*eval=*/true));
  ASSERT_TRUE(WaitMetric("eval_episodes", 1));
  auto after_eval = watcher_->WaitFor(
      "learner", 0, [](const auto&) { return true; }, kWait);
  EXPECT_EQ(MetricOf(*after_eval, "env_steps_ingested"), 40.0);
  EXPECT_EQ(MetricOf(*after_eval, "replay_size"), 40.0);

  // Four more episodes spend the 200-step budget; the learner finishes its updates and exits.
  for (uint64_t e = 102; e < 106; ++e) Send(Episode(1, e));
  run.join();
  EXPECT_TRUE(stats.budget_spent);
  EXPECT_EQ(stats.env_steps_ingested, 200);
  EXPECT_EQ(stats.updates, UpdateSchedule(kEpisode, 1.0).Allowed(200)) << "no more, no less";
  EXPECT_EQ(stats.episodes, 5);
  EXPECT_EQ(stats.eval_episodes, 1);
  EXPECT_EQ(stats.duplicates, 3);
  EXPECT_EQ(stats.replay_transitions, 200);
  const auto last = WaitWeights(
      weights, [&](const auto& w) { return w.header().policy_version() == stats.weights_version; });
  ASSERT_TRUE(last.has_value()) << "the final weights were not published";
  EXPECT_EQ(last->learner_updates(), 200u);

  const common::CsvTable log = common::ReadCsv(run_dir_ / "log.csv");
  ASSERT_EQ(log.rows.size(), 6u);
  int evals = 0;
  for (const auto& row : log.rows) evals += row[log.Column("eval")] == 1.0 ? 1 : 0;
  EXPECT_EQ(evals, 1);
  EXPECT_TRUE(fs::exists(run_dir_ / "learning_curve.png"));
  EXPECT_TRUE(fs::exists(run_dir_ / "checkpoints" / "checkpoint-000001" / "agent.pt"));
}

TEST_F(LearnerServiceTest, ResumeContinuesUpdatesWeightsVersionReplayAndDeduplication) {
  config_.learner.steps = 80;
  LearnerStats first;
  {
    LearnerService learner(config_, transport::Participant::Create(config_.transport), registry_);
    std::thread run([&] { first = learner.Run(); });
    Send(Episode(1, 100));
    Send(Episode(1, 101));
    run.join();
  }
  ASSERT_EQ(first.updates, 80);
  ASSERT_GT(first.weights_version, 1u);

  config_.learner.steps = 160;
  {
    // Without --resume the run's checkpoints are refused, not overwritten.
    common::MetricsRegistry fresh_registry;
    try {
      LearnerService fresh(config_, transport::Participant::Create(config_.transport),
                           fresh_registry);
      ADD_FAILURE() << "a fresh learner started over a run's checkpoints";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("holds a checkpoint"), std::string::npos) << e.what();
    }
    EXPECT_EQ(common::ReadCsv(run_dir_ / "log.csv").rows.size(), 2u) << "log.csv untouched";
  }
  config_.learner.resume = true;
  common::MetricsRegistry registry;
  transport::Reader<msg::PolicyWeights> weights(peer_);
  LearnerService resumed(config_, transport::Participant::Create(config_.transport), registry);
  const LearnerStats restored = resumed.Stats();
  EXPECT_EQ(restored.updates, 80);
  EXPECT_EQ(restored.env_steps_ingested, 80);
  EXPECT_EQ(restored.weights_version, first.weights_version);
  EXPECT_EQ(restored.replay_transitions, 80);
  LearnerStats second;
  std::thread run([&] { second = resumed.Run(); });
  const auto next = WaitWeights(weights, [](const auto&) { return true; });
  ASSERT_TRUE(next.has_value());
  EXPECT_EQ(next->header().policy_version(), first.weights_version + 1);
  EXPECT_FALSE(next->act_randomly()) << "the seed phase was over before the checkpoint";
  // The labelled writer's history re-delivers both episodes to the new reader (as a reward
  // service's would): already trained on, so duplicates.
  ASSERT_TRUE(WaitMetric("duplicates", 6));
  Send(Episode(1, 102));
  Send(Episode(1, 103));
  run.join();
  EXPECT_EQ(second.updates, 160);
  EXPECT_EQ(second.env_steps_ingested, 160);
  EXPECT_EQ(second.replay_transitions, 160);
  EXPECT_EQ(second.episodes, 4);
  EXPECT_GT(second.weights_version, next->header().policy_version());
  EXPECT_EQ(common::ReadCsv(run_dir_ / "log.csv").rows.size(), 4u) << "the log was appended to";
}

TEST_F(LearnerServiceTest, AShutdownCheckpointsWhatWasIngested) {
  config_.learner.steps = 0;  // until stopped
  {
    LearnerService learner(config_, transport::Participant::Create(config_.transport), registry_);
    std::thread run([&] { learner.Run(); });
    Send(Episode(1, 100));
    Send(Episode(1, 101));
    ASSERT_TRUE(WaitMetric("updates", 80));
    common::RequestShutdown();
    run.join();
  }
  common::ResetShutdownForTesting();
  config_.learner.resume = true;
  common::MetricsRegistry registry;
  LearnerService resumed(config_, transport::Participant::Create(config_.transport), registry);
  EXPECT_EQ(resumed.Stats().env_steps_ingested, 80);
  EXPECT_EQ(resumed.Stats().updates, 80);
  EXPECT_EQ(resumed.Stats().replay_transitions, 80);
}

// Fairness: one writer cannot take the others' share of the steps trained on. Four actors send an
// episode every 100 ms each; a fifth (an id the run admits) sends one every 5 ms, 20 times their
// rate. The learner trains on every episode of the four, and on at most fair_share_factor (3)
// times their mean steps of the fifth's, plus ShareGate's slack and one episode (and 20% for the
// tallies' decay over the run); what it refused is counted.
TEST_F(LearnerServiceTest, AFloodingActorIsKeptToItsFairShareAndTheOthersLoseNothing) {
  // Cyclone: Fast DDS delivers within one process without flow control, and this writer outruns a
  // busy reader (process_test_support.h).
  config_.transport.dds = "cyclone";
  watcher_.reset();
  writer_.reset();
  peer_ = transport::Participant::Create(config_.transport);
  writer_ = std::make_unique<transport::Writer<msg::LabelledSegment>>(peer_);
  watcher_ = std::make_unique<flam::testing::StatusWatcher>(peer_);
  LearnerSettings& l = config_.learner;
  l.steps = 0;  // until stopped
  l.max_update_lag = 0;
  l.update_ratio = 0.01;  // ingest is not what limits the flood here
  ASSERT_EQ(l.fair_share_factor, 3.0) << "the bound below is the default's";
  LearnerService learner(config_, transport::Participant::Create(config_.transport), registry_);
  std::thread run([&] { learner.Run(); });
  ASSERT_TRUE(writer_->WaitForReaders(1, kWait));
  constexpr uint32_t kFlooder = 9;
  std::map<uint32_t, int> sent;
  const auto start = std::chrono::steady_clock::now();
  for (int tick = 0; tick < 1000; ++tick) {
    Send(Episode(kFlooder, 1000 + static_cast<uint64_t>(tick)));
    ++sent[kFlooder];
    if (tick % 20 == 0) {
      for (uint32_t a = 1; a <= 4; ++a) {
        Send(Episode(a, static_cast<uint64_t>(tick / 20)));
        ++sent[a];
      }
    }
    std::this_thread::sleep_until(start + (tick + 1) * 5ms);
  }
  int episodes = 0;
  for (const auto& [actor, n] : sent) episodes += n;
  ASSERT_TRUE(WaitMetric("segments_in", 3.0 * episodes)) << "not every segment arrived";
  const auto status = watcher_->WaitFor(
      "learner", 0, [](const auto&) { return true; }, kWait);
  common::RequestShutdown();
  run.join();

  std::map<uint32_t, int> trained;
  const common::CsvTable log = common::ReadCsv(run_dir_ / "log.csv");
  for (const auto& row : log.rows) ++trained[static_cast<uint32_t>(row[log.Column("actor")])];
  double real_mean = 0;
  for (uint32_t a = 1; a <= 4; ++a) {
    EXPECT_EQ(trained[a], sent[a]) << "actor " << a << " lost episodes to the flood";
    real_mean += kEpisode * trained[a] / 4.0;
  }
  const double flood = kEpisode * trained[kFlooder];
  EXPECT_LE(flood, 1.2 * (3 * real_mean + ShareGate::kSlackSteps + kEpisode))
      << "offered " << kEpisode * sent[kFlooder];
  EXPECT_GE(flood, 2 * real_mean) << "held back below its share";
  EXPECT_EQ(MetricOf(*status, "segments_over_share"), 3.0 * (sent[kFlooder] - trained[kFlooder]));
}

// Nothing lost on a resume: an episode still arriving when the learner checkpointed continues in
// the same replay-buffer piece with the segment after the checkpoint (no gap, no lost steps).
TEST_F(LearnerServiceTest, AnEpisodeInProgressAtTheCheckpointContinuesAfterTheResume) {
  config_.learner.steps = 0;  // until stopped
  const auto second = Episode(1, 101);
  ASSERT_EQ(second.size(), 3u);
  {
    LearnerService learner(config_, transport::Participant::Create(config_.transport), registry_);
    std::thread run([&] { learner.Run(); });
    Send(Episode(1, 100));
    Send({second[0], second[1]});  // 30 of its 40 steps
    ASSERT_TRUE(WaitMetric("env_steps_ingested", 70));
    common::RequestShutdown();
    run.join();
  }
  common::ResetShutdownForTesting();
  config_.learner.resume = true;
  common::MetricsRegistry registry;
  LearnerService resumed(config_, transport::Participant::Create(config_.transport), registry);
  EXPECT_EQ(resumed.Stats().env_steps_ingested, 70);
  LearnerStats stats;
  std::thread run([&] { stats = resumed.Run(); });
  // The writer's history re-delivers the five segments (duplicates); then the episode's last.
  ASSERT_TRUE(WaitMetric("duplicates", 5));
  Send({second[2]});
  ASSERT_TRUE(WaitMetric("episodes", 2));
  common::RequestShutdown();
  run.join();
  EXPECT_EQ(stats.gaps, 0);
  EXPECT_EQ(stats.env_steps_ingested, 80);
  EXPECT_EQ(stats.replay_transitions, 80) << "both episodes whole in the buffer";
}

// A damaged newest checkpoint (a byte changed in agent.pt, where the counters are) is skipped for
// the newest intact one, and the log keeps the rows that checkpoint had.
TEST_F(LearnerServiceTest, ADamagedCheckpointIsSkippedAndTheLogKeepsTheCheckpointsRows) {
  config_.learner.steps = 80;
  {
    LearnerService learner(config_, transport::Participant::Create(config_.transport), registry_);
    std::thread run([&] { learner.Run(); });
    Send(Episode(1, 100));
    Send(Episode(1, 101));
    run.join();
  }
  const fs::path checkpoints = run_dir_ / "checkpoints";
  ASSERT_TRUE(fs::exists(checkpoints / "checkpoint-000001"));
  fs::copy(checkpoints / "checkpoint-000001", checkpoints / "checkpoint-000002");
  {
    std::fstream f(checkpoints / "checkpoint-000002" / "agent.pt",
                   std::ios::in | std::ios::out | std::ios::binary);
    f.seekg(0, std::ios::end);
    const auto size = static_cast<std::streamoff>(f.tellg());
    f.seekp(size / 2);
    f.put('\x5a');
  }
  // A row logged after the checkpoint (the episode arrives again after the resume).
  std::ofstream(run_dir_ / "log.csv", std::ios::app) << "999,1,1,102,40,1,1,0,0,0,1,1,0,,,,,,1\n";
  config_.learner.steps = 160;
  config_.learner.resume = true;
  common::MetricsRegistry registry;
  LearnerService resumed(config_, transport::Participant::Create(config_.transport), registry);
  EXPECT_EQ(resumed.Stats().updates, 80);
  EXPECT_EQ(resumed.Stats().env_steps_ingested, 80);
  EXPECT_EQ(common::ReadCsv(run_dir_ / "log.csv").rows.size(), 2u);
}

TEST_F(LearnerServiceTest, ResumeWithoutACheckpointIsAClearError) {
  config_.learner.resume = true;
  try {
    LearnerService learner(config_, transport::Participant::Create(config_.transport), registry_);
    FAIL() << "resumed from nothing";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("no intact checkpoint in"));
  }
}

}  // namespace
}  // namespace flam::learner
