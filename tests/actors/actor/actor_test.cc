// The actor in-process on loopback (its own partition per test), on the DMC cart-pole: episodes
// of 500 steps, so whole episodes take a fraction of a second.
#include "actors/actor/actor.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <map>
#include <set>
#include <thread>

#include "actors/actor/weights_receiver.h"
#include "actors/sim/registry.h"
#include "common/child_process.h"
#include "common/shutdown.h"
#include "idl/status_names.h"
#include "render/video_writer.h"
#include "tests/learner/service/process_test_support.h"
#include "tests/transport/test_samples.h"
#include "transport/status/status_publisher.h"

namespace flam::actor {
namespace {

using namespace std::chrono_literals;
using flam::testing::MetricOf;

constexpr const char* kTask = "dmc-cartpole-swingup-v0";
constexpr int kEpisodeSteps = 500;  // Timeout(max_episode_steps=500) of the DMC cart-pole
constexpr auto kDelivery = 60s;     // generous: ctest -j2 on a loaded 2-core machine

// Weights `version` of `p` for `task` from `learner` (0: the run's learner, run.learner_id).
// Weights keep the last sample per learner: a test that writes several waits for each to be
// taken.
msg::PolicyWeights MakeWeights(uint32_t version, const learner::ExportedPolicy& p,
                               const std::string& task = kTask, bool act_randomly = false,
                               uint32_t learner = 0) {
  msg::PolicyWeights w;
  w.learner_id(learner);
  w.header().policy_version(version);
  w.header().task_id(task);
  w.act_randomly(act_randomly);
  w.model_spec(p.model_spec);
  w.tensor_numel(p.tensor_numel);
  w.data(p.data);
  return w;
}

// Weights of a tiny model for the cart-pole (5 observations, 1 action).
msg::PolicyWeights CartpoleWeights(uint32_t version, bool act_randomly) {
  return MakeWeights(version, flam::testing::TinyExport(5, 1), kTask, act_randomly);
}

class ActorTest : public ::testing::Test {
 protected:
  void SetUp() override {
    common::ResetShutdownForTesting();
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    run_ = transport::testing::UniqueRunName(std::string("actor-") + info->name());
    config_.run.task = kTask;
    config_.run.seed = 77;
    config_.transport = transport::testing::TestConfig("fastdds", run_);
    config_.actor.id = 3;
    config_.actor.envs = 2;
    config_.run.segment_steps = 50;
    config_.actor.episode_id_base = 1000;
    config_.actor.status_period_ms = 100;
    config_.actor.flush_timeout_s = 10;
    config_.actor.max_steps_per_s = 0;  // unpaced
    peer_ = transport::Participant::Create(config_.transport);
  }
  void TearDown() override { common::ResetShutdownForTesting(); }

  // Configures a 2-episode evaluation with one env that records videos; returns their directory.
  std::filesystem::path EvaluateWithVideos() {
    auto dir = std::filesystem::temp_directory_path() / (run_ + "-videos");
    config_.actor.envs = 1;
    config_.actor.eval = true;
    config_.actor.episodes = 2;
    config_.actor.video_dir = dir.string();
    return dir;
  }

  std::vector<msg::TrajectorySegment> TakeSegments(transport::Reader<msg::TrajectorySegment>& r,
                                                   size_t n) {
    std::vector<msg::TrajectorySegment> out;
    const auto deadline = std::chrono::steady_clock::now() + kDelivery;
    while (out.size() < n && std::chrono::steady_clock::now() < deadline) r.Take(out, 200ms);
    return out;
  }

