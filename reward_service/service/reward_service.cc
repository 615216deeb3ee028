#include "reward_service/service/reward_service.h"

#include <atomic>
#include <chrono>
#include <limits>
#include <mutex>
#include <thread>

#include "common/bounded_queue.h"
#include "common/log.h"
#include "common/metrics.h"
#include "common/shutdown.h"
#include "idl/labelled_segment.h"
#include "idl/status_names.h"
#include "reward_service/reward/segment_labeler.h"
#include "transport/status/status_publisher.h"

namespace flam::reward_service {
namespace names = msg::status;

Shard ParseShard(const std::string& text) {
  const size_t slash = text.find('/');
  Shard s;
  try {
    if (slash == std::string::npos) throw std::invalid_argument(text);
    size_t used = 0;
    const std::string a = text.substr(0, slash), b = text.substr(slash + 1);
    s.index = static_cast<uint32_t>(std::stoul(a, &used));
    if (used != a.size()) throw std::invalid_argument(a);
    s.count = static_cast<uint32_t>(std::stoul(b, &used));
    if (used != b.size()) throw std::invalid_argument(b);
  } catch (const std::exception&) {
    throw common::ConfigError("config key 'reward.shard': value '" + text +
                              "' is not of the form i/M");
  }
  if (s.count == 0 || s.index >= s.count) {
    throw common::ConfigError("config key 'reward.shard': value '" + text + "' needs 0 <= i < M");
  }
  return s;
}

namespace {

using Clock = std::chrono::steady_clock;

int64_t SteadyNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now().time_since_epoch())
      .count();
}

// Batches waiting for one worker (at most reward.queue_batches). Closed at shutdown; the worker
// drains what is queued.
using BatchQueue = common::BoundedQueue<std::vector<msg::TrajectorySegment>>;

msg::LabelledSegment MakeLabelled(msg::TrajectorySegment& s, const SegmentLabels& l,
                                  const TaskRewardParams& p, const std::string& version) {
  return msg::LabelledFrom(std::move(s),
                           {.stab_reward = l.stab_reward,
                            .reward = l.reward,
                            .similar_joints = l.similar_joints,
                            .lambda = static_cast<float>(p.lambda),
                            .expected_return = static_cast<float>(p.q),
                            .max_episode_length = static_cast<float>(p.max_episode_length),
                            .prior_version = version});
}

struct Service {
  Service(const RewardProcessConfig& config, std::shared_ptr<transport::Participant> p,
          common::MetricsRegistry& r);

  void WorkerLoop(int w);
  void LabelAndPublish(SegmentLabeler& labeler, std::vector<msg::TrajectorySegment>& batch,
                       std::vector<SegmentRequest>& requests, std::vector<SegmentLabels>& labels,
                       std::vector<TaskRewardParams>& params);
  void LabelBatch(SegmentLabeler& labeler, const std::vector<SegmentRequest>& requests,
                  std::vector<SegmentLabels>& labels);
  void Publish(msg::LabelledSegment& out);
  void TakeLoop();
  void Collect();

  const RewardProcessConfig& cfg;
  const RewardSection& c;
  const Shard shard;
  const common::IdSet admitted;  // run.actor_ids
  std::shared_ptr<transport::Participant> participant;
  common::MetricsRegistry& registry;
  std::vector<std::unique_ptr<MotionPrior>> priors;
  std::string version;

  common::Counter& segments_in;
  common::Counter& segments_labelled;
  common::Counter& other_shard;
  common::Counter& labelled_blocked;
  common::Counter& segments_dropped;
  common::Counter& label_errors;
  common::Counter& worker_errors;
  common::Gauge& queue_depth;
  common::Gauge& label_ms;
  common::Gauge& stab_share;

  transport::Reader<msg::TrajectorySegment> reader;
  transport::Writer<msg::LabelledSegment> writer;
  std::mutex writer_mu;  // guards `writer` (one thread at a time)
  transport::RejectionCounter app_rejections{std::string(transport::kSegmentsTopic)};
  std::vector<std::unique_ptr<BatchQueue>> queues;  // one per worker
  std::atomic<int64_t> flush_deadline_ns{std::numeric_limits<int64_t>::max()};
  std::atomic<int64_t> rewarded_frames{0}, frames{0};
  std::atomic<bool> enough{false};  // max_segments labelled
};

