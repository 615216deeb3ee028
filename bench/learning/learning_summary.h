// flam-bench-learning's summary of the finished runs: OUT/summary.json (per task and method the
// return at each evaluation step, final return, area under the curve, steps to reach given returns,
// R_S and R_T per step of the last interval, the task return per training episode of each
// interval, wall time; FLAM minus TD-MPC2; the unfinished runs, listed apart and not counted) and
// OUT/learning.png (mean and min-max band over seeds, published curves, the success bar; below,
// R_S per step and the task return per training episode).
#pragma once

#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bench/learning/learning_curves.h"
#include "bench/learning/learning_runs.h"

namespace flam::bench {

struct SummaryOptions {
  std::vector<std::string> tasks;
  std::vector<uint64_t> seeds;
  std::vector<Method> methods;
  int64_t eval_freq = 2000;  // the curves are put on its multiples
  std::string out;           // the runs' folder, where summary.json and learning.png go
  std::string reach_text;    // comma list of returns for steps-to-reach ("": 10/25/50/100% of bar)
  struct Reference {
    std::string label;
    ReferenceBand band;
  };
  std::map<std::string, std::vector<Reference>> references;  // published curves, by task
  bool complete = true;  // every run finished (false too when a run without done.json is found)
};

// TASK=LABEL=FILE[#SELECTOR] entries (--reference) read into bands by task (ReadReference).
// Throws common::ConfigError for a malformed entry.
std::map<std::string, std::vector<SummaryOptions::Reference>> ParseReferences(
    const std::vector<std::string>& references);

// Writes summary.json (and prints it) and learning.png (a warning instead when no PNG can be
// drawn); returns the summary.
nlohmann::json SummarizeAndPlot(const SummaryOptions& options);

}  // namespace flam::bench
