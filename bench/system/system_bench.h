// flam-bench-system: what the whole system delivers, against the same actors without DDS.
//
// For every N in --actors (default 1 2 4), measured in the same run:
//  - raw: N processes (this binary, --raw-worker) that step the run's task and act with the policy
//    prior of a tiny TD-MPC2 model (the system learner's initial weights, actor i's episode seeds),
//    unpaced, with no DDS, no segments and no other process; their summed env steps/s is the
//    baseline;
//  - system: flam-learner (the same tiny model), one flam-reward and N flam-actor, all on loopback
//    in a domain and run of their own, actors unpaced (actor.max_steps_per_s 0) and acting with the
//    prior of the learner's weights, which the learner updates with learning rate 0 so that they
//    act with the raw workers' policy. Once every actor acts with learned weights, a --seconds
//    window measures the actors' summed env steps/s, the env steps/s the learner ingested (end to
//    end), and every weights version's delay from the learner's publication to its use by each
//    actor (actor metric weights_latency_ms, read from the status topic). The learner makes one
//    update per 50 ingested steps and never holds ingest back (update_ratio 0.02, max_update_lag
//    0), so that what is measured is the actor -> reward service -> learner data path, not the
//    learner's update rate.
// ratio = system env steps/s / raw env steps/s (target: >= kRatioTarget; the raw rate is the mean
// of a raw run just before and one just after the system run); weights latency target: < 1000 ms in
// every actor. The CPU time of every process in the window shows where the cores went: on a small
// host the reward service and the learner compete with the actors for them, so ratio_per_cpu_s
// (env steps per CPU-second of the actors, system / raw) separates what DDS and segment building
// cost an actor from what the other processes take away.
#pragma once

#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace flam::bench {

// The system delivers at least this share of the raw actors' env steps/s (docs/transport.md §6).
inline constexpr double kRatioTarget = 0.9;

struct SystemBenchSettings {
  std::vector<int> actors = {1, 2, 4};  // actor counts to measure
  double seconds = 15;                  // measurement window of each system run
  double raw_seconds = 10;              // measurement window of each raw run
  int domain = 130;
  double warmup_timeout_s = 180;   // until every actor acts with learned weights
  std::filesystem::path work_dir;  // run folders and logs
  // Config overrides (section.key=value) given to every process of the system runs, e.g.
  // transport.flow_controller_backoff=false to measure without it.
  std::vector<std::string> sets;
};

// One raw worker (the --raw-worker child): steps the task for `seconds` and prints one JSON line.
int RunRawWorker(uint32_t actor_id, double seconds);

// Every actor count of `settings`: raw before, system, raw after; returns the JSON document.
// Throws std::runtime_error naming the log of a process that failed.
nlohmann::json MeasureScaling(const SystemBenchSettings& settings);

}  // namespace flam::bench