Service::Service(const RewardProcessConfig& config, std::shared_ptr<transport::Participant> p,
                 common::MetricsRegistry& r)
    : cfg(config),
      c(config.reward),
      shard(ParseShard(config.reward.shard)),
      admitted(config.run.AdmittedActors()),
      participant(std::move(p)),
      registry(r),
      segments_in(status::StatusCounter(r, names::kSegmentsIn, "segments of this shard received")),
      segments_labelled(
          status::StatusCounter(r, names::kSegmentsLabelled, "labelled segments published")),
      other_shard(status::StatusCounter(r, "segments_other_shard",
                                        "segments of actors another shard labels")),
      labelled_blocked(status::StatusCounter(
          r, "labelled_blocked", "labelled writes retried after back-pressure from the learner")),
      segments_dropped(status::StatusCounter(
          r, "segments_dropped", "labelled segments given up at shutdown (flush timeout)")),
      label_errors(status::StatusCounter(
          r, "label_errors", "segments that could not be labelled, answered with R_S = 0")),
      worker_errors(status::StatusCounter(
          r, "worker_errors", "batches a labelling worker failed on outside labelling")),
      queue_depth(status::StatusGauge(r, names::kQueueDepth, "segments waiting for a worker")),
      label_ms(status::StatusGauge(r, names::kLabelMsPerSegment,
                                   "labelling time per segment of the newest batch (ms)")),
      stab_share(status::StatusGauge(r, names::kMeanStabShare,
                                     "fraction of labelled frames with R_S > 0")),
      reader(participant),
      writer(participant) {
  for (int w = 0; w < c.workers; ++w) {
    // Every worker loads its own prior (threads own their state).
    priors.push_back(MotionPrior::Load(c.prior));
    queues.push_back(std::make_unique<BatchQueue>(static_cast<size_t>(c.queue_batches)));
  }
  version = priors.front()->version();
}

void Service::Collect() {
  size_t queued = 0;
  for (const auto& q : queues) queued += q->Sum([](const auto& batch) { return batch.size(); });
  queue_depth.Set(static_cast<double>(queued));
  const int64_t n = frames.load();
  stab_share.Set(n > 0 ? static_cast<double>(rewarded_frames.load()) / static_cast<double>(n)
                       : 0.0);
  transport::RejectionCounts total = reader.Rejections();
  const transport::RejectionCounts own = app_rejections.Snapshot();
  for (size_t i = 0; i < total.by_reason.size(); ++i) total.by_reason[i] += own.by_reason[i];
  status::SetRejections(registry, total);
}

// Writes `out`, retrying back-pressure until it goes out, or until the flush deadline once
// shutdown began.
void Service::Publish(msg::LabelledSegment& out) {
  std::lock_guard lock(writer_mu);
  while (!writer.Write(out)) {
    labelled_blocked.Add();
    if (SteadyNs() > flush_deadline_ns.load()) {
      segments_dropped.Add();
      common::WarnOnce("reward.dropped",
                       "shutdown: the learner still applies back-pressure after flush_timeout_s; "
                       "the remaining labelled segments are given up (counted as "
                       "segments_dropped; the actors' history still holds them)");
      return;
    }
  }
  segments_labelled.Add();
}

// Labels `requests` into `labels`; when the batch fails, each segment alone, and a segment that
// fails alone is answered with R_S = 0 (R = R_T), counted and logged once: an error while labelling
// never loses a segment and never ends the service.
void Service::LabelBatch(SegmentLabeler& labeler, const std::vector<SegmentRequest>& requests,
                         std::vector<SegmentLabels>& labels) {
  try {
    labeler.Label(requests, labels);
    return;
  } catch (const std::exception& e) {
    common::WarnOnce("reward.label_batch", std::string("labelling a batch failed (") + e.what() +
                                               "); labelling its segments one by one");
  }
  labels.assign(requests.size(), {});
  std::vector<SegmentLabels> one;
  for (size_t i = 0; i < requests.size(); ++i) {
    try {
      labeler.Label({&requests[i], 1}, one);
      labels[i] = std::move(one[0]);
    } catch (const std::exception& e) {
      label_errors.Add();
      common::WarnOnce("reward.label_error",
                       std::string("a segment could not be labelled (") + e.what() +
                           "); it is answered with R_S = 0 and counted as label_errors");
      const auto& r = requests[i];
      auto& l = labels[i];
      l.stab_reward.assign(static_cast<size_t>(r.n_steps), 0.0f);
      l.f_s.assign(static_cast<size_t>(r.n_steps), 0.0f);
      l.similar_joints.assign(static_cast<size_t>(r.n_steps), 0);
      l.reward.assign(r.task_reward.begin(), r.task_reward.end());
    }
  }
}

