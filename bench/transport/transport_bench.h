// flam-bench-transport: what the transport delivers on this host, against Cyclone's own ddsperf.
//
// For every writer -> reader vendor pair, a publisher and a subscriber run as two processes (this
// binary again, --role pub/sub) on loopback:
//  - segments: full-size TrajectorySegments (~150 KB) written for --seconds as fast as the writer
//    goes (back-pressure waited out); the subscriber's rate after a 1 s warm-up, loss from the
//    per-writer seq, one-way latency (send_time_ns to take, same host clock), and the CPU per
//    sample in steady state (the publisher's write loop plus the subscriber's measured window);
//  - weights: --weights PolicyWeights of 20 MB, one at a time (the next after the previous one was
//    acknowledged); one-way delivery time from just before write() to after take().
// The baseline is `ddsperf pub size <segment bytes>` / `ddsperf sub` (keep-all, reliable), two more
// processes given the very Cyclone configuration the cyclone backend generates (lo, 127.0.0.1
// peers, no multicast, same buffers and fragment sizes), measured over its steady state the same
// way. Each pair's run follows a ddsperf run of its own (interleaved, --repeat times); the summary
// holds the medians (docs/transport.md §5). Everything runs on one domain of its own; the host is
// shared, so numbers are noisy. --security runs every pair three ways, interleaved: without
// DDS-Security, with everything signed and with everything encrypted (docs/security.md §5); each
// secure publisher and subscriber gets an identity and permissions of its role, made by the
// launcher's own script (deploy/security/pki.sh) for the run of that pair; ddsperf stays plain.
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "transport/transport.h"

namespace flam::bench {

struct TransportBenchSettings {
  int domain = 95;
  double seconds = 5.0;
  int weights = 10;
  int repeat = 3;
  int heartbeat_ms = transport::TransportConfig{}.heartbeat_ms;
  bool shared_memory = false;         // transport.shared_memory of every Fast DDS process
  bool heartbeat_piggyback = true;    // transport.heartbeat_piggyback of every Fast DDS process
  bool thread_id_cache = true;        // transport.thread_id_cache of every Fast DDS process
  bool send_timeout_shortcut = true;  // transport.send_timeout_shortcut of every Fast DDS process
  bool flow_controller_backoff =
      true;  // transport.flow_controller_backoff of every Fast DDS process
  bool ddsperf = true;
  // Each pair's subscriber on core 1 and publisher on core 0 (taskset), ddsperf's likewise: two
  // processes that the scheduler moves between two cores meet on one of them at times, which
  // moved single runs by 2x (docs/transport.md §5). Needs >= 2 cores.
  bool pin = true;
  // DDS-Security protection of each run: "none" (plain), "sign", "encrypt" (docs/security.md);
  // the secure modes' PKI folders live under security_dir.
  std::vector<std::string> security_modes = {"none"};
  std::filesystem::path security_dir;
  std::vector<std::pair<std::string, std::string>> pairs;  // writer, reader vendors
};

// The transport config of every process of the benchmark (loopback, its own domain and run).
transport::TransportConfig BenchTransportConfig(const std::string& dds, int domain,
                                                const std::string& run, int heartbeat_ms,
                                                bool shared_memory = false);

// One child process's role (pub-segments, sub-segments, pub-weights, sub-weights); prints its
// result as one JSON line. Throws std::runtime_error for an unknown role.
int RunTransportRole(const std::string& role, const transport::TransportConfig& config,
                     double seconds, int count);

// Runs every pair (this binary again for each role, ddsperf for the baseline) and prints the JSON
// document; security_modes beyond "none" make a PKI folder under the temporary directory.
int RunTransportBench(TransportBenchSettings settings);

}  // namespace flam::bench
