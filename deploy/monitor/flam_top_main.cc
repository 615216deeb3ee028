// flam-top: a live terminal view of a FLAM run, from the DDS status topic (flam/status).
//   flam-top [--run NAME] [--domain D] [--dds V] [--config FILE]     live table, redrawn each
//   second flam-top --once [--json] [--wait S] [--expect N]                  one snapshot for
//   scripts
#include <sys/ioctl.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <iostream>

#include "common/cli.h"
#include "common/config.h"
#include "common/run_config.h"
#include "common/shutdown.h"
#include "deploy/monitor/run_view.h"
#include "transport/transport.h"

namespace {

struct TopConfig {
  flam::common::RunSection run;  // who belongs to the run (flam::monitor::Membership)
  flam::transport::TransportConfig transport;
  template <class V>
  void Visit(V& v) {
    v.Section("run", run);
    v.Section("transport", transport);
    flam::common::IgnoreOtherSections(v, {"run", "transport"});
  }
};

// The status reader holds this many processes (keys) at most, far above kMaxInstances: a flood of
// invented processes must not fill the reader before the run's own are seen. Keep-last 1 and taken
// at once, so each costs ~100 bytes while it is not sampling.
constexpr int kMonitorInstances = 65536;

double MonotonicS() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

int TerminalWidth() {
  winsize ws = {};
  if (ioctl(STDOUT_FILENO, TIOCGWINSZ, &ws) == 0 && ws.ws_col > 0) return ws.ws_col;
  return 160;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"flam-top: live view of a FLAM run from the DDS status topic"};
  flam::common::ProcessFlags flags;
  flam::common::AddProcessFlags(app, flags);
  bool once = false, json = false;
  double wait_s = 3.0, interval_s = 1.0, lost_after_s = 5.0;
  int expect = 0;
  app.add_flag("--once", once, "print one snapshot and exit");
  app.add_flag("--json", json, "print JSON instead of a table");
  app.add_option("--wait", wait_s, "--once: seconds to collect statuses before printing")
      ->check(CLI::Range(0.0, 600.0));
  app.add_option("--expect", expect,
                 "--once: print as soon as this many processes are alive (still at most --wait s)")
      ->check(CLI::Range(0, 100000));
  app.add_option("--interval", interval_s, "seconds between redraws")->check(CLI::Range(0.1, 60.0));
  app.add_option("--lost-after", lost_after_s,
                 "seconds without a status before a process is shown as lost")
      ->check(CLI::Range(1.0, 3600.0));

  return flam::common::RunProcess("flam-top", argc, argv, app, flags, [&]() -> int {
    TopConfig cfg;
    flam::common::LoadConfig(cfg, flags.config_path, flags.AllOverrides());
    if (flags.print_config) {
      std::cout << flam::common::DumpConfig(cfg);
      return 0;
    }
    auto participant = flam::transport::Participant::Create(cfg.transport);
    flam::transport::TopicSpec spec = flam::transport::StatusTopic();
    spec.max_instances = kMonitorInstances;
    flam::transport::Reader<flam::msg::ProcessStatus> reader(participant, spec);
    flam::monitor::RunView view(lost_after_s, flam::monitor::Membership::Of(cfg.run));
    std::vector<flam::msg::ProcessStatus> batch;
    const double start = MonotonicS();
    double next_draw = start + (once ? wait_s : 0.0);
    const bool color = !json && isatty(STDOUT_FILENO);
    while (!flam::common::ShutdownRequested()) {
      batch.clear();
      // At most one sample per instance the reader holds: a flood of status samples cannot keep
      // one call taking forever and the table from being drawn.
      reader.Take(batch, std::chrono::milliseconds(100),
                  static_cast<size_t>(flam::transport::kMaxInstances));
      const double now = MonotonicS();
      for (const auto& s : batch) view.Update(s, now);
      const bool expected_reached =
          expect > 0 && view.AliveCount(now) >= static_cast<size_t>(expect);
      if (now < next_draw && !(once && expected_reached)) continue;
      if (json) {
        std::cout << view.ToJson(cfg.transport.run, now).dump() << std::endl;
      } else {
        if (!once && color) std::cout << "\033[H\033[2J";
        std::cout << view.RenderTable(cfg.transport.run, now, TerminalWidth(), color) << std::flush;
      }
      if (once) return (expect > 0 && !expected_reached) ? 3 : 0;
      next_draw = now + interval_s;
    }
    return 0;
  });
}