void Service::WorkerLoop(int w) {
  SegmentLabeler labeler(*priors[static_cast<size_t>(w)], c.equations);
  std::vector<msg::TrajectorySegment> batch;
  std::vector<SegmentRequest> requests;
  std::vector<SegmentLabels> labels;
  std::vector<TaskRewardParams> params;
  while (auto popped = queues[static_cast<size_t>(w)]->Pop()) {
    batch = std::move(*popped);
    try {
      LabelAndPublish(labeler, batch, requests, labels, params);
    } catch (const std::exception& e) {
      // Not a labelling error (LabelBatch answers those): the batch's remaining segments stay in
      // the actors' history; the worker goes on with the next batch.
      worker_errors.Add();
      common::WarnOnce("reward.worker", std::string("a labelling worker failed on a batch (") +
                                            e.what() + "); counted as worker_errors");
    }
  }
}

void Service::LabelAndPublish(SegmentLabeler& labeler, std::vector<msg::TrajectorySegment>& batch,
                              std::vector<SegmentRequest>& requests,
                              std::vector<SegmentLabels>& labels,
                              std::vector<TaskRewardParams>& params) {
  const auto t0 = Clock::now();
  requests.clear();
  params.resize(batch.size());
  for (size_t i = 0; i < batch.size(); ++i) {
    const auto& s = batch[i];
    LookupTask(s.header().task_id().to_string(), params[i]);
    SegmentRequest& r = requests.emplace_back();
    r.pose = s.pose();
    r.task_reward = s.task_reward();
    r.n_steps = static_cast<int>(s.n_steps());
    r.params = params[i];
    r.seed = SegmentSeed(cfg.run.seed, s.actor_id(), s.header().episode_id(),
                         s.header().segment_index());
  }
  LabelBatch(labeler, requests, labels);
  label_ms.Set(std::chrono::duration<double, std::milli>(Clock::now() - t0).count() /
               static_cast<double>(batch.size()));
  for (size_t i = 0; i < batch.size(); ++i) {
    int64_t rewarded = 0;
    for (float r : labels[i].stab_reward) rewarded += r > 0 ? 1 : 0;
    rewarded_frames += rewarded;
    frames += static_cast<int64_t>(labels[i].stab_reward.size());
    auto out = MakeLabelled(batch[i], labels[i], params[i], version);
    Publish(out);
  }
  if (c.max_segments > 0 && static_cast<int64_t>(segments_labelled.Value()) >= c.max_segments) {
    enough = true;
  }
}

