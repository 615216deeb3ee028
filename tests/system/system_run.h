// What the system tests drive: a FLAM run started with the real launcher (deploy/flam) and the real
// executables, watched with `flam-top --once --json`, optionally inside a network namespace.
//
// Every run has its own run name, DDS domain and run folder (FLAM_RUNS in a temporary directory),
// so `ctest -j2` never mixes two tests' traffic or files. The destructor stops the run (deploy/flam
// down) and SIGKILLs whatever is left in its pid files, also when the test failed half-way.
// Conditions are waited for by polling flam-top snapshots (each one waits for statuses itself),
// never by sleeping.
#pragma once

#include <chrono>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace flam::system_test {

// The run file of the system tests: h1-stand-v0 with a tiny TD-MPC2 model (updates of a few ms),
// 50-step segments, paced actors, 250 ms status periods, no step budget. `extra_yaml` is appended
// (more top-level sections, e.g. a transport section).
std::string TinyRunYaml(const std::string& extra_yaml = "");

struct CommandResult {
  int exit_code = -1;  // -1: did not exit within the timeout (then killed)
  std::string output;  // stdout and stderr
};

// Runs argv[0] (an absolute path) to completion, at most `timeout`.
CommandResult RunCommand(const std::vector<std::string>& argv, std::chrono::milliseconds timeout);

// A snapshot of `flam-top --once --json`.
class Snapshot {
 public:
  explicit Snapshot(nlohmann::json json) : json_(std::move(json)) {}
  const nlohmann::json& json() const { return json_; }
  // The process with this role and id, or nullptr.
  const nlohmann::json* Process(const std::string& role, uint32_t id) const;
  bool Alive(const std::string& role, uint32_t id) const;
  // A metric of that process; `fallback` when the process or the metric is missing.
  double Metric(const std::string& role, uint32_t id, const std::string& name,
                double fallback = -1) const;
  int64_t WeightsVersion(const std::string& role, uint32_t id) const;
  size_t alive() const;
  std::string Dump() const { return json_.dump(1); }

 private:
  nlohmann::json json_;
};

class SystemRun {
 public:
  // `netns`: run every command of this run inside that network namespace ("" for none). `host`
  // names one host of a multi-host run: the hosts share the run name, domain and run file text and
  // have run folders of their own, as separate machines would.
  SystemRun(const std::string& test_name, int domain, const std::string& run_yaml,
            const std::string& netns = "", const std::string& host = "");
  ~SystemRun();
  SystemRun(const SystemRun&) = delete;
  SystemRun& operator=(const SystemRun&) = delete;

  const std::string& name() const { return name_; }
  int domain() const { return domain_; }
  const std::filesystem::path& config() const { return config_; }
  std::filesystem::path run_dir() const { return runs_ / name_; }

  // deploy/flam COMMAND --run NAME --config CONFIG --domain D ARGS... (`up`/`run` get the config
  // and domain, the other commands read them back from launch.env).
  CommandResult Flam(const std::string& command, const std::vector<std::string>& args = {},
                     std::chrono::milliseconds timeout = std::chrono::seconds(120)) const;
  // flam-top --once --json, returning as soon as `expect` processes are alive (at most wait_s).
  Snapshot Top(int expect, double wait_s = 2.0) const;
  // Polls Top until `done` holds; returns that snapshot, or nullopt after `timeout` (then `last`,
  // if given, holds the last snapshot seen).
  std::optional<Snapshot> WaitFor(int expect, const std::function<bool(const Snapshot&)>& done,
                                  std::chrono::seconds timeout, std::string* last = nullptr) const;
  // Flags every Top adds to flam-top's (a secure run's monitor identity: deploy/flam's
  // transport.security --set flags).
  void set_monitor_flags(std::vector<std::string> flags) { monitor_flags_ = std::move(flags); }
  // Another executable of the build, run to completion inside this run's namespace.
  CommandResult RunTool(const std::string& path, const std::vector<std::string>& args,
                        std::chrono::milliseconds timeout) const;

  // The pid in pids/NAME.pid (learner, reward-0, actor-1, ...), or -1.
  int Pid(const std::string& process) const;
  // kill -9 of that process; true if it was running and is gone.
  bool Kill9(const std::string& process) const;
  // The text of logs/NAME.log ("" when there is none).
  std::string Log(const std::string& process) const;

 private:
  std::vector<std::string> Prefix() const;  // ip netns exec NS (or nothing)

  std::string name_;
  int domain_;
  std::string netns_;
  std::filesystem::path tmp_;
  std::filesystem::path runs_;
  std::filesystem::path config_;
  std::vector<std::string> monitor_flags_;
};

// Two network namespaces joined by a veth pair whose two ends have the same name (so one run
// file's transport.interface fits both "hosts"), addresses 10.200.0.1 (A) and 10.200.0.2 (B), as
// docs/transport.md §11. Deleted (with the veth) on destruction.
class NetnsPair {
 public:
  // Throws std::runtime_error with the `ip` output when namespaces cannot be made (not root, no
  // CAP_SYS_ADMIN): the caller skips.
  explicit NetnsPair(const std::string& tag);
  ~NetnsPair();
  NetnsPair(const NetnsPair&) = delete;
  NetnsPair& operator=(const NetnsPair&) = delete;

  const std::string& a() const { return a_; }
  const std::string& b() const { return b_; }
  const std::string& interface() const { return veth_; }
  static constexpr const char* kAddressA = "10.200.0.1";
  static constexpr const char* kAddressB = "10.200.0.2";

 private:
  std::string a_, b_, veth_;
};

// The build's executables (FLAM_BIN_DIR, set by ctest) and the repository root.
std::filesystem::path BinDir();
std::filesystem::path SourceDir();

}  // namespace flam::system_test
