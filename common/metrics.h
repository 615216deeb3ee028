// Process counters and gauges, exported two ways: in Prometheus text format over HTTP
// (`--metrics-port`), and as name/value snapshots that processes put into their ProcessStatus
// samples for flam-top.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace flam::common {

// A monotonically increasing count. Thread-safe.
class Counter {
 public:
  void Add(uint64_t n = 1) { value_.fetch_add(n, std::memory_order_relaxed); }
  uint64_t Value() const { return value_.load(std::memory_order_relaxed); }

 private:
  std::atomic<uint64_t> value_{0};
};

// A value that goes up and down. Thread-safe.
class Gauge {
 public:
  void Set(double v) { value_.store(v, std::memory_order_relaxed); }
  double Value() const { return value_.load(std::memory_order_relaxed); }

 private:
  std::atomic<double> value_{0.0};
};

// Events per second over a sliding window, from a counter sampled by the caller's clock.
// Not thread-safe: sample it from one thread (the status publisher).
class RateMeter {
 public:
  explicit RateMeter(std::chrono::duration<double> window = std::chrono::seconds(10))
      : window_(window.count()) {}
  // Records the counter's value at `now_s` (seconds, monotonic) and returns the rate over the
  // window (0 until two samples exist).
  double Update(uint64_t total, double now_s);

 private:
  double window_;
  std::vector<std::pair<double, uint64_t>> samples_;
};

// Named metrics of one process. Names follow Prometheus rules ([a-zA-Z_:][a-zA-Z0-9_:]*), with an
// optional label set: Counter("flam_rejected_total", "why", {{"reason", "size_mismatch"}}).
// Returned references stay valid for the registry's lifetime.
class MetricsRegistry {
 public:
  using Labels = std::vector<std::pair<std::string, std::string>>;

  // Throws std::invalid_argument for a malformed name, or a name reused with another kind.
  Counter& GetCounter(const std::string& name, const std::string& help, const Labels& labels = {});
  Gauge& GetGauge(const std::string& name, const std::string& help, const Labels& labels = {});

  // Prometheus text exposition format 0.0.4.
  std::string RenderPrometheus() const;
  // "name{label=value}" -> value, for ProcessStatus.metrics (labels flattened as name.value).
  std::vector<std::pair<std::string, double>> Snapshot() const;

 private:
  struct Family {
    std::string help;
    bool is_counter = true;
    std::map<Labels, std::unique_ptr<Counter>> counters;
    std::map<Labels, std::unique_ptr<Gauge>> gauges;
  };
  mutable std::mutex mu_;
  std::map<std::string, Family> families_;  // guarded by mu_
};

// Serves GET /metrics (and /) with the registry's Prometheus text on `bind_address:port` from one
// background thread (cpp-httplib). port 0 picks a free port (see port()). Throws std::runtime_error
// when the port cannot be bound. Stops and joins in the destructor.
class MetricsServer {
 public:
  MetricsServer(const MetricsRegistry& registry, int port,
                const std::string& bind_address = "127.0.0.1");
  ~MetricsServer();
  MetricsServer(const MetricsServer&) = delete;
  MetricsServer& operator=(const MetricsServer&) = delete;
  int port() const { return port_; }

 private:
  struct Impl;  // cpp-httplib's server and its thread (metrics.cc)
  const MetricsRegistry& registry_;
  std::unique_ptr<Impl> impl_;
  int port_ = 0;
};

}  // namespace flam::common
