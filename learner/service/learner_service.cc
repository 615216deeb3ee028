#include "learner/service/learner_service.h"

#include <fmt/format.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <fstream>
#include <limits>
#include <map>
#include <mutex>
#include <thread>
#include <vector>

#include "common/atomic_file.h"
#include "common/log.h"
#include "common/seed.h"
#include "common/shutdown.h"
#include "idl/status_names.h"
#include "learner/service/checkpoint_store.h"
#include "learner/service/ingest.h"
#include "learner/service/plot_trigger.h"
#include "learner/service/run_log.h"
#include "learner/service/task_dims.h"
#include "learner/service/update_schedule.h"
#include "learner/tdmpc2/agent.h"
#include "learner/tdmpc2/runtime.h"
#include "transport/status/status_publisher.h"

namespace flam::learner {
namespace names = msg::status;
namespace {

// Segments per Take: small, so that a learner that owes max_update_lag updates stops taking soon.
constexpr size_t kTakeBatch = 8;
constexpr auto kTakeTimeout = std::chrono::milliseconds(200);
constexpr auto kFinalAckTimeout = std::chrono::milliseconds(3000);
// The newest weights version written to the topic, kept beside the checkpoints (see Resume).
constexpr const char* kPublishedVersionFile = "published_version";

double SteadyS() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

transport::RejectReason AppendRejectReason(AppendStatus s) {
  switch (s) {
    case AppendStatus::kBadSize:
      return transport::RejectReason::kSizeMismatch;
    case AppendStatus::kNonFinite:
      return transport::RejectReason::kNonFinite;
    case AppendStatus::kTooLong:
      return transport::RejectReason::kOutOfRange;
    default:  // kObsMismatch; kDuplicate/kGap cannot happen after IngestTracker::Plan
      return transport::RejectReason::kBadField;
  }
}

// Training episodes and their summed task return (R_T), for the run's closing summary.
struct ReturnTally {
  int64_t episodes = 0;
  double task_return = 0;
  void Add(double r) {
    ++episodes;
    task_return += r;
  }
  std::string Describe() const {
    return episodes == 0 ? "0"
                         : fmt::format("{} (mean task return {:.2f})", episodes,
                                       task_return / static_cast<double>(episodes));
  }
};

// The newest export waiting for the weights thread.
struct PendingWeights {
  ExportedPolicy policy;
  uint32_t version = 0;
  bool act_randomly = true;
  int64_t updates = 0;
  int64_t env_steps = 0;
};

}  // namespace

struct LearnerService::Impl {
  Impl(const LearnerProcessConfig& c, std::shared_ptr<transport::Participant> p,
       common::MetricsRegistry& r);

  void Resume();
  // Records the first failure of any thread (what failed and why) and wakes every thread so the
  // run stops; Run() then rethrows it as one error.
  void Fail(const std::string& where, const std::string& what);
  bool failed() const;
  // A checkpoint: "" when written, else what failed with the free space where it writes (the
  // previous checkpoint is kept).
  std::string TryCheckpoint();
  uint32_t ReadPublishedVersion() const;
  void SavePublishedVersion(uint32_t published) const;  // weights thread
  void Checkpoint();
  void IngestLoop();
  void Ingest(msg::LabelledSegment& s, double now_s);
  void WeightsLoop();
  void PublishWeights();  // update thread
  void Collect();
  double Elapsed() const { return elapsed_before_s + (SteadyS() - start_s); }
  LearnerStats Snapshot() const;

  LearnerProcessConfig cfg;
  const LearnerSettings& s;
  std::shared_ptr<transport::Participant> participant;
  common::MetricsRegistry& registry;
  std::filesystem::path run_dir;
  TaskDims dims;
  UpdateSchedule schedule;
  std::unique_ptr<Agent> agent;  // update thread only
  std::unique_ptr<ReplayBuffer> buffer;
  CheckpointStore checkpoints;
  std::unique_ptr<RunLog> log;
  double start_s = SteadyS();
  double elapsed_before_s = 0;

  // Metrics (status names of idl/status_names.h).
  common::Counter& updates_counter;
  common::Counter& ingested_counter;
  common::Counter& segments_in;
  common::Counter& duplicates;
  common::Counter& gaps;
  common::Counter& episodes;
  common::Counter& eval_episodes;
  common::Counter& after_budget;
  common::Counter& over_share;
  common::Gauge& replay_size;
  common::Gauge& weights_version_gauge;
  common::Gauge& total_loss;
  common::Gauge& open_pieces;
  common::Gauge& owed_updates;

