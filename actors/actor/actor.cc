#include "actors/actor/actor.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <random>
#include <thread>
#include <vector>

#include "actors/actor/segment_builder.h"
#include "actors/actor/weights_receiver.h"
#include "actors/sim/registry.h"
#include "common/bounded_queue.h"
#include "common/log.h"
#include "common/seed.h"
#include "common/shutdown.h"
#include "common/statistics.h"
#include "idl/status_names.h"
#include "learner/tdmpc2/runtime.h"
#include "render/episode/episode_recorder.h"
#include "render/episode/episode_video.h"
#include "transport/status/status_publisher.h"

namespace flam::actor {
namespace names = msg::status;
namespace {

// Streams derived from the run seed.
constexpr uint64_t kStreamTrainEpisode = 1;
constexpr uint64_t kStreamEvalEpisode = 2;
constexpr uint64_t kStreamRandomActions = 3;

constexpr int kEpisodeCounterBits = 20;

int64_t SteadyNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

uint64_t RealtimeNs() {
  return static_cast<uint64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(
                                   std::chrono::system_clock::now().time_since_epoch())
                                   .count());
}

// One environment and what the stepping thread keeps for it.
struct EnvSlot {
  std::unique_ptr<sim::Env> env;
  std::unique_ptr<SegmentBuilder> builder;
  std::mt19937_64 random_actions;
  uint64_t episodes_started = 0;  // this env's episode counter (the seed path)
  std::vector<float> obs;         // o_t
  std::vector<float> action;
  std::array<float, msg::kRobotPoseDim> pose{};
  bool t0 = true;  // the next action is the first of an episode (no planner warm start)
};

}  // namespace

uint64_t EpisodeSeed(uint64_t run_seed, uint32_t actor_id, uint32_t env_index,
                     uint64_t episode_counter, bool eval) {
  return common::DeriveSeed(run_seed, {eval ? kStreamEvalEpisode : kStreamTrainEpisode, actor_id,
                                       env_index, episode_counter});
}

uint64_t EpisodeIdBase(uint64_t configured) {
  if (configured != 0) return configured;
  const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(
                      std::chrono::system_clock::now().time_since_epoch())
                      .count();
  return static_cast<uint64_t>(ms) << kEpisodeCounterBits;
}

struct Actor::Impl {
  Impl(const ActorProcessConfig& c, std::shared_ptr<transport::Participant> p,
       common::MetricsRegistry& r);

  void StartEpisode(EnvSlot& slot, uint32_t env_index);
  // One step of `slot`; returns true when its episode ended (by the env).
  bool Step(EnvSlot& slot, uint32_t env_index);
  // The evaluation video's frame of the state `slot` just reached; finishes the video at the end.
  void RecordStep(EnvSlot& slot, uint32_t env_index, double reward, bool ended);
  void PushReady(EnvSlot& slot);
  void ApplyWeights(std::unique_ptr<PolicySet> set);
  void WriterLoop();
  void BeginFlush();
  void Collect();

  ActorProcessConfig cfg;
  const ActorSettings& a;
  std::shared_ptr<transport::Participant> participant;
  common::MetricsRegistry& registry;
  std::vector<EnvSlot> slots;
  int obs_dim = 0;
  int action_dim = 0;
  uint64_t episode_id_base = 0;
  uint64_t episodes_started = 0;  // actor-wide: the episode id counter

  // Metrics (status names, idl/status_names.h).
  common::Counter& env_steps;
  common::Counter& segments_sent;
  common::Counter& episodes;
  common::Counter& publish_blocked;
  common::Counter& segments_dropped;
  common::Counter& env_errors;
  common::Counter& weights_applied;
  common::Gauge& weights_latency_ms;
  common::Gauge& weights_wait_ms;
  common::Gauge& queue_depth;
  common::Gauge& weights_version_gauge;
  common::Gauge& weights_behind_s;
  common::Gauge& weights_stale;