void Service::TakeLoop() {
  std::vector<msg::TrajectorySegment> taken;
  std::vector<std::vector<msg::TrajectorySegment>> batches(queues.size());
  TaskRewardParams params;
  const auto fits = [&](Clock::time_point deadline) {
    for (auto& q : queues) {
      if (!q->WaitForRoom(deadline, [] { return common::ShutdownRequested(); })) return false;
    }
    return true;
  };
  while (!common::ShutdownRequested() && !enough) {
    // Take only while every worker can queue a batch: otherwise the segments wait in the reader.
    if (!fits(Clock::now() + std::chrono::milliseconds(200))) continue;
    taken.clear();
    if (reader.Take(taken, std::chrono::milliseconds(200), static_cast<size_t>(c.batch_segments)) ==
        0) {
      continue;
    }
    const auto fill_until = Clock::now() + std::chrono::milliseconds(c.take_timeout_ms);
    while (taken.size() < static_cast<size_t>(c.batch_segments) && Clock::now() < fill_until &&
           !common::ShutdownRequested()) {
      reader.Take(taken,
                  std::chrono::duration_cast<std::chrono::milliseconds>(fill_until - Clock::now()),
                  static_cast<size_t>(c.batch_segments) - taken.size());
    }
    for (auto& s : taken) {
      if (auto r = transport::CheckAdmitted(s.actor_id(), admitted, cfg.run.actor_ids)) {
        app_rejections.Count(r->reason, r->detail);
        continue;
      }
      if (s.actor_id() % shard.count != shard.index) {
        other_shard.Add();
        continue;
      }
      segments_in.Add();
      if (s.pose_dim() != msg::kRobotPoseDim) {
        app_rejections.Count(transport::RejectReason::kSizeMismatch,
                             "pose_dim " + std::to_string(s.pose_dim()) + " is not " +
                                 std::to_string(msg::kRobotPoseDim));
        continue;
      }
      if (!LookupTask(s.header().task_id().to_string(), params)) {
        app_rejections.Count(transport::RejectReason::kUnknownTask,
                             "task '" + s.header().task_id().to_string() +
                                 "' has no Eq. 7 lambda/q in the task catalogue");
        continue;
      }
      batches[(s.actor_id() / shard.count) % queues.size()].push_back(std::move(s));
    }
    for (size_t w = 0; w < queues.size(); ++w) {
      if (batches[w].empty()) continue;
      queues[w]->Push(std::move(batches[w]));
      batches[w].clear();
    }
  }
}

}  // namespace

int RunRewardService(const RewardProcessConfig& config, int metrics_port,
                     const std::string& metrics_bind) {
  SetTorchThreads(1);
  common::MetricsRegistry registry;
  auto participant =
      transport::Participant::Create(transport::ForRun(config.transport, config.run.segment_steps));
  Service svc(config, participant, registry);
  spdlog::info("prior {} ({} parameters, {} DDIM steps); shard {}/{}; {} worker(s)", svc.version,
               svc.priors.front()->parameter_count(), svc.priors.front()->sample_steps(),
               svc.shard.index, svc.shard.count, config.reward.workers);
  std::unique_ptr<common::MetricsServer> server;
  if (metrics_port >= 0) {
    server = std::make_unique<common::MetricsServer>(registry, metrics_port, metrics_bind);
    spdlog::info("metrics on http://{}:{}/metrics", metrics_bind, server->port());
  }
  status::StatusOptions so;
  so.role = std::string(names::kRoleReward);
  so.process_id = svc.shard.index;
  so.run_seed = config.run.seed;
  so.period = std::chrono::milliseconds(config.reward.status_period_ms);
  so.rates = {{std::string(names::kSegmentsLabelled), std::string(names::kSegmentsPerS)}};
  so.collect = [&svc] { svc.Collect(); };
  status::StatusPublisher status(participant, registry, std::move(so));
  const int wake = common::AddShutdownCallback([&svc] {
    svc.flush_deadline_ns = SteadyNs() + static_cast<int64_t>(svc.c.flush_timeout_s * 1e9);
    for (auto& q : svc.queues) q->Wake();
  });

  std::vector<std::thread> workers;
  workers.reserve(static_cast<size_t>(config.reward.workers));
  for (int w = 0; w < config.reward.workers; ++w) {
    workers.emplace_back([&svc, w] { svc.WorkerLoop(w); });
  }
  status.SetState(names::kStateRunning);
  svc.TakeLoop();
  status.SetState(names::kStateStopping);
  if (svc.flush_deadline_ns.load() == std::numeric_limits<int64_t>::max()) {
    svc.flush_deadline_ns = SteadyNs() + static_cast<int64_t>(config.reward.flush_timeout_s * 1e9);
  }
  for (auto& q : svc.queues) q->Close();
  for (auto& t : workers) t.join();
  const int64_t left_ms =
      std::max<int64_t>(0, (svc.flush_deadline_ns.load() - SteadyNs()) / 1'000'000);
  if (!svc.writer.WaitForAcknowledgments(std::chrono::milliseconds(left_ms))) {
    spdlog::warn("not every labelled segment was acknowledged within flush_timeout_s");
  }
  status.Stop();
  common::RemoveShutdownCallback(wake);
  spdlog::info("stopped after labelling {} segments ({} dropped)", svc.segments_labelled.Value(),
               svc.segments_dropped.Value());
  return 0;
}

}  // namespace flam::reward_service
