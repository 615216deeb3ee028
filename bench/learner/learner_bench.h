// flam-bench-learner: ms per TD-MPC2 update and per planning call (5M model, B = 256, H = 3) for
// the h1 (obs 51, action 19) and h1hand (obs 151, action 61) sizes at 1 and 2 threads. Baseline, in
// the same run and thread setting: the very matrix products of that update / plan (forward GEMMs,
// and for the update the backward dX/dW GEMMs autograd runs) done raw with at::mm_out on
// preallocated operands. Prints one JSON document: per row the times, overhead = ours / raw, the
// GFLOP we execute, and the reference's FLOP counts (docs/tdmpc2.md §8) with the achieved
// reference-GFLOP/s.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace flam::bench {

struct LearnerBenchOptions {
  std::vector<std::string> robots = {"h1", "h1hand"};
  std::vector<int> threads = {1, 2};  // torch thread counts
  int warmup = 2;                     // untimed calls first
  int repeats = 5;                    // timed calls (median reported)
  std::string model_size = "5";
  bool compare_savings = false;  // also time with the exact savings off (the official FLOPs)
  bool ablate_savings = false;   // also time with each saving off on its own
  std::string only;              // "update" or "plan": time just that, no baseline, no rows
};

// Runs the measurement and returns the JSON document; progress goes to stderr. Throws.
nlohmann::json MeasureLearner(const LearnerBenchOptions& options);

}  // namespace flam::bench