  common::BoundedQueue<msg::TrajectorySegment> queue;
  transport::Writer<msg::TrajectorySegment> writer;
  std::atomic<int64_t> flush_deadline_ns{std::numeric_limits<int64_t>::max()};
  std::unique_ptr<WeightsReceiver> receiver;
  std::unique_ptr<PolicySet> policy;  // stepping thread only
  std::unique_ptr<status::StatusPublisher> status;
  int shutdown_callback = -1;

  // Stale weights: the learner's newest published version, from its status (status thread).
  transport::Reader<msg::ProcessStatus> learner_status;
  std::vector<msg::ProcessStatus> statuses;
  uint32_t learner_version = 0;
  double behind_since_s = -1;  // when the learner was first seen ahead of the applied version
  bool stale_logged = false;
  std::atomic<uint32_t> applied_version{0};
  std::vector<double> eval_returns;  // --eval: the task return of every finished episode
  // --eval with video_dir: env 0's first video_episodes episodes as MP4s (stepping thread).
  std::unique_ptr<render::EpisodeRecorder> recorder;
  int videos_started = 0;
};

Actor::Impl::Impl(const ActorProcessConfig& c, std::shared_ptr<transport::Participant> p,
                  common::MetricsRegistry& r)
    : cfg(c),
      a(cfg.actor),
      participant(std::move(p)),
      registry(r),
      env_steps(status::StatusCounter(r, names::kEnvSteps, "env steps taken")),
      segments_sent(status::StatusCounter(r, names::kSegmentsSent, "segments published")),
      episodes(status::StatusCounter(r, names::kEpisodes, "episodes ended by the env")),
      publish_blocked(status::StatusCounter(r, names::kPublishBlocked,
                                            "segment writes retried after back-pressure")),
      segments_dropped(status::StatusCounter(r, "segments_dropped",
                                             "segments given up at shutdown (flush timeout)")),
      env_errors(status::StatusCounter(r, "env_errors", "episodes cut short by a MuJoCo error")),
      weights_applied(status::StatusCounter(r, "weights_applied", "weights versions swapped in")),
      weights_latency_ms(status::StatusGauge(r, names::kWeightsLatencyMs,
                                             "newest weights: learner publish -> applied, ms")),
      weights_wait_ms(status::StatusGauge(
          r, "weights_wait_ms",
          "subscribing -> first weights received, ms (-1: none yet); for a restarted actor, how "
          "long it waited for the newest version")),
      queue_depth(status::StatusGauge(r, names::kQueueDepth, "segments waiting for the writer")),
      weights_version_gauge(status::StatusGauge(r, "weights_version", "newest weights applied")),
      weights_behind_s(status::StatusGauge(
          r, "weights_behind_s",
          "seconds since the learner published a version newer than the applied one (0: current)")),
      weights_stale(status::StatusGauge(r, "weights_stale",
                                        "1 while weights_behind_s exceeds actor.stale_weights_s")),
      queue(static_cast<size_t>(c.actor.queue_segments)),
      writer(participant),
      learner_status(participant) {
  sim::EnvOptions options;
  options.assets_dir = a.assets_dir;
  for (int i = 0; i < a.envs; ++i) {
    EnvSlot slot;
    slot.env = sim::MakeEnv(cfg.run.task, options);
    const sim::EnvSpec& spec = slot.env->spec();
    obs_dim = spec.obs_dim;
    action_dim = spec.action_dim;
    slot.builder = std::make_unique<SegmentBuilder>(SegmentSource{
        a.id, static_cast<uint32_t>(i), cfg.run.task, obs_dim, action_dim, cfg.run.segment_steps});
    slot.random_actions.seed(
        common::DeriveSeed(cfg.run.seed, {kStreamRandomActions, a.id, static_cast<uint64_t>(i)}));
    slot.obs.resize(obs_dim);
    slot.action.resize(action_dim);
    slots.push_back(std::move(slot));
  }
  episode_id_base = EpisodeIdBase(a.episode_id_base);
  if (!a.video_dir.empty()) {
    if (!a.eval) {
      throw std::invalid_argument(
          "actor.video_dir records evaluation episodes: use it with --eval");
    }
    if (a.video_width % 2 != 0 || a.video_height % 2 != 0) {
      throw std::invalid_argument("actor.video_width and actor.video_height must be even");
    }
    const sim::EnvSpec& spec = slots.front().env->spec();
    recorder = std::make_unique<render::EpisodeRecorder>(
        render::EpisodeRenderSettings(spec, a.video_width, a.video_height),
        render::EpisodeVideoSettings(spec));
  }
  learner::ConfigureRuntime(a.threads, 0);
  receiver = std::make_unique<WeightsReceiver>(
      participant, WeightsTarget{cfg.run.task, obs_dim, action_dim, a.envs, a.id, cfg.run.seed,
                                 cfg.run.learner_id, a.max_version_jump});
  status::StatusOptions so;
  so.role = std::string(names::kRoleActor);
  so.process_id = a.id;
  so.task_id = cfg.run.task;
  so.run_seed = cfg.run.seed;
  so.period = std::chrono::milliseconds(a.status_period_ms);
  so.max_recent_returns = static_cast<size_t>(a.recent_returns);
  so.rates = {{std::string(names::kEnvSteps), std::string(names::kEnvStepsPerS)},
              {std::string(names::kSegmentsSent), std::string(names::kSegmentsPerS)}};
  so.collect = [this] { Collect(); };
  status = std::make_unique<status::StatusPublisher>(participant, registry, std::move(so));
  shutdown_callback = common::AddShutdownCallback([this] { BeginFlush(); });
  spdlog::info("actor {}: {} x {} (obs {}, action {}), segments of {} steps, acting {}{}", a.id,
               a.envs, cfg.run.task, obs_dim, action_dim, cfg.run.segment_steps, a.acting,
               a.eval ? fmt::format(", evaluation of {} episodes", a.episodes) : "");
}