  std::string run_;
  ActorProcessConfig config_;
  std::shared_ptr<transport::Participant> peer_;  // the test's side of the wire
  common::MetricsRegistry registry_;
};

TEST_F(ActorTest, SegmentsCoverEveryStepOfEveryEpisodeWithSeedsFromTheRunSeed) {
  transport::Reader<msg::TrajectorySegment> reader(peer_);
  config_.actor.max_env_steps = 1200;  // 2 envs x 600: one whole episode each, then 100 steps
  ActorStats stats;
  {
    Actor actor(config_, transport::Participant::Create(config_.transport), registry_);
    stats = actor.Run();
  }
  EXPECT_EQ(stats.env_steps, 1200);
  EXPECT_EQ(stats.episodes, 2);
  EXPECT_EQ(stats.segments_dropped, 0);
  const auto segs = TakeSegments(reader, static_cast<size_t>(stats.segments_sent));
  ASSERT_EQ(segs.size(), static_cast<size_t>(stats.segments_sent));

  // Per (env, episode): segments 0..k in order, chained steps, one last segment at the end.
  std::map<std::pair<uint32_t, uint64_t>, std::vector<const msg::TrajectorySegment*>> episodes;
  uint64_t steps = 0;
  for (const auto& s : segs) {
    episodes[{s.env_index(), s.header().episode_id()}].push_back(&s);
    steps += s.n_steps();
    EXPECT_EQ(s.actor_id(), 3u);
    EXPECT_EQ(s.header().policy_version(), 0u) << "no weights: random actions";
    EXPECT_LE(s.n_steps(), 50u);
  }
  EXPECT_EQ(steps, 1200u);
  ASSERT_EQ(episodes.size(), 4u) << "per env: one whole episode and one cut short by the stop";
  std::set<uint64_t> ids;
  for (const auto& [key, list] : episodes) {
    ids.insert(key.second);
    uint64_t next_step = 0;
    for (size_t i = 0; i < list.size(); ++i) {
      EXPECT_EQ(list[i]->header().segment_index(), i);
      EXPECT_EQ(list[i]->header().first_step(), next_step);
      EXPECT_EQ(list[i]->last_in_episode(), i + 1 == list.size());
      next_step += list[i]->n_steps();
    }
    const msg::TrajectorySegment& last = *list.back();
    EXPECT_TRUE(last.truncated()) << "the time limit or the stop ended it";
    EXPECT_EQ(next_step == kEpisodeSteps, list.size() == 10u);
    // The episode counter of this env: its first episode is 0, its second 1.
    const uint64_t k = next_step == kEpisodeSteps ? 0 : 1;
    EXPECT_EQ(last.header().seed(), EpisodeSeed(77, 3, key.first, k, /*eval=*/false));
  }
  EXPECT_THAT(ids, ::testing::ElementsAre(1000u, 1001u, 1002u, 1003u));
}

TEST_F(ActorTest, AnEpisodeIsReproducibleFromItsHeaderAndActions) {
  transport::Reader<msg::TrajectorySegment> reader(peer_);
  config_.actor.envs = 1;
  config_.actor.max_env_steps = 120;
  ActorStats stats;
  {
    Actor actor(config_, transport::Participant::Create(config_.transport), registry_);
    stats = actor.Run();
  }
  const auto segs = TakeSegments(reader, static_cast<size_t>(stats.segments_sent));
  ASSERT_EQ(segs.size(), 3u);  // 50 + 50 + 20
  auto env = sim::MakeEnv(kTask);
  const auto o0 = env->Reset(segs[0].header().seed());
  EXPECT_EQ(std::vector<float>(o0.begin(), o0.end()),
            std::vector<float>(segs[0].obs().begin(), segs[0].obs().begin() + o0.size()));
  const size_t obs_dim = o0.size();
  for (const auto& s : segs) {
    for (uint32_t t = 0; t < s.n_steps(); ++t) {
      const auto& r = env->Step(std::span<const float>(s.action()).subspan(t, 1));
      ASSERT_EQ(std::vector<float>(r.obs.begin(), r.obs.end()),
                std::vector<float>(s.obs().begin() + (t + 1) * obs_dim,
                                   s.obs().begin() + (t + 2) * obs_dim))
          << "segment " << s.header().segment_index() << " step " << t;
      EXPECT_FLOAT_EQ(static_cast<float>(r.reward), s.task_reward()[t]);
    }
  }
}

TEST_F(ActorTest, RejectsWeightsOfTheWrongShapeAndActsWithGoodOnes) {
  transport::Writer<msg::PolicyWeights> weights(peer_);
  flam::testing::StatusWatcher watcher(peer_);
  Actor actor(config_, transport::Participant::Create(config_.transport), registry_);
  std::thread run([&] { actor.Run(); });
  const int obs = actor.obs_dim(), act = actor.action_dim();
  // One bad sample at a time (keep-last 1 per learner id), each counted before the next.
  const auto counted = [&](const char* metric) {
    return watcher
        .WaitFor(
            "actor", 3,
            [metric](const msg::ProcessStatus& s) { return MetricOf(s, metric) == 1.0; }, kDelivery)
        .has_value();
  };
  auto wrong_shape = MakeWeights(10, flam::testing::TinyExport(obs + 1, act), kTask);
  ASSERT_TRUE(weights.Write(wrong_shape));
  ASSERT_TRUE(counted("rejected.wrong_shape")) << "wrong shape never counted";
  auto wrong_task = MakeWeights(11, flam::testing::TinyExport(obs, act), "h1-stand-v0");
  ASSERT_TRUE(weights.Write(wrong_task));
  ASSERT_TRUE(counted("rejected.unknown_task")) << "wrong task never counted";
  // Weights that fit, from a learner id this run did not start: foreign, never applied.
  auto foreign =
      MakeWeights(1'000'000, flam::testing::TinyExport(obs, act), kTask, false, /*learner=*/77);
  ASSERT_TRUE(weights.Write(foreign));
  const auto rejected = watcher.WaitFor(
      "actor", 3,
      [](const msg::ProcessStatus& s) { return MetricOf(s, "rejected.foreign_writer") == 1.0; },
      kDelivery);
  ASSERT_TRUE(rejected.has_value()) << "the foreign learner's weights were never counted";
  EXPECT_EQ(rejected->weights_version(), 0u);
  EXPECT_EQ(rejected->state().to_string(), "seeding");

  auto good = MakeWeights(12, flam::testing::TinyExport(obs, act), kTask);
  ASSERT_TRUE(weights.Write(good));
  const auto applied = watcher.WaitFor(
      "actor", 3,
      [](const msg::ProcessStatus& s) {
        return s.weights_version() == 12 && s.state().to_string() == "running" &&
               MetricOf(s, msg::status::kWeightsLatencyMs.data()).has_value();
      },
      kDelivery);
  ASSERT_TRUE(applied.has_value()) << "the actor never reported acting with version 12";
  // A far-future version under the run's learner id (forged, or a learner gone wrong) would shadow
  // every real one: refused, and the actor keeps acting with version 12.
  auto far = MakeWeights(12 + config_.actor.max_version_jump + 1,
                         flam::testing::TinyExport(obs, act), kTask);
  ASSERT_TRUE(weights.Write(far));
  const auto refused = watcher.WaitFor(
      "actor", 3,
      [](const msg::ProcessStatus& s) { return MetricOf(s, "rejected.out_of_range") == 1.0; },
      kDelivery);
  ASSERT_TRUE(refused.has_value()) << "the far-future version was never counted";
  EXPECT_EQ(refused->weights_version(), 12u);
  auto next = MakeWeights(13, flam::testing::TinyExport(obs, act), kTask);
  ASSERT_TRUE(weights.Write(next));
  EXPECT_TRUE(watcher
                  .WaitFor(
                      "actor", 3,
                      [](const msg::ProcessStatus& s) { return s.weights_version() == 13; },
                      kDelivery)
                  .has_value())
      << "the real learner's next version was not applied after the refused one";
  // Only now: a reader that is not drained would hold the actor back (back-pressure).
  transport::Reader<msg::TrajectorySegment> segments(peer_);
  bool acted = false;
  const auto deadline = std::chrono::steady_clock::now() + kDelivery;
  std::vector<msg::TrajectorySegment> batch;
  while (!acted && std::chrono::steady_clock::now() < deadline) {
    batch.clear();
    segments.Take(batch, 200ms);
    for (const auto& s : batch) acted = acted || s.header().policy_version() == 13;
  }
  EXPECT_TRUE(acted) << "no segment says version 13 acted";
  common::RequestShutdown();
  run.join();
  const auto stopped = watcher.WaitFor(
      "actor", 3, [](const msg::ProcessStatus& s) { return s.state().to_string() == "stopping"; },
      kDelivery);
  EXPECT_TRUE(stopped.has_value());
}

// An actor that stays behind the learner's newest published weights (its status says version 20,
// the actor only ever got 12) flags it after actor.stale_weights_s, and clears it once it catches
// up.
TEST_F(ActorTest, WeightsBehindTheLearnersNewestAreFlaggedAndClearedOnceCaughtUp) {
  config_.actor.stale_weights_s = 0.5;
  transport::Writer<msg::PolicyWeights> weights(peer_);
  flam::testing::StatusWatcher watcher(peer_);
  Actor actor(config_, transport::Participant::Create(config_.transport), registry_);
  std::thread run([&] { actor.Run(); });
  const int obs = actor.obs_dim(), act = actor.action_dim();
  auto v12 = MakeWeights(12, flam::testing::TinyExport(obs, act));
  ASSERT_TRUE(weights.Write(v12));
  common::MetricsRegistry learner_metrics;
  status::StatusOptions so;
  so.role = std::string(msg::status::kRoleLearner);
  so.task_id = kTask;
  so.period = 100ms;
  status::StatusPublisher learner_status(peer_, learner_metrics, so);
  learner_status.SetWeightsVersion(20);
  const auto stale = watcher.WaitFor(
      "actor", 3,
      [](const msg::ProcessStatus& s) {
        return s.weights_version() == 12 && MetricOf(s, "weights_stale") == 1.0;
      },
      kDelivery);
  ASSERT_TRUE(stale.has_value()) << "the actor never flagged its stale weights";
  EXPECT_GT(*MetricOf(*stale, "weights_behind_s"), 0.5);
  auto v20 = MakeWeights(20, flam::testing::TinyExport(obs, act));
  ASSERT_TRUE(weights.Write(v20));
  const auto current = watcher.WaitFor(
      "actor", 3,
      [](const msg::ProcessStatus& s) {
        return s.weights_version() == 20 && MetricOf(s, "weights_stale") == 0.0;
      },
      kDelivery);
  EXPECT_TRUE(current.has_value()) << "the flag stayed after the actor caught up";
  common::RequestShutdown();
  run.join();
}

TEST_F(ActorTest, AStopPublishesEveryRunningEpisodeAsTruncated) {
  transport::Reader<msg::TrajectorySegment> reader(peer_);
  config_.actor.max_env_steps = 130;  // both envs mid-episode, mid-segment (65 steps each)
  ActorStats stats;
  {
    Actor actor(config_, transport::Participant::Create(config_.transport), registry_);
    stats = actor.Run();
  }
  const auto segs = TakeSegments(reader, static_cast<size_t>(stats.segments_sent));
  ASSERT_EQ(segs.size(), 4u);  // per env: 50 + 15
  int last = 0;
  for (const auto& s : segs) {
    if (!s.last_in_episode()) continue;
    ++last;
    EXPECT_TRUE(s.truncated());
    EXPECT_FALSE(s.terminated());
    EXPECT_EQ(s.n_steps(), 15u);
    EXPECT_EQ(s.header().first_step(), 50u);
  }
  EXPECT_EQ(last, 2);
}

// In a process of its own (see process_test_support.h on why): a reader that does not take makes
// the actor's writes meet back-pressure and its queue fill; once it reads, every segment arrives.
TEST_F(ActorTest, BackPressureMakesTheActorWaitAndLoseNoSegment) {
  transport::Reader<msg::TrajectorySegment> reader(peer_);  // matched, but not read at first
  flam::testing::StatusWatcher watcher(peer_);
  common::ChildProcess actor({FLAM_ACTOR_EXE,
                              "--run",
                              run_,
                              "--domain",
                              std::to_string(transport::testing::kTestDomain),
                              "--dds",
                              "fastdds",
                              "--actor-id",
                              "3",
                              "--set",
                              std::string("run.task=") + kTask,
                              "--set",
                              "run.segment_steps=50",
                              "--set",
                              "actor.queue_segments=4",
                              "--set",
                              "actor.max_env_steps=12000",
                              "--set",
                              "actor.max_steps_per_s=0",
                              "--set",
                              "actor.status_period_ms=100",
                              "--set",
                              "actor.episode_id_base=1000",
                              "--set",
                              "actor.wait_for_readers=1"});
  // 12,000 steps = 24 episodes of 10 segments: more than the writer and reader hold together.
  const auto blocked = watcher.WaitFor(
      "actor", 3,
      [](const msg::ProcessStatus& s) {
        return MetricOf(s, "publish_blocked") >= 1.0 && MetricOf(s, "queue_depth") == 4.0;
      },
      kDelivery);
  EXPECT_TRUE(blocked.has_value()) << "the writer never met back-pressure with a full queue";
  const auto segs = TakeSegments(reader, 240);
  EXPECT_EQ(actor.Wait(kDelivery), 0);
  const auto stopped = watcher.WaitFor(
      "actor", 3, [](const msg::ProcessStatus& s) { return s.state().to_string() == "stopping"; },
      kDelivery);
  ASSERT_TRUE(stopped.has_value());
  EXPECT_EQ(MetricOf(*stopped, "segments_sent"), 240.0);
  EXPECT_EQ(MetricOf(*stopped, "segments_dropped"), 0.0);
  ASSERT_EQ(segs.size(), 240u);
  std::map<uint64_t, uint32_t> next_index;  // per episode: in order, none missing
  uint64_t steps = 0;
  for (const auto& s : segs) {
    EXPECT_EQ(s.header().segment_index(), next_index[s.header().episode_id()]++)
        << "episode " << s.header().episode_id();
    steps += s.n_steps();
  }
  EXPECT_EQ(steps, 12'000u);
  EXPECT_EQ(next_index.size(), 24u);
}

TEST_F(ActorTest, MppiActingPlansWithTheReceivedWeights) {
  transport::Writer<msg::PolicyWeights> weights(peer_);
  auto w = CartpoleWeights(2, false);
  ASSERT_TRUE(weights.Write(w));
  transport::Reader<msg::TrajectorySegment> reader(peer_);
  config_.actor.envs = 1;
  config_.actor.acting = "mppi";
  config_.actor.eval = true;
  config_.actor.episodes = 1;
  ActorStats stats;
  {
    Actor actor(config_, transport::Participant::Create(config_.transport), registry_);
    stats = actor.Run();
  }
  EXPECT_EQ(stats.env_steps, kEpisodeSteps);
  const auto segs = TakeSegments(reader, static_cast<size_t>(stats.segments_sent));
  ASSERT_EQ(segs.size(), 10u);
  for (const auto& s : segs) {
    EXPECT_EQ(s.header().policy_version(), 2u);
    for (float a : s.action()) EXPECT_TRUE(a >= -1.0f && a <= 1.0f);
  }
}

TEST_F(ActorTest, EvaluationRunsItsEpisodesWithTheCurrentWeightsThenStops) {
  transport::Writer<msg::PolicyWeights> weights(peer_);
  // act_randomly: evaluation acts with the network even in the learner's seed phase.
  auto w = CartpoleWeights(4, /*act_randomly=*/true);
  ASSERT_TRUE(weights.Write(w));  // transient-local: the actor gets it when it joins
  transport::Reader<msg::TrajectorySegment> reader(peer_);
  config_.actor.envs = 1;
  config_.actor.eval = true;
  config_.actor.episodes = 2;
  ActorStats stats;
  {
    Actor actor(config_, transport::Participant::Create(config_.transport), registry_);
    stats = actor.Run();
  }
  EXPECT_EQ(stats.episodes, 2);
  EXPECT_EQ(stats.env_steps, 2 * kEpisodeSteps);
  EXPECT_EQ(stats.weights_version, 4u);
  const auto segs = TakeSegments(reader, static_cast<size_t>(stats.segments_sent));
  ASSERT_EQ(segs.size(), 20u);  // 2 x 500 steps in segments of 50
  int last = 0;
  for (const auto& s : segs) {
    EXPECT_TRUE(s.eval());
    EXPECT_EQ(s.header().policy_version(), 4u);
    last += s.last_in_episode() ? 1 : 0;
  }
  EXPECT_EQ(last, 2);
  EXPECT_EQ(segs.front().header().seed(), EpisodeSeed(77, 3, 0, 0, /*eval=*/true));
  EXPECT_NE(EpisodeSeed(77, 3, 0, 0, true), EpisodeSeed(77, 3, 0, 0, false));
}

// The video of an evaluation: one frame per state of env 0's first episode (the reset state and
// 500 steps), named after the learner's env steps; the other episode is not recorded.
TEST_F(ActorTest, EvaluationWritesAVideoOfItsFirstEpisode) {
  transport::Writer<msg::PolicyWeights> weights(peer_);
  auto w = CartpoleWeights(4, false);
  w.learner_env_steps(1234);
  ASSERT_TRUE(weights.Write(w));
  const auto dir = EvaluateWithVideos();
  config_.actor.video_width = 160;
  config_.actor.video_height = 120;
  ActorStats stats;
  {
    Actor actor(config_, transport::Participant::Create(config_.transport), registry_);
    stats = actor.Run();
  }
  EXPECT_EQ(stats.episodes, 2);
  const auto video = dir / "step-001234.mp4";
  ASSERT_TRUE(std::filesystem::exists(video));
  const render::VideoInfo info = render::ProbeVideo(video);
  EXPECT_EQ(info.frames, kEpisodeSteps + 1);
  EXPECT_EQ(info.width, 160);
  EXPECT_EQ(info.height, 120);
  // Played at the control rate.
  EXPECT_NEAR(info.fps, 1.0 / sim::MakeEnv(kTask)->spec().control_dt, 1e-6);
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), {}), 1);
  std::filesystem::remove_all(dir);
}

