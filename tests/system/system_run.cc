#include "tests/system/system_run.h"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <signal.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "common/child_process.h"
#include "tests/learner/service/process_test_support.h"
#include "tests/transport/test_samples.h"

namespace flam::system_test {
namespace {

using Clock = std::chrono::steady_clock;
using common::ChildProcess;
namespace fs = std::filesystem;

constexpr const char* kIp = "/usr/sbin/ip";

std::string ReadFile(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The last `n` lines of `text`.
std::string Tail(const std::string& text, size_t n) {
  size_t pos = text.size();
  for (size_t i = 0; i <= n && pos != std::string::npos && pos > 0; ++i) {
    pos = text.rfind('\n', pos - 1);
  }
  return pos == std::string::npos ? text : text.substr(pos + 1);
}

// Waits (pidfd + poll, no sleep loop) until `pid` is gone, at most `timeout`.
bool WaitGone(int pid, std::chrono::milliseconds timeout) {
  const int fd = static_cast<int>(syscall(SYS_pidfd_open, pid, 0));
  if (fd < 0) return errno == ESRCH;
  pollfd p{fd, POLLIN, 0};
  const int ready = poll(&p, 1, static_cast<int>(timeout.count()));
  close(fd);
  return ready > 0;
}

void Ip(const std::vector<std::string>& args) {
  std::vector<std::string> argv = {kIp};
  argv.insert(argv.end(), args.begin(), args.end());
  const CommandResult r = RunCommand(argv, std::chrono::seconds(20));
  if (r.exit_code != 0) {
    std::string cmd = "ip";
    for (const auto& a : args) cmd += " " + a;
    throw std::runtime_error(cmd + " failed: " + r.output);
  }
}

}  // namespace

fs::path BinDir() {
  const char* dir = std::getenv("FLAM_BIN_DIR");
  if (dir == nullptr || *dir == '\0') {
    throw std::runtime_error("FLAM_BIN_DIR is not set (ctest sets it to <build>/bin)");
  }
  return dir;
}

fs::path SourceDir() { return FLAM_SOURCE_DIR; }

std::string TinyRunYaml(const std::string& extra_yaml) {
  std::string yaml =
      "run:\n"
      "  task: h1-stand-v0\n"
      "  seed: 5\n"
      "  segment_steps: 50\n"
      "actor:\n"
      "  max_steps_per_s: 50\n"  // 2 actors: 100 env steps/s, about what the tiny learner takes
      "  status_period_ms: 250\n"
      "reward:\n"
      "  status_period_ms: 250\n"
      "learner:\n"
      "  steps: 0\n"
      "  seed_steps: 300\n"
      "  publish_every: 10\n"
      "  status_period_ms: 250\n";
  for (const std::string& key : flam::testing::TinyAgentKeys()) {
    const size_t eq = key.find('=');
    yaml += "  " + key.substr(0, eq) + ": " + key.substr(eq + 1) + "\n";
  }
  return yaml + extra_yaml;
}

CommandResult RunCommand(const std::vector<std::string>& argv, std::chrono::milliseconds timeout) {
  std::vector<std::string> shell = {"/bin/sh", "-c", "exec \"$@\" 2>&1", "sh"};
  shell.insert(shell.end(), argv.begin(), argv.end());
  const auto deadline = Clock::now() + timeout;
  ChildProcess child(shell);
  CommandResult result;
  while (auto line = child.ReadLine(
             std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()))) {
    result.output += *line + "\n";
  }
  const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
  if (auto status = child.Wait(std::max(left, std::chrono::milliseconds(0)))) {
    result.exit_code = *status;
  }
  return result;  // a child still running is killed by ~ChildProcess
}

const nlohmann::json* Snapshot::Process(const std::string& role, uint32_t id) const {
  if (!json_.contains("processes")) return nullptr;
  for (const auto& p : json_["processes"]) {
    if (p.value("role", "") == role && p.value("id", uint32_t{0}) == id) return &p;
  }
  return nullptr;
}

bool Snapshot::Alive(const std::string& role, uint32_t id) const {
  const nlohmann::json* p = Process(role, id);
  return p != nullptr && p->value("alive", false);
}

double Snapshot::Metric(const std::string& role, uint32_t id, const std::string& name,
                        double fallback) const {
  const nlohmann::json* p = Process(role, id);
  if (p == nullptr || !p->contains("metrics") || !(*p)["metrics"].contains(name)) return fallback;
  return (*p)["metrics"][name].get<double>();
}

int64_t Snapshot::WeightsVersion(const std::string& role, uint32_t id) const {
  const nlohmann::json* p = Process(role, id);
  return p == nullptr ? -1 : p->value("weights_version", int64_t{-1});
}

size_t Snapshot::alive() const { return json_.value("alive", size_t{0}); }

SystemRun::SystemRun(const std::string& test_name, int domain, const std::string& run_yaml,
                     const std::string& netns, const std::string& host)
    : name_(transport::testing::UniqueRunName(test_name)),
      domain_(domain),
      netns_(netns),
      tmp_(fs::temp_directory_path() / ("flam-system-" + name_ + (host.empty() ? "" : "-" + host))),
      runs_(tmp_ / "runs"),
      config_(tmp_ / "run.yaml") {
  fs::remove_all(tmp_);
  fs::create_directories(runs_);
  std::ofstream(config_) << run_yaml;
}

SystemRun::~SystemRun() {
  if (fs::exists(run_dir() / "launch.env"))
    Flam("down", {"--timeout", "10"}, std::chrono::minutes(2));
  // Whatever did not stop (or a launcher that failed half-way) is killed.
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(run_dir() / "pids", ec)) {
    const std::string process = entry.path().stem().string();
    Kill9(process);
  }
  if (::testing::Test::HasFailure()) {
    for (const auto& entry : fs::directory_iterator(run_dir() / "logs", ec)) {
      std::cerr << "---- " << entry.path().filename().string() << " (last lines)\n"
                << Tail(ReadFile(entry.path()), 25);
    }
  }
  fs::remove_all(tmp_, ec);
}