  transport::Reader<msg::LabelledSegment> reader;
  transport::RejectionCounter rejections;
  transport::Writer<msg::PolicyWeights> weights_writer;  // weights thread only
  const common::IdSet admitted;                          // run.actor_ids

  // Ingest state: the ingest thread; Checkpoint takes ingest_mu to see it consistent with the
  // buffer.
  std::mutex ingest_mu;
  IngestTracker tracker;
  ShareGate share;
  std::map<std::pair<uint32_t, uint64_t>, EpisodeTotals> totals;
  std::vector<float> rewards;
  // Episodes whose last segment was acted by learned weights (policy_version > 0) or with random
  // actions (0: seed phase, act_randomly), since this process started.
  ReturnTally policy_acted, random_acted;

  // Shared between the ingest and update threads.
  mutable std::mutex mu;  // guards the members down to `stop_ingest`
  std::condition_variable cv;
  int64_t ingested = 0;  // training env steps in the buffer (never decreases)
  int64_t commits = 0;   // segments accepted into the buffer
  int64_t updates = 0;   // update steps done (update thread writes)
  bool budget_spent = false;
  bool stop_ingest = false;

  std::mutex losses_mu;               // guards `losses`
  std::optional<UpdateStats> losses;  // of the latest applied update; none before the first
  std::atomic<uint32_t> version{0};   // newest published weights version

  std::mutex weights_mu;  // guards pending / weights_stop
  std::condition_variable weights_cv;
  std::unique_ptr<PendingWeights> pending;
  bool weights_stop = false;

  std::unique_ptr<status::StatusPublisher> status;
  int shutdown_callback = -1;

