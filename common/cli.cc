#include "common/cli.h"

#include <cstdio>
#include <exception>

#include "common/log.h"
#include "common/shutdown.h"

namespace flam::common {

std::vector<std::string> ProcessFlags::AllOverrides() const {
  std::vector<std::string> out = overrides;
  if (!run.empty()) out.push_back("transport.run=" + run);
  if (domain >= 0) out.push_back("transport.domain=" + std::to_string(domain));
  if (!dds.empty()) out.push_back("transport.dds=" + dds);
  return out;
}

void AddProcessFlags(CLI::App& app, ProcessFlags& flags, bool with_transport) {
  app.add_option("--config", flags.config_path, "YAML config file (the run's shared config)")
      ->check(CLI::ExistingFile);
  if (with_transport) {
    app.add_option("--run", flags.run, "run name: the DDS partition isolating this run");
    app.add_option("--domain", flags.domain, "DDS domain id")->check(CLI::Range(0, 232));
    app.add_option("--dds", flags.dds, "DDS implementation")
        ->check(CLI::IsMember({"fastdds", "cyclone"}));
  }
  app.add_option("--set", flags.overrides,
                 "override a config key: --set section.key=value (repeatable)");
  app.add_option("--metrics-port", flags.metrics_port,
                 "serve Prometheus metrics on this TCP port (0 = any free port)")
      ->check(CLI::Range(0, 65535));
  app.add_option("--metrics-bind", flags.metrics_bind, "address the metrics endpoint binds to");
  app.add_option("--log-level", flags.log_level, "trace, debug, info, warn, error, off")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "off"}));
  app.add_flag("--print-config", flags.print_config, "print the effective config and exit");
}

int RunProcess(std::string_view name, int argc, char** argv, CLI::App& app,
               const ProcessFlags& flags, const std::function<int()>& body) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help / --version exit 0; every command-line error exits 2 (CLI11's own codes vary).
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
    InitLogging(name, flags.log_level);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%.*s: error: %s\n", static_cast<int>(name.size()), name.data(), e.what());
    return 2;
  }
  InstallShutdownHandlers();
  try {
    return body();
  } catch (const std::exception& e) {
    spdlog::error("error: {}", e.what());
    return 1;
  }
}

}  // namespace flam::common