std::vector<std::string> SystemRun::Prefix() const {
  if (netns_.empty()) return {};
  return {kIp, "netns", "exec", netns_};
}

CommandResult SystemRun::Flam(const std::string& command, const std::vector<std::string>& args,
                              std::chrono::milliseconds timeout) const {
  std::vector<std::string> argv = Prefix();
  const std::vector<std::string> launcher = {"/usr/bin/env",
                                             "FLAM_BIN=" + BinDir().string(),
                                             "FLAM_RUNS=" + runs_.string(),
                                             (SourceDir() / "deploy" / "flam").string(),
                                             command,
                                             "--run",
                                             name_};
  argv.insert(argv.end(), launcher.begin(), launcher.end());
  if (command == "up" || command == "run") {
    for (const std::string& a : {std::string("--config"), config_.string(), std::string("--domain"),
                                 std::to_string(domain_)}) {
      argv.push_back(a);
    }
  }
  argv.insert(argv.end(), args.begin(), args.end());
  return RunCommand(argv, timeout);
}

Snapshot SystemRun::Top(int expect, double wait_s) const {
  std::vector<std::string> args = {"--config",    config_.string(),
                                   "--run",       name_,
                                   "--domain",    std::to_string(domain_),
                                   "--once",      "--json",
                                   "--wait",      fmt::format("{}", wait_s),
                                   "--expect",    std::to_string(expect),
                                   "--log-level", "warn"};
  args.insert(args.end(), monitor_flags_.begin(), monitor_flags_.end());
  const CommandResult r =
      RunTool((BinDir() / "flam-top").string(), args,
              std::chrono::milliseconds(static_cast<int64_t>(wait_s * 1000) + 20'000));
  // Exit code 3 (fewer processes than expected) still prints the snapshot.
  std::istringstream lines(r.output);
  for (std::string line; std::getline(lines, line);) {
    if (line.starts_with("{")) return Snapshot(nlohmann::json::parse(line, nullptr, false));
  }
  return Snapshot(nlohmann::json{{"flam_top_output", r.output}, {"exit_code", r.exit_code}});
}

std::optional<Snapshot> SystemRun::WaitFor(int expect,
                                           const std::function<bool(const Snapshot&)>& done,
                                           std::chrono::seconds timeout, std::string* last) const {
  const auto deadline = Clock::now() + timeout;
  while (true) {
    Snapshot s = Top(expect);
    if (done(s)) return s;
    if (Clock::now() >= deadline) {
      if (last != nullptr) *last = s.Dump();
      return std::nullopt;
    }
  }
}

CommandResult SystemRun::RunTool(const std::string& path, const std::vector<std::string>& args,
                                 std::chrono::milliseconds timeout) const {
  std::vector<std::string> argv = Prefix();
  argv.push_back(path);
  argv.insert(argv.end(), args.begin(), args.end());
  return RunCommand(argv, timeout);
}

int SystemRun::Pid(const std::string& process) const {
  std::ifstream in(run_dir() / "pids" / (process + ".pid"));
  int pid = -1;
  return (in >> pid) ? pid : -1;
}

bool SystemRun::Kill9(const std::string& process) const {
  const int pid = Pid(process);
  if (pid <= 0 || kill(pid, SIGKILL) != 0) return false;
  return WaitGone(pid, std::chrono::seconds(10));
}

std::string SystemRun::Log(const std::string& process) const {
  return ReadFile(run_dir() / "logs" / (process + ".log"));
}

NetnsPair::NetnsPair(const std::string& tag)
    : a_(fmt::format("flam-{}-a-{}", tag, getpid())),
      b_(fmt::format("flam-{}-b-{}", tag, getpid())),
      veth_(fmt::format("flv{}", getpid() % 1'000'000)) {
  Ip({"netns", "add", a_});
  try {
    Ip({"netns", "add", b_});
    Ip({"link", "add", veth_, "netns", a_, "type", "veth", "peer", "name", veth_, "netns", b_});
    Ip({"-n", a_, "addr", "add", std::string(kAddressA) + "/24", "dev", veth_});
    Ip({"-n", b_, "addr", "add", std::string(kAddressB) + "/24", "dev", veth_});
    for (const std::string& ns : {a_, b_}) {
      Ip({"-n", ns, "link", "set", "lo", "up"});
      Ip({"-n", ns, "link", "set", veth_, "up"});
    }
  } catch (...) {
    RunCommand({kIp, "netns", "del", a_}, std::chrono::seconds(20));
    RunCommand({kIp, "netns", "del", b_}, std::chrono::seconds(20));
    throw;
  }
}

NetnsPair::~NetnsPair() {
  // Deleting A removes the veth pair with it.
  RunCommand({kIp, "netns", "del", a_}, std::chrono::seconds(20));
  RunCommand({kIp, "netns", "del", b_}, std::chrono::seconds(20));
}

}  // namespace flam::system_test