void Actor::Impl::Collect() {
  queue_depth.Set(static_cast<double>(queue.size()));
  weights_wait_ms.Set(static_cast<double>(receiver->first_weights_ms()));
  status::SetRejections(registry, receiver->Rejections());
  // Weights that stay behind the learner's newest (a lost sample, a stalled reader) are visible.
  statuses.clear();
  learner_status.Take(statuses, std::chrono::milliseconds(0));
  for (const auto& st : statuses) {
    if (st.role().to_string() == names::kRoleLearner &&
        st.header().task_id().to_string() == cfg.run.task) {
      learner_version = std::max(learner_version, st.weights_version());
    }
  }
  const uint32_t applied = applied_version.load();
  const double now = static_cast<double>(SteadyNs()) * 1e-9;
  if (learner_version > applied) {
    if (behind_since_s < 0) behind_since_s = now;
    const double behind = now - behind_since_s;
    weights_behind_s.Set(behind);
    if (behind > a.stale_weights_s) {
      weights_stale.Set(1);
      if (!stale_logged) {
        spdlog::warn(
            "actor {}: acting with weights version {} {:.0f} s after the learner published "
            "version {}; newer weights do not arrive (check the learner and the DDS path between "
            "them)",
            a.id, applied, behind, learner_version);
        stale_logged = true;
      }
    }
  } else {
    if (stale_logged) {
      spdlog::info("actor {}: weights current again (version {})", a.id, applied);
    }
    behind_since_s = -1;
    stale_logged = false;
    weights_behind_s.Set(0);
    weights_stale.Set(0);
  }
}

void Actor::Impl::BeginFlush() {
  const int64_t deadline = SteadyNs() + static_cast<int64_t>(a.flush_timeout_s * 1e9);
  int64_t current = flush_deadline_ns.load();
  while (deadline < current && !flush_deadline_ns.compare_exchange_weak(current, deadline)) {
  }
}

void Actor::Impl::WriterLoop() {
  while (auto segment = queue.Pop()) {
    for (;;) {
      if (writer.Write(*segment)) {
        segments_sent.Add();
        break;
      }
      publish_blocked.Add();
      if (SteadyNs() > flush_deadline_ns.load()) {
        segments_dropped.Add();
        common::WarnOnce("actor.dropped",
                         "shutdown: a reader still applies back-pressure after flush_timeout_s; "
                         "the remaining segments are given up (counted as segments_dropped)");
        break;
      }
    }
  }
}

