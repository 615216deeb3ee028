// Receives the learner's PolicyWeights (flam/weights: transient-local, keep-last 1, so a
// (re)started actor gets the newest version at once) on a thread of its own, checks that they fit
// this actor's task, and turns every accepted sample into acting policies, off the stepping thread.
// The stepping thread picks the newest set up between env steps (TakeNewest), so a 20 MB sample
// never stalls stepping.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "learner/tdmpc2/policy.h"
#include "transport/transport.h"

namespace flam::actor {

// The acting policies made from one weights sample: one per environment (an ActingPolicy keeps the
// planner's warm start and its noise stream, so environments do not share one).
struct PolicySet {
  uint32_t version = 0;
  bool act_randomly = true;        // the learner is still in its seed phase
  uint64_t learner_env_steps = 0;  // env steps the learner had trained on when it exported them
  uint64_t send_time_ns = 0;       // the learner's CLOCK_REALTIME when it wrote the sample
  std::vector<std::unique_ptr<learner::ActingPolicy>> policies;
};

// What weights must fit.
struct WeightsTarget {
  std::string task_id;
  int obs_dim = 0;
  int action_dim = 0;
  int envs = 1;
  uint32_t actor_id = 0;
  uint64_t run_seed = 0;
  uint32_t learner_id = 0;  // the run's learner (run.learner_id): weights from others are foreign
  // Once weights are applied, a newer version more than this far ahead is refused (a real learner
  // publishes one version per few dozen updates; a forged far-future version would otherwise
  // shadow every real one, since only newer versions are taken).
  uint32_t max_version_jump = 100'000;
};

// Why `weights` cannot drive `target`'s environments (kForeignWriter: not the run's learner;
// kUnknownTask: another task; kWrongShape: model dims or tensor sizes that do not match), or
// nullopt when they fit. Does not build the
// networks; BuildPolicySet checks the tensor shapes against the spec.
std::optional<transport::Rejection> CheckWeightsFit(const msg::PolicyWeights& weights,
                                                    const WeightsTarget& target);

// One ActingPolicy per environment, seeded from (run seed, actor, env, version). Throws
// std::invalid_argument when the tensors do not match the spec.
std::unique_ptr<PolicySet> BuildPolicySet(const msg::PolicyWeights& weights,
                                          const WeightsTarget& target);

class WeightsReceiver {
 public:
  // Creates the reader and starts the receiving thread. Throws transport::TransportError.
  WeightsReceiver(std::shared_ptr<transport::Participant> participant, WeightsTarget target);
  ~WeightsReceiver();
  WeightsReceiver(const WeightsReceiver&) = delete;
  WeightsReceiver& operator=(const WeightsReceiver&) = delete;

  // The newest set accepted since the last call, or nullptr. Cheap (stepping thread).
  std::unique_ptr<PolicySet> TakeNewest();
  // Waits up to `timeout` (waking on shutdown) for a set, then as TakeNewest.
  std::unique_ptr<PolicySet> WaitNewest(std::chrono::milliseconds timeout);
  // Takes back a set the stepping thread replaced; it is freed on the receiving thread.
  void Retire(std::unique_ptr<PolicySet> old);

  // Newest version accepted (0: none yet).
  uint32_t newest_version() const { return newest_.load(); }
  // Milliseconds from this receiver's creation (subscribing) to the first accepted weights, or -1
  // before any: how long a (re)started actor waits for the learner's newest weights.
  int64_t first_weights_ms() const { return first_weights_ms_.load(); }
  // Rejected samples: the transport's validation and this receiver's own checks.
  transport::RejectionCounts Rejections() const;

  void Stop();

 private:
  void Loop();
  void Accept(const msg::PolicyWeights& weights);

  WeightsTarget target_;
  transport::Reader<msg::PolicyWeights> reader_;
  transport::RejectionCounter rejections_;
  std::atomic<uint32_t> newest_{0};
  std::chrono::steady_clock::time_point created_ = std::chrono::steady_clock::now();
  std::atomic<int64_t> first_weights_ms_{-1};
  std::atomic<bool> stop_{false};

  std::mutex mu_;  // guards the two below
  std::condition_variable pending_cv_;
  int shutdown_callback_ = -1;
  std::unique_ptr<PolicySet> pending_;
  std::vector<std::unique_ptr<PolicySet>> retired_;
  std::thread thread_;
};

}  // namespace flam::actor
