// flam-bench-sim: env steps per second of every task on one core, for the built-in H1 and H1 with
// hands, against bare mj_step and Humanoid-Bench's own models (bench/sim/sim_bench.h). Prints one
// JSON document on stdout.
//
//   flam-bench-sim [--assets <humanoid_bench>/assets] [--robots h1 h1hand] [--tasks walk door]
//                  [--steps 2000] [--hand-steps 500] [--repeats 3] [--cpu 0]
#include <CLI/CLI.hpp>
#include <iostream>

#include "bench/sim/sim_bench.h"

int main(int argc, char** argv) {
  CLI::App app{"Simulation throughput: env vs bare mj_step, built-in models vs Humanoid-Bench's"};
  flam::bench::SimBenchOptions o;
  app.add_option("--assets", o.assets,
                 "Humanoid-Bench's humanoid_bench/assets (adds the reference)");
  app.add_option("--robots", o.robots, "h1 and/or h1hand (h1hand includes h1strong-highbar_hard)")
      ->check(CLI::IsMember({"h1", "h1hand"}));
  app.add_option("--tasks", o.tasks, "task names to run (default: all of each robot)");
  app.add_option("--steps", o.steps, "h1 env steps per measurement")
      ->check(CLI::Range(10, 10000000));
  app.add_option("--hand-steps", o.hand_steps, "h1hand env steps per measurement (~4x slower)")
      ->check(CLI::Range(10, 10000000));
  app.add_option("--repeats", o.repeats, "repetitions; the fastest counts")
      ->check(CLI::Range(1, 100));
  app.add_option("--cpu", o.cpu, "pin the process to this CPU (-1: do not pin)");
  app.add_option("--seed", o.seed, "seed of resets and random actions");
  CLI11_PARSE(app, argc, argv);
  try {
    std::cout << flam::bench::MeasureSimulation(o).dump(2) << std::endl;
  } catch (const std::exception& e) {
    std::cerr << "flam-bench-sim: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