void Actor::Impl::ApplyWeights(std::unique_ptr<PolicySet> set) {
  const uint64_t now = RealtimeNs();
  if (now >= set->send_time_ns) {
    weights_latency_ms.Set(static_cast<double>(now - set->send_time_ns) * 1e-6);
  }
  const uint32_t version = set->version;
  if (!policy) {
    spdlog::info("actor {}: first weights: version {}{}, received {} ms after subscribing", a.id,
                 version, set->act_randomly ? " (learner seeding: random actions)" : "",
                 receiver->first_weights_ms());
  }
  receiver->Retire(std::move(policy));
  policy = std::move(set);
  weights_applied.Add();
  weights_version_gauge.Set(version);
  applied_version = version;
  status->SetWeightsVersion(version);
  status->SetState(policy->act_randomly ? names::kStateSeeding : names::kStateRunning);
  spdlog::debug("actor {}: applied weights version {}{}", a.id, version,
                policy->act_randomly ? " (learner seeding: random actions)" : "");
}

void Actor::Impl::StartEpisode(EnvSlot& slot, uint32_t env_index) {
  const uint64_t seed = EpisodeSeed(cfg.run.seed, a.id, env_index, slot.episodes_started, a.eval);
  ++slot.episodes_started;
  const uint64_t episode_id = episode_id_base + episodes_started++;
  const auto obs = slot.env->Reset(seed);
  std::copy(obs.begin(), obs.end(), slot.obs.begin());
  slot.env->WriteRobotPose(slot.pose);
  slot.builder->BeginEpisode(episode_id, seed, a.eval, slot.obs, slot.pose);
  slot.t0 = true;
  if (recorder && env_index == 0 && videos_started < a.video_episodes && policy) {
    ++videos_started;
    const std::string name =
        videos_started == 1
            ? fmt::format("step-{:06d}.mp4", policy->learner_env_steps)
            : fmt::format("step-{:06d}-{}.mp4", policy->learner_env_steps, videos_started);
    const std::vector<render::OverlayLine> header = {
        {"task", cfg.run.task},
        {"weights", fmt::format("v{} ({} env steps, {})", policy->version,
                                policy->learner_env_steps, a.acting)}};
    if (recorder->Begin(slot.env->model(), std::filesystem::path(a.video_dir) / name, header)) {
      recorder->Frame(slot.env->data(), 0, std::nan(""), 0);
    }
  }
}

void Actor::Impl::RecordStep(EnvSlot& slot, uint32_t env_index, double reward, bool ended) {
  if (!recorder || env_index != 0 || !recorder->recording()) return;
  recorder->Frame(slot.env->data(), slot.builder->episode_steps(), reward,
                  slot.builder->episode_return());
  if (ended) {
    if (const auto path = recorder->End()) {
      spdlog::info("actor {}: evaluation video {} ({:.1f} s of rendering so far)", a.id,
                   path->string(), recorder->seconds());
    }
  }
}

void Actor::Impl::PushReady(EnvSlot& slot) {
  while (slot.builder->has_ready()) {
    msg::TrajectorySegment s = slot.builder->TakeReady();
    queue.Push(s);
  }
}

