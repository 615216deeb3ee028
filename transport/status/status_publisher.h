// The ProcessStatus publisher every FLAM process runs (flam/status, read by flam-top): once per
// period, at once on a state change, and a final "stopping" status on Stop(). Each status carries
// the process's MetricsRegistry snapshot, the rates of chosen counters (common::RateMeter, also set
// as gauges in the registry so that --metrics-port shows them), its weights version and its recent
// episode returns.
//
// Metric names: a process registers "flam_" + the status name of idl/status_names.h (Prometheus
// style, e.g. flam_env_steps, flam_rejected{reason="wrong_shape"}); the status carries the names
// without the prefix and with labels flattened ("env_steps", "rejected.wrong_shape"), which is
// what flam-top reads. StatusCounter/StatusGauge/SetRejections below do the naming.
//
// Threads: one background thread owns the DDS writer. Every public member is thread-safe.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <thread>
#include <utility>
#include <vector>

#include "common/metrics.h"
#include "idl/messages.h"
#include "transport/transport.h"

namespace flam::status {

// Prefix of every project metric in the Prometheus export.
inline constexpr std::string_view kPrometheusPrefix = "flam_";

// "flam_" + status_name (e.g. "env_steps" -> "flam_env_steps").
std::string PrometheusName(std::string_view status_name);

// The registry's counter / gauge for a status metric name of idl/status_names.h.
common::Counter& StatusCounter(common::MetricsRegistry& registry, std::string_view status_name,
                               const std::string& help);
common::Gauge& StatusGauge(common::MetricsRegistry& registry, std::string_view status_name,
                           const std::string& help);

// Sets the gauges flam_rejected{reason=...} (status "rejected.<reason>") to `counts` for every
// reason with a non-zero count.
void SetRejections(common::MetricsRegistry& registry, const transport::RejectionCounts& counts);

// The status metric name of a registry snapshot entry ("flam_rejected.wrong_shape" ->
// "rejected.wrong_shape"); names without the prefix are kept as they are.
std::string StatusMetricName(std::string_view snapshot_name);

struct StatusOptions {
  std::string role;  // msg::status::kRole*
  uint32_t process_id = 0;
  std::string task_id;  // goes into header.task_id (may be empty)
  uint64_t run_seed = 0;
  std::chrono::milliseconds period{1000};
  size_t max_recent_returns = 20;
  // Counters (status names) whose per-second rate is published under the paired name, e.g.
  // {kEnvSteps, kEnvStepsPerS}.
  std::vector<std::pair<std::string, std::string>> rates;
  // Called on the publisher thread before each status is built, to refresh gauges that mirror
  // state held elsewhere (queue depths, a reader's rejection counts). Must be thread-safe with
  // respect to the process's other threads.
  std::function<void()> collect;
  // Monotonic clock in seconds for the rates (tests inject their own).
  std::function<double()> clock;
  // How long Stop() waits for the monitors to acknowledge the final status.
  std::chrono::milliseconds stop_ack_timeout{1000};
};

class StatusPublisher {
 public:
  // Creates the writer and starts the publisher thread in state "starting" (published at once).
  // `registry` must outlive the publisher. Throws transport::TransportError.
  StatusPublisher(std::shared_ptr<transport::Participant> participant,
                  common::MetricsRegistry& registry, StatusOptions options);
  // Stop(), then joins.
  ~StatusPublisher();
  StatusPublisher(const StatusPublisher&) = delete;
  StatusPublisher& operator=(const StatusPublisher&) = delete;

  // Changes the state (msg::status::kState*); a change is published at once.
  void SetState(std::string_view state);
  std::string state() const;
  void SetWeightsVersion(uint32_t version);
  // Appends an episode return; the status keeps the newest max_recent_returns.
  void AddReturn(float episode_return);

  // Publishes a status now and returns once the publisher thread has written it (or was stopped).
  void PublishNow();
  // Statuses written so far.
  uint64_t published() const;

  // Publishes the final "stopping" status, waits (bounded) for its acknowledgment and ends the
  // thread. Idempotent.
  void Stop();

 private:
  void Loop();
  msg::ProcessStatus Build(std::string_view state, uint32_t weights_version,
                           const std::vector<float>& returns, double now_s);

  std::shared_ptr<transport::Participant> participant_;
  common::MetricsRegistry& registry_;
  StatusOptions options_;
  transport::Writer<msg::ProcessStatus> writer_;
  std::string host_;
  double start_s_ = 0;
  // Publisher thread only.
  std::vector<std::pair<common::RateMeter, common::Gauge*>> rate_meters_;
  common::Gauge& uptime_;

  mutable std::mutex mu_;  // guards everything below
  std::condition_variable cv_;
  std::string state_;
  uint32_t weights_version_ = 0;
  std::deque<float> returns_;
  uint64_t requested_ = 0;  // publications asked for (state changes, PublishNow)
  uint64_t served_ = 0;     // requests covered by a written status
  uint64_t published_ = 0;  // statuses written
  bool stop_ = false;
  bool stopped_ = false;
  std::thread thread_;
};

}  // namespace flam::status
