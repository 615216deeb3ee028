#include "transport/status/status_publisher.h"

#include <unistd.h>

#include "common/log.h"
#include "idl/status_names.h"

namespace flam::status {
namespace {

constexpr size_t kMaxMetricName = 48;  // ProcessStatus.metrics[].name is string<48>
constexpr size_t kMaxHost = 64;
constexpr size_t kMaxTaskId = 64;
constexpr std::string_view kRejectedFamily = "rejected";  // status prefix without the dot

double SteadyNowS() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::string HostName() {
  char host[256] = {};
  if (gethostname(host, sizeof host - 1) != 0) return "unknown";
  return std::string(host).substr(0, kMaxHost);
}

}  // namespace

std::string PrometheusName(std::string_view status_name) {
  return std::string(kPrometheusPrefix) + std::string(status_name);
}

common::Counter& StatusCounter(common::MetricsRegistry& registry, std::string_view status_name,
                               const std::string& help) {
  return registry.GetCounter(PrometheusName(status_name), help);
}

common::Gauge& StatusGauge(common::MetricsRegistry& registry, std::string_view status_name,
                           const std::string& help) {
  return registry.GetGauge(PrometheusName(status_name), help);
}

void SetRejections(common::MetricsRegistry& registry, const transport::RejectionCounts& counts) {
  for (size_t i = 0; i < counts.by_reason.size(); ++i) {
    if (counts.by_reason[i] == 0) continue;
    const auto reason = static_cast<transport::RejectReason>(i);
    registry
        .GetGauge(PrometheusName(kRejectedFamily), "samples rejected, by reason",
                  {{"reason", std::string(transport::ReasonName(reason))}})
        .Set(static_cast<double>(counts.by_reason[i]));
  }
}

std::string StatusMetricName(std::string_view snapshot_name) {
  if (snapshot_name.starts_with(kPrometheusPrefix))
    snapshot_name.remove_prefix(kPrometheusPrefix.size());
  return std::string(snapshot_name);
}

StatusPublisher::StatusPublisher(std::shared_ptr<transport::Participant> participant,
                                 common::MetricsRegistry& registry, StatusOptions options)
    : participant_(std::move(participant)),
      registry_(registry),
      options_(std::move(options)),
      writer_(participant_),
      host_(HostName()),
      uptime_(StatusGauge(registry, msg::status::kUptimeS, "seconds since the process started")),
      state_(msg::status::kStateStarting) {
  if (!options_.clock) options_.clock = SteadyNowS;
  start_s_ = options_.clock();
  for (const auto& [counter, rate] : options_.rates) {
    rate_meters_.emplace_back(common::RateMeter(),
                              &StatusGauge(registry_, rate, "per-second rate of " + counter));
  }
  requested_ = 1;  // the "starting" status
  thread_ = std::thread([this] { Loop(); });
}

StatusPublisher::~StatusPublisher() { Stop(); }

void StatusPublisher::SetState(std::string_view state) {
  std::lock_guard lock(mu_);
  if (state_ == state || stop_) return;
  state_ = std::string(state);
  ++requested_;
  cv_.notify_all();
}

std::string StatusPublisher::state() const {
  std::lock_guard lock(mu_);
  return state_;
}

void StatusPublisher::SetWeightsVersion(uint32_t version) {
  std::lock_guard lock(mu_);
  weights_version_ = version;
}

void StatusPublisher::AddReturn(float episode_return) {
  std::lock_guard lock(mu_);
  returns_.push_back(episode_return);
  while (returns_.size() > options_.max_recent_returns) returns_.pop_front();
}

void StatusPublisher::PublishNow() {
  std::unique_lock lock(mu_);
  if (stopped_) return;
  const uint64_t target = ++requested_;
  cv_.notify_all();
  cv_.wait(lock, [&] { return served_ >= target || stopped_; });
}

uint64_t StatusPublisher::published() const {
  std::lock_guard lock(mu_);
  return published_;
}

void StatusPublisher::Stop() {
  {
    std::lock_guard lock(mu_);
    stop_ = true;
    cv_.notify_all();
  }
  if (thread_.joinable()) thread_.join();
}

msg::ProcessStatus StatusPublisher::Build(std::string_view state, uint32_t weights_version,
                                          const std::vector<float>& returns, double now_s) {
  uptime_.Set(now_s - start_s_);
  const auto snapshot = registry_.Snapshot();
  // Rates first (they are gauges of the same registry), then the snapshot that includes them.
  for (size_t i = 0; i < rate_meters_.size(); ++i) {
    const std::string counter = PrometheusName(options_.rates[i].first);
    uint64_t total = 0;
    for (const auto& [name, value] : snapshot) {
      if (name == counter) total = static_cast<uint64_t>(value);
    }
    rate_meters_[i].second->Set(rate_meters_[i].first.Update(total, now_s));
  }
  msg::ProcessStatus s;
  s.role(options_.role);
  s.process_id(options_.process_id);
  s.header().episode_id(0);
  s.header().seed(options_.run_seed);
  s.header().task_id(options_.task_id.substr(0, kMaxTaskId));
  s.host(host_);
  s.pid(static_cast<uint32_t>(getpid()));
  s.state(std::string(state));
  s.weights_version(weights_version);
  for (const auto& [name, value] : registry_.Snapshot()) {
    if (s.metrics().size() >= msg::kMaxStatusMetrics) {
      common::WarnOnce("status.too_many_metrics",
                       "status: more than " + std::to_string(msg::kMaxStatusMetrics) +
                           " metrics; the rest are only exported on --metrics-port");
      break;
    }
    std::string status_name = StatusMetricName(name);
    if (status_name.size() > kMaxMetricName) {
      common::WarnOnce("status.long_name." + status_name,
                       "status: metric '" + status_name + "' is longer than " +
                           std::to_string(kMaxMetricName) + " characters; left out of the status");
      continue;
    }
    msg::Metric m;
    m.name(status_name);
    m.value(value);
    s.metrics().push_back(std::move(m));
  }
  s.recent_returns(returns);
  return s;
}

void StatusPublisher::Loop() {
  std::unique_lock lock(mu_);
  auto next = std::chrono::steady_clock::now() + options_.period;
  for (;;) {
    cv_.wait_until(lock, next, [&] { return stop_ || requested_ > served_; });
    const bool final = stop_;
    const std::string state = final ? std::string(msg::status::kStateStopping) : state_;
    if (final) state_ = state;
    const uint32_t version = weights_version_;
    const std::vector<float> returns(returns_.begin(), returns_.end());
    const uint64_t covers = requested_;
    lock.unlock();
    // A status that cannot be built or written is skipped, never the end of the process.
    try {
      if (options_.collect) options_.collect();
      msg::ProcessStatus s = Build(state, version, returns, options_.clock());
      if (!writer_.Write(s)) {
        common::WarnOnce("status.write_blocked",
                         "status: a monitor did not take a status in time; it was skipped");
      }
      if (final) writer_.WaitForAcknowledgments(options_.stop_ack_timeout);
    } catch (const std::exception& e) {
      common::WarnOnce("status.failed", std::string("status: a status was skipped: ") + e.what());
    }
    lock.lock();
    ++published_;
    served_ = covers;
    next = std::chrono::steady_clock::now() + options_.period;
    if (final) {
      stopped_ = true;
      cv_.notify_all();
      return;
    }
    cv_.notify_all();
  }
}

}  // namespace flam::status