bool Actor::Impl::Step(EnvSlot& slot, uint32_t env_index) {
  uint32_t acted_version = 0;
  if (policy && (!policy->act_randomly || a.eval)) {
    learner::ActingPolicy& pi = *policy->policies[env_index];
    if (a.acting == "mppi") {
      pi.Plan(slot.obs, slot.t0, a.eval, slot.action);
    } else {
      pi.ActWithPrior(slot.obs, a.eval, slot.action);
    }
    for (float& x : slot.action) x = std::clamp(x, -1.0f, 1.0f);
    acted_version = policy->version;
  } else {
    std::uniform_real_distribution<float> uniform(-1.0f, 1.0f);
    for (float& x : slot.action) x = uniform(slot.random_actions);
  }
  slot.t0 = false;
  const sim::StepResult* r = nullptr;
  try {
    r = &slot.env->Step(slot.action);
  } catch (const sim::EnvError& e) {
    env_errors.Add();
    common::WarnOnce("actor.env_error",
                     fmt::format("actor {}: env step failed ({}); the episode ends truncated here "
                                 "(further errors are only counted as env_errors)",
                                 a.id, e.what()));
    slot.builder->EndEpisodeTruncated();
    if (recorder && env_index == 0) recorder->End();
    PushReady(slot);
    return false;
  }
  std::copy(r->obs.begin(), r->obs.end(), slot.obs.begin());
  slot.env->WriteRobotPose(slot.pose);
  slot.builder->AddStep(slot.action, static_cast<float>(r->reward), slot.obs, slot.pose,
                        acted_version, r->terminated, r->truncated);
  env_steps.Add();
  const bool ended = !slot.builder->in_episode();
  RecordStep(slot, env_index, r->reward, ended);
  if (ended) {
    episodes.Add();
    status->AddReturn(static_cast<float>(slot.builder->episode_return()));
    if (a.eval) eval_returns.push_back(slot.builder->episode_return());
    spdlog::debug("actor {} env {}: episode ended after {} steps, return {:.2f}", a.id, env_index,
                  slot.builder->episode_steps(), slot.builder->episode_return());
  }
  PushReady(slot);
  return ended;
}

Actor::Actor(const ActorProcessConfig& config, std::shared_ptr<transport::Participant> participant,
             common::MetricsRegistry& registry)
    : impl_(std::make_unique<Impl>(config, std::move(participant), registry)) {}

Actor::~Actor() {
  if (impl_->shutdown_callback >= 0) common::RemoveShutdownCallback(impl_->shutdown_callback);
  impl_->status->Stop();
  impl_->receiver->Stop();
}

int Actor::obs_dim() const { return impl_->obs_dim; }
int Actor::action_dim() const { return impl_->action_dim; }

