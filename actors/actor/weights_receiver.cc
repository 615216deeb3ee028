#include "actors/actor/weights_receiver.h"

#include <fmt/format.h>

#include <chrono>

#include "common/log.h"
#include "common/seed.h"
#include "common/shutdown.h"

namespace flam::actor {
namespace {

constexpr uint64_t kStreamPolicy = 21;  // acting-policy noise, per (actor, env, version)

transport::Rejection Reject(transport::RejectReason reason, std::string detail) {
  return {reason, std::move(detail)};
}

}  // namespace

std::optional<transport::Rejection> CheckWeightsFit(const msg::PolicyWeights& w,
                                                    const WeightsTarget& t) {
  if (w.learner_id() != t.learner_id) {
    return Reject(transport::RejectReason::kForeignWriter,
                  fmt::format("weights version {} from learner id {}; this run's learner is {} "
                              "(run.learner_id)",
                              w.header().policy_version(), w.learner_id(), t.learner_id));
  }
  const std::string task = w.header().task_id().to_string();
  if (task != t.task_id) {
    return Reject(transport::RejectReason::kUnknownTask,
                  fmt::format("weights version {} are for task '{}', this actor runs '{}'",
                              w.header().policy_version(), task, t.task_id));
  }
  learner::ModelSpec spec;
  try {
    spec = learner::ParseModelSpec(w.model_spec());
  } catch (const std::invalid_argument& e) {
    return Reject(transport::RejectReason::kWrongShape, e.what());
  }
  if (spec.dims.obs_dim != t.obs_dim || spec.dims.action_dim != t.action_dim) {
    return Reject(transport::RejectReason::kWrongShape,
                  fmt::format("weights version {} are for obs_dim {} / action_dim {}, task '{}' "
                              "has {} / {}",
                              w.header().policy_version(), spec.dims.obs_dim, spec.dims.action_dim,
                              t.task_id, t.obs_dim, t.action_dim));
  }
  if (spec.tensor_shapes.size() != w.tensor_numel().size()) {
    return Reject(transport::RejectReason::kWrongShape,
                  fmt::format("model_spec lists {} tensors, tensor_numel has {}",
                              spec.tensor_shapes.size(), w.tensor_numel().size()));
  }
  for (size_t i = 0; i < spec.tensor_shapes.size(); ++i) {
    int64_t numel = 1;
    for (int64_t d : spec.tensor_shapes[i]) numel *= d;
    if (numel != static_cast<int64_t>(w.tensor_numel()[i])) {
      return Reject(transport::RejectReason::kWrongShape,
                    fmt::format("tensor {} ('{}') has {} values, its shape needs {}", i,
                                i < spec.tensor_names.size() ? spec.tensor_names[i] : "?",
                                w.tensor_numel()[i], numel));
    }
  }
  return std::nullopt;
}

std::unique_ptr<PolicySet> BuildPolicySet(const msg::PolicyWeights& w, const WeightsTarget& t) {
  learner::ExportedPolicy exported;
  exported.model_spec = w.model_spec();
  exported.tensor_numel = w.tensor_numel();
  exported.data = w.data();
  auto set = std::make_unique<PolicySet>();
  set->version = w.header().policy_version();
  set->act_randomly = w.act_randomly();
  set->learner_env_steps = w.learner_env_steps();
  set->send_time_ns = w.header().send_time_ns();
  for (int env = 0; env < t.envs; ++env) {
    set->policies.push_back(std::make_unique<learner::ActingPolicy>(
        exported, common::DeriveSeed(t.run_seed, {kStreamPolicy, t.actor_id,
                                                  static_cast<uint64_t>(env), set->version})));
  }
  return set;
}

WeightsReceiver::WeightsReceiver(std::shared_ptr<transport::Participant> participant,
                                 WeightsTarget target)
    : target_(std::move(target)),
      reader_(std::move(participant)),
      rejections_(std::string(transport::kWeightsTopic)) {
  shutdown_callback_ = common::AddShutdownCallback([this] {
    std::lock_guard lock(mu_);
    pending_cv_.notify_all();
  });
  thread_ = std::thread([this] { Loop(); });
}

WeightsReceiver::~WeightsReceiver() { Stop(); }

void WeightsReceiver::Stop() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
  if (shutdown_callback_ >= 0) common::RemoveShutdownCallback(shutdown_callback_);
  shutdown_callback_ = -1;
}

std::unique_ptr<PolicySet> WeightsReceiver::WaitNewest(std::chrono::milliseconds timeout) {
  std::unique_lock lock(mu_);
  pending_cv_.wait_for(lock, timeout,
                       [&] { return pending_ != nullptr || common::ShutdownRequested(); });
  return std::move(pending_);
}

std::unique_ptr<PolicySet> WeightsReceiver::TakeNewest() {
  std::lock_guard lock(mu_);
  return std::move(pending_);
}

void WeightsReceiver::Retire(std::unique_ptr<PolicySet> old) {
  if (!old) return;
  std::lock_guard lock(mu_);
  retired_.push_back(std::move(old));
}

transport::RejectionCounts WeightsReceiver::Rejections() const {
  transport::RejectionCounts total = reader_.Rejections();
  const transport::RejectionCounts own = rejections_.Snapshot();
  for (size_t i = 0; i < total.by_reason.size(); ++i) total.by_reason[i] += own.by_reason[i];
  return total;
}

void WeightsReceiver::Accept(const msg::PolicyWeights& w) {
  const uint32_t version = w.header().policy_version();
  if (version <= newest_.load() && w.learner_id() == target_.learner_id) {
    return;  // a re-delivery of what this actor already has
  }
  if (auto rejection = CheckWeightsFit(w, target_)) {
    rejections_.Count(rejection->reason, rejection->detail);
    return;
  }
  const uint32_t newest = newest_.load();
  if (newest > 0 && version - newest > target_.max_version_jump) {
    rejections_.Count(transport::RejectReason::kOutOfRange,
                      fmt::format("weights version {} is {} versions ahead of the applied {} "
                                  "(actor.max_version_jump {})",
                                  version, version - newest, newest, target_.max_version_jump));
    return;
  }
  std::unique_ptr<PolicySet> set;
  try {
    set = BuildPolicySet(w, target_);
  } catch (const std::invalid_argument& e) {
    rejections_.Count(transport::RejectReason::kWrongShape, e.what());
    return;
  }
  newest_ = version;
  if (first_weights_ms_.load() < 0) {
    first_weights_ms_ = std::chrono::duration_cast<std::chrono::milliseconds>(
                            std::chrono::steady_clock::now() - created_)
                            .count();
  }
  std::lock_guard lock(mu_);
  if (pending_) retired_.push_back(std::move(pending_));  // never picked up: superseded
  pending_ = std::move(set);
  pending_cv_.notify_all();
}

void WeightsReceiver::Loop() {
  std::vector<msg::PolicyWeights> batch;
  while (!stop_ && !common::ShutdownRequested()) {
    batch.clear();
    try {
      reader_.Take(batch, std::chrono::milliseconds(200));
      // Keep-last 1: normally one sample; Accept skips what is not newer than the newest
      // accepted.
      for (const auto& w : batch) Accept(w);
    } catch (const std::exception& e) {
      // Weights that cannot be taken or turned into policies are counted, and the actor acts on
      // with what it has.
      rejections_.Count(transport::RejectReason::kWrongShape,
                        std::string("weights could not be applied: ") + e.what());
    }
    std::vector<std::unique_ptr<PolicySet>> old;
    {
      std::lock_guard lock(mu_);
      old.swap(retired_);
    }
  }
}

}  // namespace flam::actor
