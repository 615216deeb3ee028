// The vendor interface behind Participant, Writer<T> and Reader<T> (transport.h). Internal to
// transport: each backend (fastdds/, cyclone/) implements it; nothing outside includes it
// except the transport's own tests.
#pragma once

#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <vector>

#include "transport/transport.h"

namespace flam::transport::detail {

using Clock = std::chrono::steady_clock;

enum class WriteResult { kOk, kBackPressure };

template <class T>
class WriterImpl {
 public:
  virtual ~WriterImpl() = default;
  // Publishes `sample` as it is. kBackPressure: a reliable writer's history stayed full for the
  // topic's max_blocking_time. Throws TransportError on any other failure.
  virtual WriteResult Write(const T& sample) = 0;
  virtual int MatchedReaders() const = 0;
  virtual bool WaitForReaders(int n, Clock::time_point deadline) const = 0;
  virtual bool WaitForAcknowledgments(std::chrono::milliseconds timeout) const = 0;
};

template <class T>
class ReaderImpl {
 public:
  virtual ~ReaderImpl() = default;
  // Appends up to `max_samples` received samples (unvalidated) without waiting; returns how many.
  virtual size_t TakeAvailable(std::vector<T>& out, size_t max_samples) = 0;
  // Blocks until data may have arrived since the last TakeAvailable began, `deadline` passes, or
  // shutdown is requested.
  virtual void WaitForData(Clock::time_point deadline) = 0;
  virtual int MatchedWriters() const = 0;
  virtual bool WaitForWriters(int n, Clock::time_point deadline) const = 0;
};

template <class T>
struct Tag {};

// One participant's endpoint factories, one overload pair per message type.
class ParticipantImpl {
 public:
  explicit ParticipantImpl(TransportConfig config) : config_(std::move(config)) {}
  virtual ~ParticipantImpl() = default;
  ParticipantImpl(const ParticipantImpl&) = delete;
  ParticipantImpl& operator=(const ParticipantImpl&) = delete;

  virtual Vendor vendor() const = 0;
  const TransportConfig& config() const { return config_; }

#define FLAM_TRANSPORT_ENDPOINTS(Type)                                                          \
  virtual std::unique_ptr<WriterImpl<Type>> CreateWriter(const TopicSpec& spec, Tag<Type>) = 0; \
  virtual std::unique_ptr<ReaderImpl<Type>> CreateReader(const TopicSpec& spec, Tag<Type>) = 0;
  FLAM_TRANSPORT_ENDPOINTS(msg::TrajectorySegment)
  FLAM_TRANSPORT_ENDPOINTS(msg::LabelledSegment)
  FLAM_TRANSPORT_ENDPOINTS(msg::PolicyWeights)
  FLAM_TRANSPORT_ENDPOINTS(msg::ProcessStatus)
#undef FLAM_TRANSPORT_ENDPOINTS

 private:
  TransportConfig config_;
};

// A counter that threads wait on (matched endpoints); wakes on every change and on shutdown.
// Thread-safe.
class MatchCount {
 public:
  MatchCount();
  ~MatchCount();
  MatchCount(const MatchCount&) = delete;
  MatchCount& operator=(const MatchCount&) = delete;

  void Set(int count);
  int Get() const;
  // True once the count is >= n; false at the deadline or on shutdown.
  bool WaitAtLeast(int n, Clock::time_point deadline) const;

 private:
  struct State {
    mutable std::mutex mu;
    mutable std::condition_variable cv;
    int count = 0;  // guarded by mu
  };
  std::shared_ptr<State> state_;  // shared with the shutdown callback, which may outlive us
  int shutdown_callback_;
};

// Deadline for a relative timeout, saturating instead of overflowing for huge timeouts.
Clock::time_point DeadlineAfter(std::chrono::milliseconds timeout);

std::unique_ptr<ParticipantImpl> CreateFastDdsParticipant(const TransportConfig& config);
std::unique_ptr<ParticipantImpl> CreateCycloneParticipant(const TransportConfig& config);

}  // namespace flam::transport::detail
