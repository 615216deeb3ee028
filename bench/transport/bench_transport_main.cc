// flam-bench-transport: segment throughput and 20 MB weights delivery per vendor pair against
// Cyclone's ddsperf (bench/transport/transport_bench.h). Prints one JSON document; the same binary
// plays the publisher and subscriber roles of each pair (--role, internal).
//
//   flam-bench-transport [--seconds 4] [--repeat 3] [--weights 5] [--pairs fastdds:cyclone ...]
//                        [--shared-memory] [--no-heartbeat-piggyback] [--no-thread-id-cache]
//                        [--no-send-timeout-shortcut] [--no-flow-controller-backoff]
//                        [--heartbeat-ms 50] [--security] [--no-ddsperf] [--no-pin]
#include <CLI/CLI.hpp>
#include <regex>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "bench/transport/transport_bench.h"
#include "common/config.h"
#include "common/log.h"

int main(int argc, char** argv) {
  using namespace flam;
  using namespace flam::bench;
  CLI::App app(
      "flam-bench-transport: segment throughput and weights delivery per vendor pair vs ddsperf; "
      "prints JSON");
  TransportBenchSettings settings;
  std::string role;
  std::string dds = "fastdds";
  std::string run = "bench";
  int count = 10;
  bool no_ddsperf = false;
  std::vector<std::string> pair_names = {"fastdds:fastdds", "cyclone:cyclone", "fastdds:cyclone",
                                         "cyclone:fastdds"};
  app.add_option("--domain", settings.domain, "DDS domain used by every process of the benchmark")
      ->check(CLI::Range(0, 200));
  app.add_option("--seconds", settings.seconds, "how long each segment publisher writes")
      ->check(CLI::Range(2.0, 600.0));
  app.add_option("--repeat", settings.repeat, "segment runs per pair (and of ddsperf); medians")
      ->check(CLI::Range(1, 20));
  app.add_option("--weights", settings.weights, "20 MB weights samples per pair")
      ->check(CLI::Range(1, 1000));
  app.add_option("--heartbeat-ms", settings.heartbeat_ms, "transport.heartbeat_ms of every process")
      ->check(CLI::Range(5, 3000));
  app.add_option("--pairs", pair_names, "writer:reader vendor pairs")
      ->check([](const std::string& p) {
        const std::regex ok("(fastdds|cyclone):(fastdds|cyclone)");
        return std::regex_match(p, ok) ? std::string()
                                       : "expected writer:reader with fastdds|cyclone, got " + p;
      });
  app.add_flag("--no-ddsperf", no_ddsperf, "skip the ddsperf baseline");
  app.add_flag("--shared-memory", settings.shared_memory,
               "Fast DDS processes exchange data through shared memory (transport.shared_memory)");
  bool no_piggyback = false;
  app.add_flag("--no-heartbeat-piggyback", no_piggyback,
               "Fast DDS writers send only the periodic heartbeat (transport.heartbeat_piggyback "
               "false; pair with a short --heartbeat-ms)");
  bool no_thread_id_cache = false;
  app.add_flag("--no-thread-id-cache", no_thread_id_cache,
               "Fast DDS asks the kernel for every thread id it checks (transport.thread_id_cache "
               "false)");
  bool no_send_timeout_shortcut = false;
  app.add_flag("--no-send-timeout-shortcut", no_send_timeout_shortcut,
               "Fast DDS's refused send timeouts enter the kernel (transport.send_timeout_shortcut "
               "false)");
  bool no_flow_controller_backoff = false;
  app.add_flag("--no-flow-controller-backoff", no_flow_controller_backoff,
               "Fast DDS's flow-controller threads retry a taken writer lock at once "
               "(transport.flow_controller_backoff false)");
  bool no_pin = false;
  app.add_flag("--no-pin", no_pin,
               "let the scheduler place the publisher and the subscriber (default: cores 0 and 1, "
               "ddsperf's too)");
  app.add_option("--role", role, "internal: pub-segments|sub-segments|pub-weights|sub-weights");
  app.add_option("--dds", dds, "internal: vendor of a child role")
      ->check(CLI::IsMember({"fastdds", "cyclone"}));
  app.add_option("--run", run, "internal: run name of a child role");
  app.add_option("--count", count, "internal: weights samples of a child role");
  bool security = false;
  std::vector<std::string> sets;
  app.add_flag("--security", security,
               "run every pair also with DDS-Security, signed and encrypted (transport.security), "
               "and report the ratios to the plain runs");
  app.add_option("--set", sets, "internal: transport.* overrides of a child role");
  CLI11_PARSE(app, argc, argv);
  common::InitLogging("bench-transport", "warn");
  try {
    transport::TransportConfig config = BenchTransportConfig(
        dds, settings.domain, run, settings.heartbeat_ms, settings.shared_memory);
    for (std::string_view set : sets) {
      if (set.starts_with("transport.")) set.remove_prefix(std::string_view("transport.").size());
      common::ApplyOverride(config, set);
    }
    if (!role.empty()) return RunTransportRole(role, config, settings.seconds, count);
    for (const auto& p : pair_names) {
      const size_t colon = p.find(':');
      settings.pairs.emplace_back(p.substr(0, colon), p.substr(colon + 1));
    }
    settings.ddsperf = !no_ddsperf;
    settings.heartbeat_piggyback = !no_piggyback;
    settings.thread_id_cache = !no_thread_id_cache;
    settings.send_timeout_shortcut = !no_send_timeout_shortcut;
    settings.flow_controller_backoff = !no_flow_controller_backoff;
    settings.pin = !no_pin && std::thread::hardware_concurrency() >= 2;
    if (security) settings.security_modes = {"none", "sign", "encrypt"};
    return RunTransportBench(settings);
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
}
