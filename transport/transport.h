// The transport: typed writers and readers of the FLAM topics over Fast DDS or Cyclone DDS, chosen
// at run time. Nothing here exposes a vendor type; the message classes are the ones generated from
// idl/flam.idl (idl/messages.h).
//
// Isolation: `domain` selects the DDS domain, `run` becomes the DDS partition of every writer and
// reader, so two runs on one network never see each other's samples.
//
// Threads: a Participant, Writer or Reader may be used from one thread at a time each; different
// writers/readers may be used from different threads concurrently.
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "common/config.h"
#include "idl/messages.h"
#include "transport/security.h"
#include "transport/topics.h"
#include "transport/validation.h"

namespace flam::transport {

class TransportError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class Vendor { kFastDds, kCyclone };

// "fastdds" | "cyclone"; throws TransportError naming the allowed values otherwise.
Vendor ParseVendor(std::string_view name);
std::string_view VendorName(Vendor vendor);

// Transport settings of one process (config section `transport`, and the --dds/--domain/--run
// flags every process takes).
struct TransportConfig {
  std::string dds = "fastdds";
  int domain = 0;
  std::string run = "default";  // DDS partition
  // The defaults keep all traffic on loopback with unicast discovery (lo has no multicast flag on
  // most hosts): one-host runs and tests never touch a real network. Multi-host runs set the NIC
  // (name such as "eth0" or its IPv4 address) and multicast, or peers, or a discovery server.
  std::string interface = "lo";
  // Unicast discovery peers (IPv4 addresses); with multicast off these are the only peers.
  std::vector<std::string> peers = {"127.0.0.1"};
  bool multicast = false;
  // Unicast discovery probes this many participant ports per peer (processes per host).
  int max_participants_per_host = 64;
  // Fast DDS only: "ip:port" of a Fast DDS discovery server; this process becomes its client.
  std::string discovery_server;
  // UDP socket buffer size requested from the OS (clamped by net.core.rmem_max/wmem_max; the
  // participant warns when it is).
  int socket_buffer_bytes = 4 << 20;
  // Reliable writers' heartbeat period: Fast DDS's 3 s default stalls repair (docs/transport.md
  // §9 has the measurements).
  int heartbeat_ms = 50;
  // Fast DDS only: writers add a heartbeat to their data as their history fills, each answered at
  // once. false leaves only the periodic heartbeat: less CPU per sample, but a writer with a full
  // history then waits for it, so use it with a short heartbeat_ms (docs/transport.md §3).
  bool heartbeat_piggyback = true;
  // Fast DDS only: its lock-owner assertions ask the kernel for the thread id ~10 times per
  // datagram received; true answers them from a per-thread cache (transport/fastdds/
  // thread_id_cache.h). Process-wide, set by the first Fast DDS participant.
  bool thread_id_cache = true;
  // Fast DDS only: it sets a send timeout before every datagram that the kernel always refuses;
  // true refuses it without entering the kernel (transport/fastdds/send_timeout_shortcut.h).
  // Process-wide, set by the first Fast DDS participant.
  bool send_timeout_shortcut = true;
  // Fast DDS only: its flow-controller thread retries a writer's taken lock at once, a busy loop
  // beside a writing thread; true makes it sleep between tries and run SCHED_BATCH
  // (transport/fastdds/flow_controller_backoff.h). Process-wide, set by the first Fast DDS
  // participant.
  bool flow_controller_backoff = true;
  // Participant liveliness: peers drop this participant (and unblock writers waiting for its
  // readers' acknowledgments) when they hear nothing from it for lease_ms; it announces itself
  // every announce_ms. The vendors' defaults (20 s / 3 s Fast DDS, 10 s / 8 s Cyclone) left the
  // actors blocked for 10-20 s by a reward service that was killed.
  int lease_ms = 6000;
  int announce_ms = 2000;
  // Freed memory (MB) the process keeps for reuse instead of returning it to the OS; set once per
  // process by its first participant. Large samples are allocated and freed at the sample rate,
  // and with glibc's defaults each one page-faults its memory in again (docs/transport.md).
  int keep_freed_mb = 64;
  // Fast DDS only: exchange data with Fast DDS processes on this host through shared memory
  // (segments of shared_memory_segment_mb in /dev/shm) instead of loopback UDP (docs/transport.md
  // §4). Other hosts and Cyclone peers are reached over UDP either way.
  bool shared_memory = false;
  int shared_memory_segment_mb = 16;
  // What every reader accepts beyond the schema (validation.h); limits.segment_steps is the run's
  // l_s, copied in by each process (ForRun).
  SampleLimits limits;
  // DDS-Security (off by default; docs/security.md).
  SecurityConfig security;

