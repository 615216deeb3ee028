// flam-bench-sim: env steps per second of every task on one core, for the built-in H1 (the 14
// locomotion tasks) and the built-in H1 with hands (the same 14 plus the 7 manipulation tasks; the
// h1strong variant for highbar_hard), against two baselines measured in the same run:
//   raw:       the same model stepped with bare mj_step x frame_skip along the very same trajectory
//              (same episode starts and controls), so env/raw - 1 is what the task logic costs
//              (action mapping, mj_rnePostConstraint, observation, reward, termination);
//   reference: with --assets, Humanoid-Bench's own model (mesh collisions) on the same task id, so
//              builtin/reference is the speed-up of the built-in models' primitive collision
//              geometry.
// Times are CPU seconds of the benchmark thread (steps per CPU-second on one core; wall-clock rates
// are printed alongside). Each measurement is repeated, interleaved, and the fastest repetition is
// kept. Mean contacts per step (after each env step) say where collision time goes.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace flam::bench {

struct SimBenchOptions {
  std::string assets;  // Humanoid-Bench's assets directory: adds the reference models
  std::vector<std::string> robots = {"h1", "h1hand"};
  std::vector<std::string> tasks;  // task names; empty: every task of each robot
  int steps = 2000;                // h1 env steps per measurement
  int hand_steps = 500;            // h1hand env steps per measurement
  int repeats = 3;                 // interleaved repetitions; the fastest counts
  int cpu = -1;                    // pin the process to this CPU (-1: do not pin)
  uint64_t seed = 1;
};

// Runs every case and returns the JSON document (per task, per robot summary with targets);
// progress goes to stderr. Throws std::runtime_error.
nlohmann::json MeasureSimulation(const SimBenchOptions& options);

}  // namespace flam::bench