// Rendering is an extra: without libEGL the evaluation runs every episode and reports as before.
TEST_F(ActorTest, AnEvaluationWhoseVideoCannotBeRenderedStillEvaluates) {
  transport::Writer<msg::PolicyWeights> weights(peer_);
  auto w = CartpoleWeights(4, false);
  ASSERT_TRUE(weights.Write(w));
  const auto dir = EvaluateWithVideos();
  setenv("FLAM_EGL_LIBRARY", "/nonexistent/libEGL.so.1", 1);
  ActorStats stats;
  {
    Actor actor(config_, transport::Participant::Create(config_.transport), registry_);
    stats = actor.Run();
  }
  unsetenv("FLAM_EGL_LIBRARY");
  EXPECT_EQ(stats.episodes, 2);
  EXPECT_EQ(stats.env_steps, 2 * kEpisodeSteps);
  EXPECT_FALSE(std::filesystem::exists(dir / "step-000000.mp4"));
  std::filesystem::remove_all(dir);
}

TEST_F(ActorTest, AVideoDirectoryOutsideAnEvaluationIsRefused) {
  config_.actor.video_dir = "/tmp/videos";
  EXPECT_THROW(Actor(config_, transport::Participant::Create(config_.transport), registry_),
               std::invalid_argument);
}

TEST(WeightsFitTest, NamesTheMismatchedDims) {
  msg::PolicyWeights w = CartpoleWeights(1, false);
  const WeightsTarget target{kTask, 5, 2, 1, 0, 0};
  const auto r = CheckWeightsFit(w, target);
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(r->reason, transport::RejectReason::kWrongShape);
  EXPECT_THAT(r->detail, ::testing::HasSubstr("action_dim 1"));
  EXPECT_FALSE(CheckWeightsFit(w, {kTask, 5, 1, 1, 0, 0}).has_value());
  w.tensor_numel()[0] += 1;
  EXPECT_EQ(CheckWeightsFit(w, {kTask, 5, 1, 1, 0, 0})->reason,
            transport::RejectReason::kWrongShape);
}

}  // namespace
}  // namespace flam::actor
