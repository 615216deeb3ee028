#include "transport/transport.h"

#include <fmt/format.h>
#include <malloc.h>
#include <spdlog/spdlog.h>
#include <time.h>

#include <mutex>

#include "common/shutdown.h"
#include "transport/backend.h"
#include "transport/host_network.h"

namespace flam::transport {

Vendor ParseVendor(std::string_view name) {
  if (name == "fastdds") return Vendor::kFastDds;
  if (name == "cyclone") return Vendor::kCyclone;
  throw TransportError(fmt::format(
      "transport.dds '{}': unknown DDS implementation; allowed are fastdds, cyclone", name));
}

std::string_view VendorName(Vendor vendor) {
  return vendor == Vendor::kFastDds ? "fastdds" : "cyclone";
}

namespace detail {

Clock::time_point DeadlineAfter(std::chrono::milliseconds timeout) {
  const auto now = Clock::now();
  if (timeout.count() <= 0) return now;
  if (timeout >
      std::chrono::duration_cast<std::chrono::milliseconds>(Clock::time_point::max() - now))
    return Clock::time_point::max();
  return now + timeout;
}

MatchCount::MatchCount() : state_(std::make_shared<State>()) {
  // The callback holds its own reference: it may run (from the shutdown watcher thread) after this
  // object is gone.
  shutdown_callback_ = common::AddShutdownCallback([state = state_] {
    std::lock_guard lock(state->mu);
    state->cv.notify_all();
  });
}

MatchCount::~MatchCount() { common::RemoveShutdownCallback(shutdown_callback_); }

void MatchCount::Set(int count) {
  std::lock_guard lock(state_->mu);
  state_->count = count;
  state_->cv.notify_all();
}

int MatchCount::Get() const {
  std::lock_guard lock(state_->mu);
  return state_->count;
}

bool MatchCount::WaitAtLeast(int n, Clock::time_point deadline) const {
  std::unique_lock lock(state_->mu);
  state_->cv.wait_until(lock, deadline,
                        [&] { return state_->count >= n || common::ShutdownRequested(); });
  return state_->count >= n;
}

}  // namespace detail

namespace {

// glibc returns freed memory at the top of its heap to the OS above a 128 KB trim threshold and
// serves blocks above its mmap threshold with fresh mappings, so a 150 KB segment or 20 MB weights
// sample, allocated and freed at the sample rate, is page-faulted in again every time: measured
// 4-5x the CPU per sample and a reader that falls behind (docs/transport.md). This keeps up to
// `keep_freed_mb` of freed memory for reuse and serves blocks up to 32 MB (the largest mmap
// threshold glibc accepts on 64-bit) from the heap. Process-wide, so the first participant sets it.
void KeepFreedMemory(int keep_freed_mb) {
  static std::once_flag once;
  std::call_once(once, [keep_freed_mb] {
    if (keep_freed_mb <= 0) return;
    constexpr int kHeapBlocksUpTo = 32 << 20;
    if (mallopt(M_MMAP_THRESHOLD, kHeapBlocksUpTo) != 1 ||
        mallopt(M_TRIM_THRESHOLD, keep_freed_mb << 20) != 1) {
      spdlog::warn(
          "transport.keep_freed_mb = {}: the C library refused the setting; large "
          "samples cost more CPU",
          keep_freed_mb);
    }
  });
}

uint64_t RealtimeNs() {
  timespec ts{};
  clock_gettime(CLOCK_REALTIME, &ts);
  return static_cast<uint64_t>(ts.tv_sec) * 1'000'000'000ull + static_cast<uint64_t>(ts.tv_nsec);
}

}  // namespace

// ---- Participant
// ----------------------------------------------------------------------------------

std::shared_ptr<Participant> Participant::Create(const TransportConfig& config) {
  ValidateTransportConfig(config);
  WarnIfSocketBuffersCapped(config.socket_buffer_bytes);
  KeepFreedMemory(config.keep_freed_mb);
  std::unique_ptr<detail::ParticipantImpl> impl;
  switch (ParseVendor(config.dds)) {
    case Vendor::kFastDds:
      impl = detail::CreateFastDdsParticipant(config);
      break;
    case Vendor::kCyclone:
      impl = detail::CreateCycloneParticipant(config);
      break;
  }
  return std::shared_ptr<Participant>(new Participant(std::move(impl)));
}

Participant::Participant(std::unique_ptr<detail::ParticipantImpl> impl) : impl_(std::move(impl)) {}
Participant::~Participant() = default;

Vendor Participant::vendor() const { return impl_->vendor(); }
const TransportConfig& Participant::config() const { return impl_->config(); }

// ---- Writer
// ---------------------------------------------------------------------------------------

template <class T>
Writer<T>::Writer(std::shared_ptr<Participant> participant, TopicSpec spec)
    : participant_(std::move(participant)),
      impl_(participant_->impl().CreateWriter(spec, detail::Tag<T>{})) {}

template <class T>
Writer<T>::~Writer() = default;

template <class T>
bool Writer<T>::Write(T& sample) {
  sample.header().format_version(msg::kFormatVersion);
  sample.header().seq(seq_ + 1);
  sample.header().send_time_ns(RealtimeNs());
  if (impl_->Write(sample) == detail::WriteResult::kBackPressure) return false;
  ++seq_;
  return true;
}

template <class T>
bool Writer<T>::WriteAsIs(const T& sample) {
  return impl_->Write(sample) == detail::WriteResult::kOk;
}

template <class T>
int Writer<T>::MatchedReaders() const {
  return impl_->MatchedReaders();
}

template <class T>
bool Writer<T>::WaitForReaders(int n, std::chrono::milliseconds timeout) const {
  return impl_->WaitForReaders(n, detail::DeadlineAfter(timeout));
}

template <class T>
bool Writer<T>::WaitForAcknowledgments(std::chrono::milliseconds timeout) const {
  return impl_->WaitForAcknowledgments(timeout);
}

// ---- Reader
// ---------------------------------------------------------------------------------------

template <class T>
Reader<T>::Reader(std::shared_ptr<Participant> participant, TopicSpec spec)
    : participant_(std::move(participant)),
      impl_(participant_->impl().CreateReader(spec, detail::Tag<T>{})),
      rejections_(spec.name) {}

template <class T>
Reader<T>::~Reader() = default;

template <class T>
size_t Reader<T>::Take(std::vector<T>& out, std::chrono::milliseconds timeout, size_t max_samples) {
  const auto deadline = detail::DeadlineAfter(timeout);
  while (true) {
    const size_t first = out.size();
    impl_->TakeAvailable(out, max_samples);
    size_t kept = first;
    for (size_t i = first; i < out.size(); ++i) {
      if (auto rejection = Validate(out[i], participant_->config().limits)) {
        rejections_.Count(rejection->reason, rejection->detail);
        continue;
      }
      if (kept != i) out[kept] = std::move(out[i]);
      ++kept;
    }
    out.erase(out.begin() + static_cast<std::ptrdiff_t>(kept), out.end());
    if (kept > first) return kept - first;
    if (common::ShutdownRequested() || detail::Clock::now() >= deadline) return 0;
    impl_->WaitForData(deadline);
  }
}

template <class T>
int Reader<T>::MatchedWriters() const {
  return impl_->MatchedWriters();
}

template <class T>
bool Reader<T>::WaitForWriters(int n, std::chrono::milliseconds timeout) const {
  return impl_->WaitForWriters(n, detail::DeadlineAfter(timeout));
}

template <class T>
RejectionCounts Reader<T>::Rejections() const {
  return rejections_.Snapshot();
}

template class Writer<msg::TrajectorySegment>;
template class Writer<msg::LabelledSegment>;
template class Writer<msg::PolicyWeights>;
template class Writer<msg::ProcessStatus>;
template class Reader<msg::TrajectorySegment>;
template class Reader<msg::LabelledSegment>;
template class Reader<msg::PolicyWeights>;
template class Reader<msg::ProcessStatus>;

}  // namespace flam::transport
