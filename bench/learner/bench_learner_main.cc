// flam-bench-learner: ms per TD-MPC2 update and per planning call against the same matrix
// products done raw (bench/learner/learner_bench.h). Prints one JSON document.
//
//   flam-bench-learner [--robots h1 h1hand] [--threads 1 2] [--model-size 5]
//                      [--compare-savings] [--ablate-savings] [--only update|plan]
#include <CLI/CLI.hpp>
#include <cstdlib>
#include <iostream>

#include "bench/learner/learner_bench.h"
#include "common/log.h"

int main(int argc, char** argv) {
  CLI::App app("flam-bench-learner: TD-MPC2 update and planning cost vs raw GEMMs (JSON)");
  flam::bench::LearnerBenchOptions o;
  app.add_option("--robots", o.robots, "h1 (obs 51, action 19) and/or h1hand (obs 151, action 61)")
      ->check(CLI::IsMember({"h1", "h1hand"}));
  app.add_option("--threads", o.threads, "torch thread counts to run")->check(CLI::Range(1, 1024));
  app.add_option("--warmup", o.warmup, "untimed calls first")->check(CLI::Range(0, 100));
  app.add_option("--repeats", o.repeats, "timed calls (median reported)")
      ->check(CLI::Range(1, 1000));
  app.add_option("--model-size", o.model_size, "model size")
      ->check(CLI::IsMember({"1", "5", "19", "48", "317"}));
  app.add_flag("--compare-savings", o.compare_savings,
               "also time with the exact savings switched off (the official code's FLOPs)");
  app.add_flag("--ablate-savings", o.ablate_savings, "also time with each saving off on its own");
  app.add_option("--only", o.only, "time just the update or just planning, without the baseline")
      ->check(CLI::IsMember({"update", "plan"}));
  CLI11_PARSE(app, argc, argv);
  try {
    flam::common::InitLogging("flam-bench-learner", "info");  // to stderr: stdout is the JSON
    nlohmann::json out = flam::bench::MeasureLearner(o);
    double load[3] = {0, 0, 0};
    if (getloadavg(load, 3) == 3) out["load_average_1_5_15"] = {load[0], load[1], load[2]};
    const char* wait = std::getenv("OMP_WAIT_POLICY");
    out["omp_wait_policy"] = wait ? wait : "(unset: active)";
    std::cout << out.dump(2) << std::endl;
  } catch (const std::exception& e) {
    std::cerr << "flam-bench-learner: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