  template <class V>
  void Visit(V& v) {
    v.Choice("dds", dds, "DDS implementation", {"fastdds", "cyclone"});
    v.Field("domain", domain, "DDS domain id", common::Range<int>{0, 232});
    v.Field("run", run, "run name; the DDS partition that isolates this run");
    v.Field("interface", interface, "network interface name or IPv4 address; empty for all");
    v.Field("peers", peers, "unicast discovery peers (IPv4 addresses)");
    v.Field("multicast", multicast, "use multicast for discovery and data");
    v.Field("max_participants_per_host", max_participants_per_host,
            "participants per host reachable by unicast discovery", common::Range<int>{1, 120});
    v.Field("discovery_server", discovery_server,
            "Fast DDS discovery server ip:port (fastdds only)");
    v.Field("socket_buffer_bytes", socket_buffer_bytes, "UDP socket buffer size in bytes",
            common::Range<int>{1 << 16, 1 << 28});
    v.Field("heartbeat_ms", heartbeat_ms, "reliable writer heartbeat period in ms",
            common::Range<int>{5, 3000});
    v.Field("heartbeat_piggyback", heartbeat_piggyback,
            "Fast DDS: writers add heartbeats to their data as their history fills (false: only "
            "the periodic one; pair with a short heartbeat_ms)");
    v.Field("thread_id_cache", thread_id_cache,
            "Fast DDS: answer its thread-id queries (~10 per datagram) from a per-thread cache "
            "instead of the kernel");
    v.Field("send_timeout_shortcut", send_timeout_shortcut,
            "Fast DDS: refuse its out-of-range send timeout (one per datagram) without entering "
            "the kernel, as the kernel would");
    v.Field("flow_controller_backoff", flow_controller_backoff,
            "Fast DDS: its flow-controller thread (repairs) sleeps between tries of a taken "
            "writer lock instead of spinning, and runs SCHED_BATCH");
    v.Field("lease_ms", lease_ms,
            "participant lease: peers forget this process after this long without hearing from "
            "it (ms)",
            common::Range<int>{1000, 3'600'000});
    v.Field("announce_ms", announce_ms,
            "participant announcement period (ms); must be below lease_ms",
            common::Range<int>{100, 600'000});
    v.Field("keep_freed_mb", keep_freed_mb,
            "freed memory (MB) this process keeps for reuse by the next samples; 0: the C "
            "library's default",
            common::Range<int>{0, 2047});
    v.Field("shared_memory", shared_memory,
            "Fast DDS: exchange data with Fast DDS processes on this host through shared memory");
    v.Field("shared_memory_segment_mb", shared_memory_segment_mb,
            "Fast DDS: size of each process's shared-memory segment (MB)",
            common::Range<int>{1, 2047});
    v.Section("limits", limits);
    v.Section("security", security);
  }
};

// `config` with the run's l_s (run.segment_steps) as the readers' bound: what each process passes
// to Participant::Create.
inline TransportConfig ForRun(TransportConfig config, int segment_steps) {
  config.limits.segment_steps = static_cast<uint32_t>(segment_steps);
  return config;
}

namespace detail {
class ParticipantImpl;
template <class T>
class WriterImpl;
template <class T>
class ReaderImpl;
}  // namespace detail

// One DDS domain participant of the chosen vendor. Owns every entity created from it; writers and
// readers keep it alive. Not copyable.
class Participant {
 public:
  // Throws TransportError (bad config, DDS refused to create the participant).
  static std::shared_ptr<Participant> Create(const TransportConfig& config);
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  Vendor vendor() const;
  const TransportConfig& config() const;
  detail::ParticipantImpl& impl() { return *impl_; }

 private:
  explicit Participant(std::unique_ptr<detail::ParticipantImpl> impl);
  std::unique_ptr<detail::ParticipantImpl> impl_;
};

// Writes samples of type T on the topic `spec` (default: the project topic of T, see topics.h).
template <class T>
class Writer {
 public:
  explicit Writer(std::shared_ptr<Participant> participant, TopicSpec spec = DefaultTopic<T>());
  ~Writer();
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  // Publishes `sample`, filling header.format_version, header.seq and header.send_time_ns.
  // Returns false when a reliable writer's history stayed full for the topic's max blocking time
  // (back-pressure from a slow reader); the sample was then not sent and seq is not used up, so
  // writing the same sample again is how to wait it out. Throws TransportError on DDS failures.
  bool Write(T& sample);

  // Publishes `sample` exactly as given, header included (tests of the readers' validation publish
  // malformed samples with it; components use Write). Same back-pressure contract as Write.
  bool WriteAsIs(const T& sample);

  // Number of readers currently matched.
  int MatchedReaders() const;
  // Waits until at least `n` readers are matched or `timeout` passes (or shutdown); true if
  // matched.
  bool WaitForReaders(int n, std::chrono::milliseconds timeout) const;
  // Waits until every matched reader acknowledged everything written; true if they did in time.
  // Caveat (Cyclone, measured): a transient-local reader that matched moments ago counts as up to
  // date until its first acknack, so right after a match this can return before the historical
  // samples went out. Do not delete a writer on the strength of it alone.
  bool WaitForAcknowledgments(std::chrono::milliseconds timeout) const;

 private:
  std::shared_ptr<Participant> participant_;
  std::unique_ptr<detail::WriterImpl<T>> impl_;
  uint64_t seq_ = 0;
};

// Reads samples of type T. Samples that fail validation (validation.h) are dropped, counted per
// reason and logged once per reason; the reader keeps going.
template <class T>
class Reader {
 public:
  explicit Reader(std::shared_ptr<Participant> participant, TopicSpec spec = DefaultTopic<T>());
  ~Reader();
  Reader(const Reader&) = delete;
  Reader& operator=(const Reader&) = delete;

  // Waits up to `timeout` for data (waking early on shutdown, common/shutdown.h), then moves up to
  // `max_samples` valid samples into `out` (appended). Returns how many were appended: 0 only at
  // the timeout or on shutdown (samples that failed validation are counted, not returned, and the
  // wait goes on). Keyed topics deliver in order per instance (key), and the instances that hold
  // data in turn, one sample each, so that one writer's backlog does not hold back the others
  // (docs/transport.md §7).
  size_t Take(std::vector<T>& out, std::chrono::milliseconds timeout,
              size_t max_samples = SIZE_MAX);

  // Number of writers currently matched.
  int MatchedWriters() const;
  bool WaitForWriters(int n, std::chrono::milliseconds timeout) const;

  // Rejections so far, per reason (thread-safe snapshot).
  RejectionCounts Rejections() const;

 private:
  std::shared_ptr<Participant> participant_;
  std::unique_ptr<detail::ReaderImpl<T>> impl_;
  RejectionCounter rejections_;
};

extern template class Writer<msg::TrajectorySegment>;
extern template class Writer<msg::LabelledSegment>;
extern template class Writer<msg::PolicyWeights>;
extern template class Writer<msg::ProcessStatus>;
extern template class Reader<msg::TrajectorySegment>;
extern template class Reader<msg::LabelledSegment>;
extern template class Reader<msg::PolicyWeights>;
extern template class Reader<msg::ProcessStatus>;

}  // namespace flam::transport
