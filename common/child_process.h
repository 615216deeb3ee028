// A child process for the multi-process tests and the benchmarks' orchestrators: started with
// posix_spawn (never fork after DDS threads exist), its stdout either read line by line with a
// timeout or written with its stderr to a log file, its exit awaited with a timeout (pidfd + poll:
// no sleep loops). Killed and reaped on destruction if still running.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace flam::common {

class ChildProcess {
 public:
  // Starts argv[0] (a path) with the given arguments, its stdout piped to ReadLine; stderr is
  // inherited. Throws std::runtime_error.
  explicit ChildProcess(const std::vector<std::string>& argv);
  // The same with stdout and stderr written to `log` (appended to, or truncated first).
  enum class LogMode { kTruncate, kAppend };
  ChildProcess(const std::vector<std::string>& argv, const std::filesystem::path& log,
               LogMode mode = LogMode::kTruncate);
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  // The next line the child wrote to stdout (without the newline), or nullopt on timeout or EOF.
  std::optional<std::string> ReadLine(std::chrono::milliseconds timeout);
  // Reads lines until one starts with `prefix`; returns it, or nullopt on timeout or EOF.
  std::optional<std::string> WaitForLine(std::string_view prefix,
                                         std::chrono::milliseconds timeout);
  // The exit status once the child exited (128 + signal when killed), or nullopt on timeout.
  std::optional<int> Wait(std::chrono::milliseconds timeout);
  // Sends SIGTERM and waits for the exit status (nullopt on timeout).
  std::optional<int> Terminate(std::chrono::milliseconds timeout);
  // Sends `signal` unless the child has been reaped.
  void Signal(int signal);

  pid_t pid() const { return pid_; }

 private:
  void Start(const std::vector<std::string>& argv, const std::filesystem::path* log, LogMode mode);

  pid_t pid_ = -1;
  int pidfd_ = -1;
  int stdout_fd_ = -1;
  std::string buffer_;  // read but not yet returned
  std::optional<int> status_;
};

}  // namespace flam::common
