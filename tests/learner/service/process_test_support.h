// Helpers of the learner and actor process tests: a tiny TD-MPC2 config, a watcher of flam/status,
// and a fake labeller that turns TrajectorySegments into LabelledSegments with R = R_T (the reward
// service's stand-in). Everything runs on loopback, in the test's own partition.
//
// Flow control needs separate processes: Fast DDS delivers within one process without its
// reliability protocol, and a keep-all reader at its resource limit then loses samples or stalls
// its writer for good (seen with more than kSegmentHistory segments per actor). Tests of
// back-pressure therefore run flam-actor / flam-learner as child processes.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <tuple>
#include <vector>

#include "learner/tdmpc2/config.h"
#include "learner/tdmpc2/policy.h"
#include "transport/transport.h"

namespace flam::testing {

// A TD-MPC2 model of a few thousand parameters (updates take milliseconds), as config keys of
// the learner section ("model_size=custom", ...).
const std::vector<std::string>& TinyAgentKeys();
learner::TdMpc2Config TinyAgentConfig();
// The same as --set arguments for flam-learner: {"--set", "learner.model_size=custom", ...}.
std::vector<std::string> TinyAgentArgs();

// Exported weights of a freshly initialised tiny agent for the given dims.
learner::ExportedPolicy TinyExport(int obs_dim, int action_dim, int episode_length = 500);

// The value of metric `name` in `s`, or nullopt.
std::optional<double> MetricOf(const msg::ProcessStatus& s, const std::string& name);

// Keeps the newest status of every (role, id) from a reader thread.
class StatusWatcher {
 public:
  explicit StatusWatcher(std::shared_ptr<transport::Participant> participant);
  ~StatusWatcher();
  StatusWatcher(const StatusWatcher&) = delete;
  StatusWatcher& operator=(const StatusWatcher&) = delete;

  // Waits until the newest status of (role, id) satisfies `match`; returns it, or nullopt after
  // `timeout`.
  std::optional<msg::ProcessStatus> WaitFor(
      const std::string& role, uint32_t id,
      const std::function<bool(const msg::ProcessStatus&)>& match,
      std::chrono::milliseconds timeout);

 private:
  transport::Reader<msg::ProcessStatus> reader_;
  std::mutex mu_;
  std::condition_variable cv_;
  std::map<std::pair<std::string, uint32_t>, msg::ProcessStatus> newest_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

// flam/segments -> flam/labelled with R = R_T, R_S = 0, lambda 0, q 750, l_e 1000.
class FakeLabeller {
 public:
  explicit FakeLabeller(const std::shared_ptr<transport::Participant>& participant);
  ~FakeLabeller();
  FakeLabeller(const FakeLabeller&) = delete;
  FakeLabeller& operator=(const FakeLabeller&) = delete;

  uint64_t labelled() const { return labelled_; }

 private:
  transport::Reader<msg::TrajectorySegment> reader_;
  transport::Writer<msg::LabelledSegment> writer_;
  std::atomic<uint64_t> labelled_{0};
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

// The LabelledSegment the fake labeller makes of `s`.
msg::LabelledSegment LabelAsTaskReward(const msg::TrajectorySegment& s);

}  // namespace flam::testing
