// flam-reward's service mode: subscribes to flam/segments, labels segments with the stabilizing
// reward (batched, on worker threads that each own a prior), publishes flam/labelled, and its
// status on flam/status (transport/status). Malformed samples are rejected and counted by the
// transport; this service adds its own rejections (kUnknownTask: no lambda/q for the task;
// kSizeMismatch: pose_dim is not the robot pose layout) to the same counts and keeps running.
//
// Configuration: the `reward` section of the shared run file (RewardSection) plus the `run` and
// `transport` sections every process reads; the other processes' sections are ignored, so one run
// file and one --set list serve every process of a run.
//
// Flow control (no segment is dropped while the run goes on): the main thread takes segments only
// while every worker's queue has room for a batch, so a slow service (or a learner that holds it
// back) leaves segments in the DDS reader, whose keep-all limit pushes back on the actors; a
// labelled write that meets back-pressure is retried until it goes out. A worker owns the actors
// with actor_id % workers == its index, so each actor's segments are published in order.
//
// Sharding: with `shard` "i/M" the service labels only segments with actor_id % M == i, so M
// services split the actors (every service still receives every segment; the filter is local).
//
// Shutdown (SIGINT/SIGTERM, or max_segments): stops taking; the batches already queued are
// labelled and published, retrying back-pressure for at most flush_timeout_s (what is still
// unpublished then is counted as segments_dropped), then the process exits 0. Segments left in the
// reader stay in the actors' transient-local history for the next service.
#pragma once

#include <cstdint>
#include <string>

#include "common/config.h"
#include "common/run_config.h"
#include "reward_service/service/reward_config.h"
#include "transport/transport.h"

namespace flam::reward_service {

// flam-reward's configuration (service and --score modes).
struct RewardProcessConfig {
  common::RunSection run;
  transport::TransportConfig transport;
  RewardSection reward;

  template <class V>
  void Visit(V& v) {
    v.Section("run", run);
    v.Section("transport", transport);
    v.Section("reward", reward);
    common::IgnoreOtherSections(v, {"run", "transport", "reward"});
  }
};

struct Shard {
  uint32_t index = 0, count = 1;
};
// Parses "i/M" (0 <= i < M); throws common::ConfigError naming the value otherwise.
Shard ParseShard(const std::string& text);

// Runs until shutdown (or max_segments); returns the process exit code. metrics_port < 0: no
// Prometheus endpoint.
int RunRewardService(const RewardProcessConfig& config, int metrics_port = -1,
                     const std::string& metrics_bind = "127.0.0.1");

}  // namespace flam::reward_service
