// flam-top's model of a run: the newest ProcessStatus of every process, with liveness, weights
// staleness per actor and run totals; rendered as a terminal table or as JSON.
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <tuple>
#include <vector>

#include "idl/messages.h"

namespace flam::monitor {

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

  // Metric value, or `fallback` when the process does not report it.
  double Metric(const std::string& name, double fallback = 0.0) const;
  // Sum of every "rejected.<reason>" metric.
  double Rejected() const;
};

class RunView {
 public:
  // A process whose newest status is older than `lost_after_s` is shown as lost.
  explicit RunView(double lost_after_s = 5.0) : lost_after_s_(lost_after_s) {}

  // Records `status`, received at local monotonic time `now_s`.
  void Update(const msg::ProcessStatus& status, double now_s);

  // Processes ordered learner, reward, actors, others; then by id.
  std::vector<const ProcessView*> Processes() const;
  bool Alive(const ProcessView& p, double now_s) const {
    return now_s - p.last_seen_s <= lost_after_s_;
  }
  size_t AliveCount(double now_s) const;
  // Weights versions an actor is behind the newest version any learner reports (0 if none),
  // negative when it is ahead of every learner (weights no learner of the run published).
  int64_t Staleness(const ProcessView& p) const;

  nlohmann::json ToJson(const std::string& run, double now_s) const;
  // A terminal table `width` columns wide (no ANSI colours when `color` is false).
  std::string RenderTable(const std::string& run, double now_s, int width, bool color) const;

 private:
  double lost_after_s_;
  std::map<std::tuple<int, std::string, uint32_t>, ProcessView> processes_;
};

}  // namespace flam::monitor
