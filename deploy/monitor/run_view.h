// flam-top's model of a run: the newest ProcessStatus of every process, with liveness, weights
// staleness per actor and run totals; rendered as a terminal table or as JSON.
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <tuple>
#include <vector>

#include "common/id_set.h"
#include "common/run_config.h"
#include "idl/messages.h"

namespace flam::monitor {

// Who belongs to the run, from its run file: the learner run.learner_id, the actors of
// run.actor_ids, reward shards below kMaxRewardShards and launchers. Anyone else is "unknown":
// shown after the run's own processes, at most kUnknownPerHost per host, never counted as alive.
// Status samples are not authenticated; a member's key copied by another participant is not
// detected here.
struct Membership {
  uint32_t learner_id = common::RunSection{}.learner_id;
  common::IdSet actors = common::RunSection{}.AdmittedActors();
  static Membership Of(const common::RunSection& run) {
    return {run.learner_id, run.AdmittedActors()};
  }
};
inline constexpr uint32_t kMaxRewardShards = 256;
inline constexpr size_t kUnknownPerHost = 8;
inline constexpr size_t kUnknownHosts = 32;

struct ProcessView {
  std::string role;
  uint32_t id = 0;
  std::string host;
  uint32_t pid = 0;
  std::string state;
  uint32_t weights_version = 0;
  double last_seen_s = 0;  // local monotonic time the newest status arrived
  double send_time_s = 0;  // writer's wall clock at send
  std::map<std::string, double> metrics;
  std::vector<float> recent_returns;
  bool member = true;  // false: not a process of the run (Membership)

  // Metric value, or `fallback` when the process does not report it.
  double Metric(const std::string& name, double fallback = 0.0) const;
  // Sum of every "rejected.<reason>" metric.
  double Rejected() const;
};

class RunView {
 public:
  // A process whose newest status is older than `lost_after_s` is shown as lost.
  explicit RunView(double lost_after_s = 5.0, Membership membership = {})
      : lost_after_s_(lost_after_s), membership_(std::move(membership)) {}

  // Records `status`, received at local monotonic time `now_s`.
  void Update(const msg::ProcessStatus& status, double now_s);

  bool IsMember(const std::string& role, uint32_t id) const;
  // The run's processes ordered learner, reward, actors, launchers, then by id; then the unknown
  // ones that are kept, by host.
  std::vector<const ProcessView*> Processes() const;
  // Unknown statuses not kept (beyond kUnknownPerHost per host or kUnknownHosts hosts).
  uint64_t unknown_dropped() const { return unknown_dropped_; }
  bool Alive(const ProcessView& p, double now_s) const {
    return now_s - p.last_seen_s <= lost_after_s_;
  }
  // Members alive (unknown processes never count).
  size_t AliveCount(double now_s) const;
  size_t UnknownAliveCount(double now_s) const;
  // Weights versions an actor is behind the newest version any learner reports (0 if none),
  // negative when it is ahead of every learner (weights no learner of the run published).
  int64_t Staleness(const ProcessView& p) const;

  nlohmann::json ToJson(const std::string& run, double now_s) const;
  // A terminal table `width` columns wide (no ANSI colours when `color` is false).
  std::string RenderTable(const std::string& run, double now_s, int width, bool color) const;

 private:
  using Key = std::tuple<int, std::string, uint32_t>;
  double lost_after_s_;
  Membership membership_;
  std::map<Key, ProcessView> processes_;                       // members
  std::map<std::string, std::map<Key, ProcessView>> unknown_;  // by host
  uint64_t unknown_dropped_ = 0;
};

}  // namespace flam::monitor
