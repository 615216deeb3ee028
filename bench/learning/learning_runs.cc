#include "bench/learning/learning_runs.h"

#include <algorithm>
#include <chrono>
#include <csignal>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <thread>

#include "common/child_process.h"
#include "common/config.h"
#include "common/log.h"
#include "common/shutdown.h"

namespace flam::bench {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// Starts one flam-train-local run with its output appended to run.dir/log.txt.
std::unique_ptr<common::ChildProcess> Start(const Run& run, const fs::path& exe,
                                            const std::string& config,
                                            const std::vector<std::string>& sets) {
  fs::create_directories(run.dir);
  std::vector<std::string> args = {
      exe.string(), "--task", run.task, "--work-dir", run.dir.string(), "--lambda",
      run.method.lambda, "--set", "run.seed=" + std::to_string(run.seed),
      // R_S is measured for plain TD-MPC2 too (logged, not trained on).
      "--set", "learner.stab_metrics=true"};
  if (!config.empty()) args.insert(args.end(), {"--config", config});
  for (const auto& s : sets) args.insert(args.end(), {"--set", s});
  for (const auto& s : run.method.sets) args.insert(args.end(), {"--set", s});
  if (fs::exists(run.dir / "checkpoint.pt")) args.emplace_back("--resume");
  const fs::path log = run.dir / "log.txt";
  auto child =
      std::make_unique<common::ChildProcess>(args, log, common::ChildProcess::LogMode::kAppend);
  spdlog::info("started {} {} seed {} (pid {}, log {})", run.task, run.method.name, run.seed,
               child->pid(), log.string());
  return child;
}

}  // namespace

const std::vector<Method> kMethods = {{"flam", "-1", {}}, {"tdmpc2", "0", {}}};

std::vector<std::string> SplitList(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string item; std::getline(ss, item, ',');) {
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

// Runs every unfinished run, `jobs` at a time. Returns false when interrupted.
bool RunAll(const std::vector<Run>& runs, int jobs, const fs::path& exe, const std::string& config,
            const std::vector<std::string>& sets) {
  using Clock = std::chrono::steady_clock;
  struct Active {
    const Run* run;
    Clock::time_point start;
    std::unique_ptr<common::ChildProcess> child;
    bool stopped = false;  // sent SIGTERM (once: it is checkpointing)
  };
  std::vector<Active> active;
  size_t next = 0;
  bool failed = false;
  while (true) {
    while (!common::ShutdownRequested() && static_cast<int>(active.size()) < jobs &&
           next < runs.size()) {
      const Run& r = runs[next++];
      if (fs::exists(r.done())) continue;
      active.push_back({&r, Clock::now(), Start(r, exe, config, sets)});
    }
    if (active.empty()) break;
    auto it = active.begin();
    std::optional<int> status;
    for (; it != active.end(); ++it) {
      if ((status = it->child->Wait(std::chrono::milliseconds(0)))) break;
    }
    if (!status) {
      if (common::WaitForShutdown(std::chrono::milliseconds(500))) {
        for (Active& a : active) {
          if (!a.stopped) a.child->Signal(SIGTERM);  // they checkpoint and exit 0
          a.stopped = true;
        }
        std::this_thread::sleep_for(
            std::chrono::milliseconds(100));  // the wait returns at once now
      }
      continue;
    }
    const Run& r = *it->run;
    const double wall = std::chrono::duration<double>(Clock::now() - it->start).count();
    active.erase(it);
    const bool ok = *status == 0;
    double before = 0;  // wall time of earlier, interrupted attempts
    if (fs::exists(r.dir / "partial_wall_s")) std::ifstream(r.dir / "partial_wall_s") >> before;
    if (ok && !common::ShutdownRequested()) {
      std::ofstream(r.done()) << json{{"wall_s", before + wall}}.dump() << "\n";
      spdlog::info("finished {} {} seed {} in {:.0f} s", r.task, r.method.name, r.seed,
                   before + wall);
    } else if (ok) {
      std::ofstream(r.dir / "partial_wall_s") << before + wall << "\n";
    } else {
      failed = true;
      spdlog::error("{} {} seed {} failed (status {}); see {}", r.task, r.method.name, r.seed,
                    *status, (r.dir / "log.txt").string());
    }
  }
  if (failed) throw std::runtime_error("some runs failed (see the logs named above)");
  return !common::ShutdownRequested();
}

std::vector<Method> ParseMethods(const std::string& methods_text,
                                 const std::vector<std::string>& variants) {
  std::vector<Method> methods;
  for (const auto& m : SplitList(methods_text)) {
    const auto it = std::find_if(kMethods.begin(), kMethods.end(),
                                 [&](const Method& k) { return k.name == m; });
    if (it == kMethods.end()) throw common::ConfigError("--methods: unknown method '" + m + "'");
    methods.push_back(*it);
  }
  for (const auto& v : variants) {
    const size_t colon = v.find(':');
    const std::string name = v.substr(0, colon);
    if (colon == std::string::npos || name.empty() || colon + 1 >= v.size() ||
        name.find_first_not_of(
            "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-") !=
            std::string::npos) {
      throw common::ConfigError("--variant '" + v +
                                "': expected NAME:KEY=V[,KEY=V...] with a plain NAME");
    }
    methods.push_back({name, "0", SplitList(v.substr(colon + 1))});
  }
  return methods;
}

bool RunEvery(const std::vector<std::string>& tasks, const std::vector<uint64_t>& seeds,
              const std::vector<Method>& methods, const std::filesystem::path& out, int jobs,
              const std::filesystem::path& exe, const std::string& config,
              const std::vector<std::string>& sets) {
  std::vector<Run> runs;
  for (const auto& t : tasks) {
    for (const uint64_t s : seeds) {
      for (const auto& m : methods) {
        runs.push_back({t, m, s, out / t / m.name / ("seed" + std::to_string(s))});
      }
    }
  }
  fs::create_directories(out);
  if (!config.empty()) {
    fs::copy_file(config, out / "config.yaml", fs::copy_options::overwrite_existing);
  }
  const auto started = std::chrono::steady_clock::now();
  const bool complete = RunAll(runs, jobs, exe, config, sets);
  spdlog::info("runs {} after {:.0f} s", complete ? "finished" : "interrupted",
               std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count());
  return complete;
}

}  // namespace flam::bench
