// The `reward` section of the shared run file: everything flam-reward owns (its prior, the Eq. 3-7
// constants, the service's own settings). Plain C++ (no transport), so that a build without DDS,
// whose flam-reward only scores files offline, reads the same layout.
#pragma once

#include <cstdint>
#include <string>

#include "common/config.h"
#include "common/run_config.h"
#include "reward_service/prior/motion_prior.h"
#include "reward_service/reward/stabilizing_reward.h"

namespace flam::reward_service {

// DDIM steps the service samples with unless the config says otherwise: 4 label ~2x as many
// segments per second as the default model's 8 with the same held-out separation (bench/reward;
// the measurements are in the README).
inline constexpr int kServiceSampleSteps = 4;

// The `reward` section of the run file: the prior, the Eq. 3-7 constants (flat:
// reward.joint_threshold, reward.distance, ...) and the service's own settings.
struct RewardSection {
  PriorOptions prior = [] {
    PriorOptions p;
    p.sample_steps = kServiceSampleSteps;
    return p;
  }();
  RewardConfig equations;
  std::string shard = "0/1";
  int workers = 1;           // labelling threads (each: one prior, one torch thread)
  int batch_segments = 8;    // segments per labelling batch at most
  int queue_batches = 1;     // batches waiting per worker at most
  int take_timeout_ms = 20;  // how long to wait for a fuller batch once a segment is in
  double flush_timeout_s = 10;
  int status_period_ms = 1000;
  int64_t max_segments = 0;  // stop after labelling this many (0: run until a signal); for tests

  template <class V>
  void Visit(V& v) {
    using common::Range;
    v.Section("prior", prior);
    equations.Visit(v);
    v.Field("shard", shard, "i/M: label only actor_id % M == i");
    v.Field("workers", workers, "labelling threads", Range<int>{1, 64});
    v.Field("batch_segments", batch_segments, "segments per labelling batch at most",
            Range<int>{1, 1024});
    v.Field("queue_batches", queue_batches,
            "batches waiting per worker at most; when full, segments stay in the DDS reader "
            "(back-pressure on the actors)",
            Range<int>{1, 64});
    v.Field("take_timeout_ms", take_timeout_ms,
            "wait at most this long for a fuller batch once a segment is in (ms)",
            Range<int>{1, 10000});
    v.Field("flush_timeout_s", flush_timeout_s,
            "shutdown: seconds to keep publishing the labelled segments already taken",
            Range<double>{0, 3600});
    v.Field("status_period_ms", status_period_ms, "status publication period (ms)",
            Range<int>{50, 600000});
    v.Field("max_segments", max_segments, "exit after this many labelled segments (0: never)",
            Range<int64_t>{0, int64_t{1} << 50});
  }
};

// What the offline reward tools read of a run file: the run (seed, l_s) and the reward section
// (flam-reward --score without the transport, flam-render).
struct OfflineRewardConfig {
  common::RunSection run;
  RewardSection reward;
  template <class V>
  void Visit(V& v) {
    v.Section("run", run);
    v.Section("reward", reward);
    common::IgnoreOtherSections(v, {"run", "reward"});
  }
};

}  // namespace flam::reward_service
