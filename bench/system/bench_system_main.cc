// flam-bench-system: end-to-end env steps/s of N actors (learner, reward service and actors as
// processes on loopback) against the same actors without DDS, and the weights latency
// (bench/system/system_bench.h). Prints one JSON document.
//
//   flam-bench-system [--actors 1 2 4] [--seconds 15] [--raw-seconds 10] [--work-dir DIR]
//                     [--set section.key=value ...]
#include <fmt/format.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>

#include "bench/system/system_bench.h"
#include "common/log.h"

namespace fs = std::filesystem;

int main(int argc, char** argv) {
  using namespace flam::bench;
  CLI::App app{
      "flam-bench-system: end-to-end env steps/s of N actors vs the same actors without "
      "DDS, and weights latency (JSON)"};
  SystemBenchSettings s;
  bool raw_worker = false;
  uint32_t actor_id = 0;
  app.add_option("--actors", s.actors, "actor counts to measure")->check(CLI::Range(1, 64));
  app.add_option("--seconds", s.seconds, "measurement window of each system run")
      ->check(CLI::Range(1.0, 3600.0));
  app.add_option("--raw-seconds", s.raw_seconds, "measurement window of each raw run")
      ->check(CLI::Range(1.0, 3600.0));
  app.add_option("--domain", s.domain, "DDS domain of the system runs")->check(CLI::Range(0, 232));
  app.add_option("--warmup-timeout", s.warmup_timeout_s,
                 "seconds a system run may take to have every actor act with learned weights")
      ->check(CLI::Range(10.0, 3600.0));
  app.add_option("--work-dir", s.work_dir, "run folders and logs (default: a temporary directory)");
  app.add_option("--set", s.sets,
                 "override a config key of every process of the system runs: --set "
                 "section.key=value (repeatable), e.g. transport.flow_controller_backoff=false");
  app.add_flag("--raw-worker", raw_worker, "(internal) one raw actor without DDS");
  app.add_option("--actor-id", actor_id, "(internal) the raw worker's actor id");
  CLI11_PARSE(app, argc, argv);
  flam::common::InitLogging("flam-bench-system", "warn");
  try {
    if (raw_worker) return RunRawWorker(actor_id, s.raw_seconds);
    const bool temp = s.work_dir.empty();
    if (temp)
      s.work_dir = fs::temp_directory_path() / fmt::format("flam-bench-system-{}", getpid());
    fs::create_directories(s.work_dir);
    const nlohmann::json out = MeasureScaling(s);
    std::cout << out.dump(2) << std::endl;
    if (temp) fs::remove_all(s.work_dir);
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "flam-bench-system: error: " << e.what() << "\n";
    return 1;
  }
}