ActorStats Actor::Run() {
  Impl& m = *impl_;
  const ActorSettings& a = m.a;
  if (a.wait_for_readers > 0) {
    spdlog::info("actor {}: waiting for {} segment reader(s)", a.id, a.wait_for_readers);
    while (!m.writer.WaitForReaders(a.wait_for_readers, std::chrono::seconds(10)) &&
           !common::ShutdownRequested()) {
    }
  }
  // A failure of either thread stops the actor after it flushed what it could; Run() then reports
  // it as one error (a thread's exception never ends the process unannounced).
  std::string failure;
  std::mutex failure_mu;
  auto fail = [&](const std::string& what) {
    std::lock_guard lock(failure_mu);
    if (failure.empty()) failure = what;
  };
  auto failed = [&] {
    std::lock_guard lock(failure_mu);
    return !failure.empty();
  };
  std::thread writer_thread([&] {
    try {
      m.WriterLoop();
    } catch (const std::exception& e) {
      fail(std::string("publishing segments: ") + e.what());
      m.queue.Close();
    }
  });
  m.status->SetState(names::kStateSeeding);
  try {
    if (a.eval) {
      // Evaluation acts with the weights present when it starts, for every episode.
      spdlog::info("actor {}: waiting for weights to evaluate", a.id);
      while (!m.policy && !common::ShutdownRequested()) {
        if (auto set = m.receiver->WaitNewest(std::chrono::seconds(1)))
          m.ApplyWeights(std::move(set));
      }
      if (m.policy) m.status->SetState(names::kStateRunning);
    }
    int64_t eval_started = 0, eval_done = 0;
    const auto start = std::chrono::steady_clock::now();
    const int64_t start_steps = static_cast<int64_t>(m.env_steps.Value());
    const auto steps_done = [&] {
      return a.max_env_steps > 0 && static_cast<int64_t>(m.env_steps.Value()) >= a.max_env_steps;
    };
    while (!common::ShutdownRequested() && !steps_done() && !(a.eval && eval_done >= a.episodes) &&
           !failed()) {
      if (!a.eval) {
        if (auto set = m.receiver->TakeNewest()) m.ApplyWeights(std::move(set));
      }
      for (size_t i = 0; i < m.slots.size() && !steps_done(); ++i) {
        EnvSlot& slot = m.slots[i];
        if (!slot.builder->in_episode()) {
          if (a.eval && eval_started >= a.episodes) continue;
          m.StartEpisode(slot, static_cast<uint32_t>(i));
          eval_started += a.eval ? 1 : 0;
        }
        if (m.Step(slot, static_cast<uint32_t>(i)) && a.eval) ++eval_done;
      }
      if (a.max_steps_per_s > 0) {
        // Pacing: wait (waking on shutdown) until the steps taken are due at the configured rate.
        const auto due =
            start +
            std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                std::chrono::duration<double>(
                    static_cast<double>(m.env_steps.Value() - start_steps) / a.max_steps_per_s));
        const auto now = std::chrono::steady_clock::now();
        if (due > now) common::WaitForShutdown(due - now);
      }
    }
  } catch (const std::exception& e) {
    fail(std::string("stepping: ") + e.what());
  }
  m.status->SetState(names::kStateStopping);
  m.BeginFlush();
  try {
    for (EnvSlot& slot : m.slots) {
      slot.builder->EndEpisodeTruncated();
      m.PushReady(slot);
    }
  } catch (const std::exception& e) {
    fail(std::string("publishing the last segments: ") + e.what());
  }
  m.queue.Close();
  writer_thread.join();
  if (failed()) {
    m.status->Stop();
    throw std::runtime_error(
        fmt::format("actor {} stopped after {} env steps: {}", a.id, m.env_steps.Value(), failure));
  }
  const int64_t left_ns = std::max<int64_t>(0, m.flush_deadline_ns.load() - SteadyNs());
  if (!m.writer.WaitForAcknowledgments(std::chrono::milliseconds(left_ns / 1'000'000))) {
    spdlog::warn("actor {}: not every segment was acknowledged within flush_timeout_s", a.id);
  }
  ActorStats stats;
  stats.env_steps = static_cast<int64_t>(m.env_steps.Value());
  stats.episodes = static_cast<int64_t>(m.episodes.Value());
  stats.segments_sent = static_cast<int64_t>(m.segments_sent.Value());
  stats.segments_dropped = static_cast<int64_t>(m.segments_dropped.Value());
  stats.publish_blocked = static_cast<int64_t>(m.publish_blocked.Value());
  stats.weights_version = m.policy ? m.policy->version : 0;
  m.status->Stop();
  spdlog::info("actor {}: stopped after {} env steps, {} episodes, {} segments sent ({} dropped)",
               a.id, stats.env_steps, stats.episodes, stats.segments_sent, stats.segments_dropped);
  if (a.eval && !m.eval_returns.empty()) {
    const common::MeanSd returns = common::SampleMeanSd(m.eval_returns);
    spdlog::info(
        "actor {}: evaluation with weights version {}: mean task return {:.2f} +- {:.2f} "
        "over {} episodes",
        a.id, stats.weights_version, returns.mean, returns.sd, m.eval_returns.size());
  }
  return stats;
}

int RunActorProcess(const ActorProcessConfig& config, int metrics_port,
                    const std::string& metrics_bind) {
  common::MetricsRegistry registry;
  auto participant =
      transport::Participant::Create(transport::ForRun(config.transport, config.run.segment_steps));
  Actor actor(config, participant, registry);
  std::unique_ptr<common::MetricsServer> server;
  if (metrics_port >= 0) {
    server = std::make_unique<common::MetricsServer>(registry, metrics_port, metrics_bind);
    spdlog::info("metrics on http://{}:{}/metrics", metrics_bind, server->port());
  }
  actor.Run();  // dropped segments (if any) are logged and counted; the stop is still clean
  return 0;
}

}  // namespace flam::actor
