#include "tests/learner/service/process_test_support.h"

#include "common/config.h"
#include "idl/labelled_segment.h"
#include "learner/tdmpc2/agent.h"

namespace flam::testing {

using namespace std::chrono_literals;

const std::vector<std::string>& TinyAgentKeys() {
  static const std::vector<std::string> keys = {
      "model_size=custom", "enc_dim=16",   "mlp_dim=32", "latent_dim=16",  "num_enc_layers=2",
      "num_q=2",           "batch_size=8", "horizon=3",  "num_samples=32", "num_elites=4",
      "num_pi_trajs=4",    "iterations=2", "threads=1"};
  return keys;
}

learner::TdMpc2Config TinyAgentConfig() {
  learner::TdMpc2Config c;
  for (const auto& key : TinyAgentKeys()) common::ApplyOverride(c, key);
  return c;
}

std::vector<std::string> TinyAgentArgs() {
  std::vector<std::string> args;
  for (const auto& key : TinyAgentKeys()) {
    args.push_back("--set");
    args.push_back("learner." + key);
  }
  return args;
}

learner::ExportedPolicy TinyExport(int obs_dim, int action_dim, int episode_length) {
  learner::Agent agent(TinyAgentConfig(), {obs_dim, action_dim, episode_length}, 1);
  return agent.ExportPolicy();
}

std::optional<double> MetricOf(const msg::ProcessStatus& s, const std::string& name) {
  for (const auto& m : s.metrics()) {
    if (m.name().to_string() == name) return m.value();
  }
  return std::nullopt;
}

StatusWatcher::StatusWatcher(std::shared_ptr<transport::Participant> participant)
    : reader_(std::move(participant)) {
  thread_ = std::thread([this] {
    std::vector<msg::ProcessStatus> batch;
    while (!stop_) {
      batch.clear();
      reader_.Take(batch, 100ms);
      if (batch.empty()) continue;
      std::lock_guard lock(mu_);
      for (auto& s : batch) newest_[{s.role().to_string(), s.process_id()}] = std::move(s);
      cv_.notify_all();
    }
  });
}

StatusWatcher::~StatusWatcher() {
  stop_ = true;
  thread_.join();
}

std::optional<msg::ProcessStatus> StatusWatcher::WaitFor(
    const std::string& role, uint32_t id,
    const std::function<bool(const msg::ProcessStatus&)>& match,
    std::chrono::milliseconds timeout) {
  std::unique_lock lock(mu_);
  std::optional<msg::ProcessStatus> found;
  cv_.wait_for(lock, timeout, [&] {
    auto it = newest_.find({role, id});
    if (it == newest_.end() || !match(it->second)) return false;
    found = it->second;
    return true;
  });
  return found;
}

msg::LabelledSegment LabelAsTaskReward(const msg::TrajectorySegment& s) {
  msg::TrajectorySegment copy = s;
  return msg::LabelledFrom(std::move(copy), {.stab_reward = std::vector<float>(s.n_steps(), 0.0f),
                                             .reward = s.task_reward(),
                                             .similar_joints = std::vector<uint8_t>(s.n_steps(), 0),
                                             .lambda = 0.0f,
                                             .expected_return = 750.0f,
                                             .max_episode_length = 1000.0f,
                                             .prior_version = "fake-labeller"});
}

FakeLabeller::FakeLabeller(const std::shared_ptr<transport::Participant>& participant)
    : reader_(participant), writer_(participant) {
  thread_ = std::thread([this] {
    std::vector<msg::TrajectorySegment> batch;
    while (!stop_) {
      batch.clear();
      reader_.Take(batch, 100ms);
      for (const auto& s : batch) {
        msg::LabelledSegment l = LabelAsTaskReward(s);
        while (!writer_.Write(l) && !stop_) {
        }
        ++labelled_;
      }
    }
  });
}

FakeLabeller::~FakeLabeller() {
  stop_ = true;
  thread_.join();
}

}  // namespace flam::testing