  mutable std::mutex failure_mu;  // guards `failure`
  std::string failure;            // the first failure of any thread ("" while none)
  int64_t log_rows_at_checkpoint = 0;
};

LearnerService::Impl::Impl(const LearnerProcessConfig& c, std::shared_ptr<transport::Participant> p,
                           common::MetricsRegistry& r)
    : cfg(c),
      s(cfg.learner),
      participant(std::move(p)),
      registry(r),
      run_dir(s.run_dir.empty() ? std::filesystem::path("runs") / cfg.transport.run / "learner"
                                : std::filesystem::path(s.run_dir)),
      dims(ResolveTaskDims(s, cfg.run.task)),
      schedule(SeedSteps(s.seed_steps, dims.episode_length), s.update_ratio),
      checkpoints(run_dir, s.keep_checkpoints),
      updates_counter(status::StatusCounter(r, names::kUpdates, "update steps done")),
      ingested_counter(
          status::StatusCounter(r, names::kEnvStepsIngested, "training env steps ingested")),
      segments_in(status::StatusCounter(r, "segments_in", "labelled segments received")),
      duplicates(status::StatusCounter(r, names::kDuplicates, "re-sent segments dropped")),
      gaps(status::StatusCounter(r, "gaps", "episode pieces started after missing segments")),
      episodes(status::StatusCounter(r, names::kEpisodes, "training episodes completed")),
      eval_episodes(status::StatusCounter(r, "eval_episodes", "evaluation episodes logged")),
      after_budget(status::StatusCounter(r, "segments_after_budget",
                                         "segments received after the step budget (not used)")),
      over_share(status::StatusCounter(
          r, names::kSegmentsOverShare,
          "segments of episodes an actor started beyond its fair share (not used)")),
      replay_size(status::StatusGauge(r, names::kReplaySize, "transitions in the replay buffer")),
      weights_version_gauge(status::StatusGauge(r, "weights_version", "newest weights version")),
      total_loss(status::StatusGauge(r, "total_loss", "total loss of the latest update")),
      open_pieces(status::StatusGauge(r, "open_pieces", "episode pieces still arriving")),
      owed_updates(status::StatusGauge(r, "owed_updates",
                                       "updates the schedule allows that are not done yet")),
      reader(participant),
      rejections(std::string(transport::kLabelledTopic)),
      weights_writer(participant),
      admitted(c.run.AdmittedActors()),
      share(c.learner.fair_share_factor) {
  std::filesystem::create_directories(run_dir);
  const RuntimeInfo runtime = ConfigureRuntime(s.agent.threads, s.agent.blas_threads);
  agent =
      std::make_unique<Agent>(s.agent, EnvDims{dims.obs_dim, dims.action_dim, dims.episode_length},
                              AgentSeed(cfg.run.seed));
  buffer = std::make_unique<ReplayBuffer>(dims.obs_dim, dims.action_dim,
                                          std::max<int64_t>(s.buffer_size, s.agent.horizon + 1),
                                          s.agent.horizon);
  if (!s.resume) {
    if (const auto newest = checkpoints.Newest()) {
      // Starting over would truncate log.csv and, within two checkpoint periods, prune the
      // checkpoints of the run that is there.
      throw std::runtime_error("run dir " + run_dir.string() + " holds a checkpoint (" +
                               newest->filename().string() +
                               "): --resume continues that run; a fresh run needs another "
                               "--run-dir (deploy/flam up --fresh keeps the old one aside)");
    }
  }
  if (s.resume) Resume();
  // A resumed log keeps the rows of the checkpoint: the episodes finished after it arrive again
  // (the writers' history) and are logged again, once.
  log = std::make_unique<RunLog>(run_dir, s.resume, s.resume ? log_rows_at_checkpoint : -1);
  spdlog::info(
      "learner {}: task {} (obs {}, action {}, episode {}), {} parameters, {}; seed steps {}, "
      "{} updates per env step, budget {} env steps; run dir {}",
      cfg.run.learner_id, cfg.run.task, dims.obs_dim, dims.action_dim, dims.episode_length,
      agent->num_parameters(), runtime.Describe(), schedule.seed_steps(), schedule.ratio(), s.steps,
      run_dir.string());
  status::StatusOptions so;
  so.role = std::string(names::kRoleLearner);
  so.process_id = cfg.run.learner_id;
  so.task_id = cfg.run.task;
  so.run_seed = cfg.run.seed;
  so.period = std::chrono::milliseconds(s.status_period_ms);
  so.max_recent_returns = static_cast<size_t>(s.recent_returns);
  so.rates = {{std::string(names::kUpdates), std::string(names::kUpdatesPerS)},
              {std::string(names::kEnvStepsIngested), std::string(names::kEnvStepsPerS)},
              {"segments_in", std::string(names::kSegmentsPerS)}};
  so.collect = [this] { Collect(); };
  status = std::make_unique<status::StatusPublisher>(participant, registry, std::move(so));
  status->SetWeightsVersion(version);
  shutdown_callback = common::AddShutdownCallback([this] {
    std::lock_guard lock(mu);
    cv.notify_all();
  });
}

void LearnerService::Impl::Resume() {
  const auto newest = checkpoints.NewestIntact();
  if (!newest) {
    throw std::runtime_error("--resume: no intact checkpoint in " + checkpoints.dir().string() +
                             (checkpoints.Newest() ? " (every one fails verification)" : ""));
  }
  const CheckpointExtras ex = agent->LoadCheckpoint(*newest / "agent.pt");
  auto counter = [&](const std::string& key) {
    auto it = ex.counters.find(key);
    if (it == ex.counters.end()) {
      throw std::runtime_error("checkpoint " + newest->string() + " has no counter '" + key +
                               "' (not written by flam-learner?)");
    }
    return it->second;
  };
  const auto task = ex.text.find("task");
  if (task == ex.text.end() || task->second != cfg.run.task) {
    throw std::runtime_error("checkpoint " + newest->string() + " is for task '" +
                             (task == ex.text.end() ? std::string("?") : task->second) +
                             "', this run trains '" + cfg.run.task + "'");
  }
  if (counter("obs_dim") != dims.obs_dim || counter("action_dim") != dims.action_dim) {
    throw std::runtime_error("checkpoint " + newest->string() + " has other obs/action dims");
  }
  buffer->Load(*newest / "buffer.bin");
  const auto ingest = ex.text.find("ingest");
  if (ingest == ex.text.end()) throw std::runtime_error("checkpoint has no ingest state");
  tracker.Load(ingest->second);
  updates = counter("updates");
  ingested = counter("env_steps_ingested");
  version = static_cast<uint32_t>(counter("weights_version"));
  elapsed_before_s = static_cast<double>(counter("elapsed_ms")) / 1000.0;
  updates_counter.Add(static_cast<uint64_t>(updates));
  ingested_counter.Add(static_cast<uint64_t>(ingested));
  episodes.Add(static_cast<uint64_t>(counter("episodes")));
  eval_episodes.Add(static_cast<uint64_t>(counter("eval_episodes")));
  duplicates.Add(static_cast<uint64_t>(counter("duplicates")));
  gaps.Add(static_cast<uint64_t>(counter("gaps")));
  // Checkpoints written before the log's row count was kept: the whole log is kept.
  const auto rows = ex.counters.find("log_rows");
  log_rows_at_checkpoint = rows == ex.counters.end() ? -1 : rows->second;
  spdlog::info(
      "resumed from {}: {} updates, {} env steps ingested, weights version {}, {} "
      "transitions in the replay buffer",
      newest->string(), updates, ingested, version.load(), buffer->Stats().transitions);
  // Versions published after this checkpoint (before the crash) are what the actors hold, and an
  // actor takes only versions newer than its own: continue above them, or the actors would ignore
  // the resumed learner's weights until it caught up.
  if (const uint32_t published = ReadPublishedVersion(); published > version) {
    spdlog::info("weights versions continue after {}, the newest published before the restart",
                 published);
    version = published;
  }
  weights_version_gauge.Set(version);
}

uint32_t LearnerService::Impl::ReadPublishedVersion() const {
  std::ifstream in(run_dir / kPublishedVersionFile);
  uint64_t v = 0;
  if (!(in >> v) || v > std::numeric_limits<uint32_t>::max())
    return 0;  // none yet, or unreadable: the checkpoint's counts
  return static_cast<uint32_t>(v);
}

void LearnerService::Impl::SavePublishedVersion(uint32_t published) const {
  const auto path = run_dir / kPublishedVersionFile;
  try {
    common::WriteFileAtomically(path, std::to_string(published) + "\n");
  } catch (const std::exception& e) {
    common::WarnOnce("learner.published_version",
                     std::string(e.what()) +
                         "; a resumed learner may reuse weights versions published after its "
                         "checkpoint");
  }
}

void LearnerService::Impl::Checkpoint() {
  std::lock_guard ingest_lock(ingest_mu);
  CheckpointExtras ex;
  {
    std::lock_guard lock(mu);
    ex.counters = {{"updates", updates}, {"env_steps_ingested", ingested}};
  }
  ex.counters["weights_version"] = version;
  ex.counters["episodes"] = static_cast<int64_t>(episodes.Value());
  ex.counters["eval_episodes"] = static_cast<int64_t>(eval_episodes.Value());
  ex.counters["duplicates"] = static_cast<int64_t>(duplicates.Value());
  ex.counters["gaps"] = static_cast<int64_t>(gaps.Value());
  ex.counters["obs_dim"] = dims.obs_dim;
  ex.counters["action_dim"] = dims.action_dim;
  ex.counters["elapsed_ms"] = static_cast<int64_t>(Elapsed() * 1000);
  ex.counters["log_rows"] = static_cast<int64_t>(log->rows());
  ex.text = {{"task", cfg.run.task}, {"ingest", tracker.Save()}};
  const auto dir = checkpoints.Write([&](const std::filesystem::path& tmp) {
    buffer->Save(tmp / "buffer.bin");
    agent->SaveCheckpoint(tmp / "agent.pt", ex);
  });
  spdlog::info("checkpoint {} ({} updates, {} env steps, weights version {})", dir.string(),
               ex.counters["updates"], ex.counters["env_steps_ingested"], version.load());
}

void LearnerService::Impl::Fail(const std::string& where, const std::string& what) {
  {
    std::lock_guard lock(failure_mu);
    if (!failure.empty()) return;
    failure = where + ": " + what;
  }
  {
    std::lock_guard lock(mu);
    stop_ingest = true;
    cv.notify_all();
  }
  std::lock_guard lock(weights_mu);
  weights_stop = true;
  weights_cv.notify_all();
}

bool LearnerService::Impl::failed() const {
  std::lock_guard lock(failure_mu);
  return !failure.empty();
}

std::string LearnerService::Impl::TryCheckpoint() {
  try {
    Checkpoint();
    return "";
  } catch (const std::exception& e) {
    std::error_code ec;
    const auto space = std::filesystem::space(checkpoints.dir(), ec);
    return fmt::format(
        "checkpoint in {} failed: {} ({}; the previous checkpoint is kept)",
        checkpoints.dir().string(), e.what(),
        ec ? "free space unknown"
           : fmt::format("{:.2f} MB free there", static_cast<double>(space.available) / 1e6));
  }
}

void LearnerService::Impl::Collect() {
  replay_size.Set(static_cast<double>(buffer->Stats().transitions));
  {
    std::lock_guard lock(mu);
    owed_updates.Set(static_cast<double>(schedule.Owed(ingested, updates)));
  }
  status::SetRejections(registry, [&] {
    transport::RejectionCounts total = reader.Rejections();
    const transport::RejectionCounts own = rejections.Snapshot();
    for (size_t i = 0; i < total.by_reason.size(); ++i) total.by_reason[i] += own.by_reason[i];
    return total;
  }());
}

void LearnerService::Impl::Ingest(msg::LabelledSegment& seg, double now_s) {
  segments_in.Add();
  if (auto r = transport::CheckAdmitted(seg.actor_id(), admitted, cfg.run.actor_ids)) {
    rejections.Count(r->reason, r->detail);
    return;
  }
  const std::string task = seg.header().task_id().to_string();
  if (task != cfg.run.task) {
    rejections.Count(transport::RejectReason::kUnknownTask,
                     fmt::format("segment of actor {} is for task '{}', this learner trains '{}'",
                                 seg.actor_id(), task, cfg.run.task));
    return;
  }
  if (static_cast<int>(seg.obs_dim()) != dims.obs_dim ||
      static_cast<int>(seg.action_dim()) != dims.action_dim) {
    rejections.Count(transport::RejectReason::kWrongShape,
                     fmt::format("segment of actor {} has obs_dim {} / action_dim {}, the model "
                                 "has {} / {}",
                                 seg.actor_id(), seg.obs_dim(), seg.action_dim(), dims.obs_dim,
                                 dims.action_dim));
    return;
  }
  const SegmentId id{seg.actor_id(),
                     seg.header().episode_id(),
                     seg.header().segment_index(),
                     seg.header().first_step(),
                     seg.n_steps(),
                     seg.last_in_episode()};
  if (!seg.eval() && !share.Admit(id, !tracker.Knows(id.actor, id.episode), now_s)) {
    over_share.Add();
    common::WarnOnce(
        fmt::format("learner.over_share.{}", id.actor),
        fmt::format("actor {} is beyond its fair share ({:.0f} recent env steps, "
                    "learner.fair_share_factor {} x the other actors' mean {:.0f}): "
                    "its new episodes are not trained on while it is; further ones "
                    "are only counted ({})",
                    id.actor, share.Recent(id.actor, now_s), s.fair_share_factor,
                    share.MeanOfOthers(id.actor, now_s).value_or(0), names::kSegmentsOverShare));
    return;
  }
  const IngestPlan plan = tracker.Plan(id);
  if (plan.decision == IngestDecision::kDuplicate) {
    duplicates.Add();
    return;
  }
  if (plan.abandon) buffer->AbandonEpisode(*plan.abandon);
  if (plan.gap) gaps.Add();
  TrainingRewards(seg, s.lambda, rewards);
  if (!seg.eval()) {
    const AppendStatus appended =
        buffer->Append({plan.piece, plan.piece_first_step, std::span<const float>(seg.obs()),
                        std::span<const float>(seg.action()), rewards, seg.last_in_episode(),
                        seg.terminated(), seg.truncated()});
    if (!Accepted(appended)) {
      rejections.Count(
          AppendRejectReason(appended),
          fmt::format("replay buffer refused segment {} of episode {} of actor {}: {}",
                      id.segment_index, id.episode, id.actor, AppendStatusName(appended)));
      return;
    }
  }
  tracker.Commit(id, plan, now_s);
  if (!seg.eval()) {
    share.Add(id.actor, seg.n_steps(), now_s);
    ingested_counter.Add(seg.n_steps());
    std::lock_guard lock(mu);
    ingested += seg.n_steps();
    ++commits;
  }
  EpisodeTotals& t = totals[{id.actor, id.episode}];
  t.Add(seg, rewards);
  if (!seg.last_in_episode()) return;
  EpisodeRecord record;
  {
    std::lock_guard lock(mu);
    record.env_steps = ingested;
    record.updates = updates;
  }
  record.actor = id.actor;
  record.episode = id.episode;
  record.totals = t;
  record.weights_version = version;
  {
    std::lock_guard lock(losses_mu);
    record.losses = losses;
  }
  record.elapsed_s = Elapsed();
  log->Add(record);
  totals.erase({id.actor, id.episode});
  if (seg.eval()) {
    eval_episodes.Add();
    spdlog::info("eval episode {} of actor {}: task return {:.2f} over {} steps (weights {})",
                 id.episode, id.actor, record.totals.task_reward, record.totals.steps,
                 record.totals.policy_version);
  } else {
    episodes.Add();
    status->AddReturn(static_cast<float>(record.totals.task_reward));
    (record.totals.policy_version > 0 ? policy_acted : random_acted).Add(record.totals.task_reward);
  }
}

void LearnerService::Impl::IngestLoop() {
  std::vector<msg::LabelledSegment> batch;
  // Seconds spent taking: idle pieces expire on this clock, so that the time the learner itself
  // held back (max_update_lag) never counts against an actor.
  double taking_s = 0;
  for (;;) {
    bool spent;
    {
      std::unique_lock lock(mu);
      cv.wait(lock, [&] {
        return stop_ingest || common::ShutdownRequested() || budget_spent ||
               s.max_update_lag == 0 || schedule.Owed(ingested, updates) < s.max_update_lag;
      });
      if (stop_ingest || common::ShutdownRequested()) return;
      spent = budget_spent;
    }
    const double start = SteadyS();
    batch.clear();
    reader.Take(batch, kTakeTimeout, kTakeBatch);
    taking_s += SteadyS() - start;
    if (spent) {
      // Still taken, so that the reward services are not held back by a reader that stopped
      // reading while the owed updates run; not trained on.
      after_budget.Add(batch.size());
      continue;
    }
    {
      std::lock_guard ingest_lock(ingest_mu);
      for (auto& seg : batch) Ingest(seg, taking_s);
      for (const EpisodeKey& key : tracker.ExpireIdle(taking_s, s.open_piece_timeout_s)) {
        buffer->AbandonEpisode(key);
        totals.erase({static_cast<uint32_t>(key.actor), key.episode});
      }
      open_pieces.Set(static_cast<double>(tracker.open_pieces()));
    }
    std::lock_guard lock(mu);
    if (s.steps > 0 && ingested >= s.steps && !budget_spent) {
      budget_spent = true;
      spdlog::info("step budget reached: {} env steps ingested; finishing the owed updates",
                   ingested);
    }
    cv.notify_all();
  }
}

void LearnerService::Impl::PublishWeights() {
  auto p = std::make_unique<PendingWeights>();
  p->policy = agent->ExportPolicy();
  {
    std::lock_guard lock(mu);
    p->act_randomly = schedule.ActRandomly(updates);
    p->updates = updates;
    p->env_steps = ingested;
  }
  p->version = ++version;
  weights_version_gauge.Set(p->version);
  status->SetWeightsVersion(p->version);
  std::lock_guard lock(weights_mu);
  pending = std::move(p);
  weights_cv.notify_all();
}

void LearnerService::Impl::WeightsLoop() {
  for (;;) {
    std::unique_ptr<PendingWeights> p;
    {
      std::unique_lock lock(weights_mu);
      weights_cv.wait(lock, [&] { return pending || weights_stop; });
      if (!pending) return;
      p = std::move(pending);
    }
    msg::PolicyWeights w;
    w.learner_id(cfg.run.learner_id);
    w.header().policy_version(p->version);
    w.header().seed(cfg.run.seed);
    w.header().task_id(cfg.run.task);
    w.learner_updates(static_cast<uint64_t>(p->updates));
    w.learner_env_steps(static_cast<uint64_t>(p->env_steps));
    w.act_randomly(p->act_randomly);
    w.model_spec(std::move(p->policy.model_spec));
    w.tensor_numel(std::move(p->policy.tensor_numel));
    w.data(std::move(p->policy.data));
    if (!weights_writer.Write(w)) {
      common::WarnOnce("learner.weights_blocked",
                       "an actor did not take weights in time; the next version replaces them");
    }
    SavePublishedVersion(p->version);
    spdlog::debug("published weights version {} ({} updates{})", p->version, p->updates,
                  p->act_randomly ? ", act randomly" : "");
  }
}

LearnerStats LearnerService::Impl::Snapshot() const {
  LearnerStats st;
  {
    std::lock_guard lock(mu);
    st.updates = updates;
    st.env_steps_ingested = ingested;
    st.budget_spent = budget_spent;
  }
  st.weights_version = version;
  st.replay_transitions = buffer->Stats().transitions;
  st.episodes = static_cast<int64_t>(episodes.Value());
  st.eval_episodes = static_cast<int64_t>(eval_episodes.Value());
  st.duplicates = static_cast<int64_t>(duplicates.Value());
  st.gaps = static_cast<int64_t>(gaps.Value());
  return st;
}

LearnerService::LearnerService(const LearnerProcessConfig& config,
                               std::shared_ptr<transport::Participant> participant,
                               common::MetricsRegistry& registry)
    : impl_(std::make_unique<Impl>(config, std::move(participant), registry)) {}

LearnerService::~LearnerService() {
  if (impl_->shutdown_callback >= 0) common::RemoveShutdownCallback(impl_->shutdown_callback);
  impl_->status->Stop();
}

LearnerStats LearnerService::Stats() const { return impl_->Snapshot(); }
bool LearnerService::WriteCurve() const { return impl_->log->WriteCurve(); }
std::filesystem::path LearnerService::run_dir() const { return impl_->run_dir; }

LearnerStats LearnerService::Run() {
  Impl& m = *impl_;
  const LearnerSettings& s = m.s;
  // Every thread catches what it throws: the first failure stops the run, the others finish what
  // they own, and Run() reports it as one error (never std::terminate).
  auto guarded = [&m](const char* where, auto&& body) {
    try {
      body();
    } catch (const std::exception& e) {
      m.Fail(where, e.what());
    } catch (...) {
      m.Fail(where, "unknown exception");
    }
  };
  std::thread weights_thread([&] { guarded("publishing weights", [&] { m.WeightsLoop(); }); });
  std::thread ingest_thread([&] { guarded("ingesting segments", [&] { m.IngestLoop(); }); });
  PlotTrigger plot([&m] { m.log->WriteCurve(); });
  const auto period = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(s.checkpoint_minutes * 60.0));
  bool interrupted = false;
  int64_t published_at = m.updates;
  guarded("updating", [&] {
    m.PublishWeights();  // the model spec (and act_randomly while seeding) for every actor
    m.status->SetState(m.schedule.ActRandomly(m.updates) ? names::kStateSeeding
                                                         : names::kStateRunning);
    auto next_checkpoint = std::chrono::steady_clock::now() + period;
    int failed_checkpoints = 0;
    int64_t nodata_commits = -1;  // `commits` when the buffer last had nothing to sample
    for (;;) {
      int64_t commits_now = 0;
      bool update = false, finished = false;
      {
        std::unique_lock lock(m.mu);
        auto ready = [&] {
          update = m.schedule.Allowed(m.ingested) > m.updates && m.commits != nodata_commits;
          // Budget spent: done once the owed updates are (or once no data can come to make them).
          finished = m.budget_spent &&
                     (m.schedule.Allowed(m.ingested) <= m.updates || m.commits == nodata_commits);
          return update || finished || m.stop_ingest || common::ShutdownRequested();
        };
        m.cv.wait_until(lock, next_checkpoint, ready);
        commits_now = m.commits;
        m.status->SetState(m.schedule.ActRandomly(m.updates) ? names::kStateSeeding
                                                             : names::kStateRunning);
      }
      if (m.failed()) return;
      if (common::ShutdownRequested()) {
        interrupted = true;
        return;
      }
      if (std::chrono::steady_clock::now() >= next_checkpoint) {
        const std::string why = m.TryCheckpoint();
        if (why.empty()) {
          failed_checkpoints = 0;
        } else if (++failed_checkpoints > s.checkpoint_retries) {
          throw std::runtime_error(
              fmt::format("{} (failure {} in a row; learner.checkpoint_retries is {})", why,
                          failed_checkpoints, s.checkpoint_retries));
        } else {
          spdlog::warn("{}; retried at the next checkpoint ({} of {} retries)", why,
                       failed_checkpoints, s.checkpoint_retries);
        }
        next_checkpoint = std::chrono::steady_clock::now() + period;
      }
      if (finished) return;
      if (!update) continue;
      const UpdateStats st = m.agent->Update(*m.buffer);
      if (st.status == UpdateStatus::kNoData) {
        nodata_commits = commits_now;  // wait for the next accepted segment
        common::WarnOnce("learner.nodata",
                         "no complete episode of horizon+1 steps in the replay buffer yet; updates "
                         "wait for one");
        continue;
      }
      if (st.status == UpdateStatus::kApplied) {
        std::lock_guard lock(m.losses_mu);
        m.losses = st;
        m.total_loss.Set(st.total_loss);
      }
      int64_t done;
      {
        std::lock_guard lock(m.mu);
        done = ++m.updates;
        m.cv.notify_all();  // the ingest thread may wait for the owed updates to shrink
      }
      m.updates_counter.Add();
      if (done == m.schedule.seed_steps()) {
        spdlog::info("seed burst done ({} updates); actors now act with the agent", done);
      }
      if (done - published_at >= s.publish_every || done == m.schedule.seed_steps()) {
        m.PublishWeights();
        published_at = done;
      }
    }
  });
  {
    std::lock_guard lock(m.mu);
    m.stop_ingest = true;
    m.cv.notify_all();
  }
  ingest_thread.join();
  m.status->SetState(names::kStateStopping);
  if (!m.failed()) {
    // What this process owns: the newest weights and a final checkpoint. A failed final
    // checkpoint is the run's error; the previous one stays.
    guarded("publishing the final weights", [&] {
      if (m.updates != published_at) m.PublishWeights();
    });
    if (const std::string why = m.TryCheckpoint(); !why.empty())
      m.Fail("the final checkpoint", why);
  }
  {
    std::lock_guard lock(m.weights_mu);
    m.weights_stop = true;
    m.weights_cv.notify_all();
  }
  weights_thread.join();
  guarded("the final acknowledgments",
          [&] { m.weights_writer.WaitForAcknowledgments(kFinalAckTimeout); });
  m.log->WriteCurve();
  if (s.linger && !interrupted && !m.failed()) {
    // The writer keeps the final version (transient-local): an evaluation actor started now gets
    // exactly these weights.
    spdlog::info(
        "learner {}: budget spent; the final weights (version {}) stay published until "
        "the learner is stopped",
        m.cfg.run.learner_id, m.version.load());
    while (!common::WaitForShutdown(std::chrono::hours(1))) {
    }
  }
  LearnerStats stats = m.Snapshot();
  m.status->Stop();
  {
    std::lock_guard lock(m.failure_mu);
    if (!m.failure.empty()) {
      throw std::runtime_error(fmt::format("learner {} stopped after {} updates, {} env steps: {}",
                                           m.cfg.run.learner_id, stats.updates,
                                           stats.env_steps_ingested, m.failure));
    }
  }
  spdlog::info(
      "learner {}: {} after {} updates, {} env steps ingested, weights version {}, {} "
      "episodes",
      m.cfg.run.learner_id, interrupted ? "stopped" : "budget spent", stats.updates,
      stats.env_steps_ingested, stats.weights_version, stats.episodes);
  spdlog::info("training episodes acted with learned weights: {}; with random actions: {}",
               m.policy_acted.Describe(), m.random_acted.Describe());
  return stats;
}

uint64_t AgentSeed(uint64_t run_seed) {
  constexpr uint64_t kStreamAgent = 31;
  return common::DeriveSeed(run_seed, {kStreamAgent});
}

int RunLearnerProcess(const LearnerProcessConfig& config, int metrics_port,
                      const std::string& metrics_bind) {
  InstallPlotSignal();
  common::MetricsRegistry registry;
  auto participant =
      transport::Participant::Create(transport::ForRun(config.transport, config.run.segment_steps));
  LearnerService learner(config, participant, registry);
  std::unique_ptr<common::MetricsServer> server;
  if (metrics_port >= 0) {
    server = std::make_unique<common::MetricsServer>(registry, metrics_port, metrics_bind);
    spdlog::info("metrics on http://{}:{}/metrics", metrics_bind, server->port());
  }
  learner.Run();
  return 0;
}

}  // namespace flam::learner
