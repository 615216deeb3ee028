#include "deploy/monitor/run_view.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "idl/status_names.h"

namespace flam::monitor {
namespace names = msg::status;
namespace {

int RoleOrder(const std::string& role) {
  if (role == names::kRoleLearner) return 0;
  if (role == names::kRoleReward) return 1;
  if (role == names::kRoleActor) return 2;
  return 3;
}

std::string Fixed(double v, int decimals) {
  if (!std::isfinite(v)) return "-";
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.*f", decimals, v);
  return buf;
}

std::string Pad(std::string s, size_t width, bool right = false) {
  if (s.size() > width) s = s.substr(0, width);
  const std::string fill(width - s.size(), ' ');
  return right ? fill + s : s + fill;
}

}  // namespace

double ProcessView::Metric(const std::string& name, double fallback) const {
  auto it = metrics.find(name);
  return it == metrics.end() ? fallback : it->second;
}

double ProcessView::Rejected() const {
  double total = 0;
  for (const auto& [name, value] : metrics) {
    if (name.rfind(names::kRejectedPrefix, 0) == 0) total += value;
  }
  return total;
}

bool RunView::IsMember(const std::string& role, uint32_t id) const {
  if (role == names::kRoleLearner) return id == membership_.learner_id;
  if (role == names::kRoleActor) return membership_.actors.Contains(id);
  if (role == names::kRoleReward) return id < kMaxRewardShards;
  return role == names::kRoleLauncher;
}

void RunView::Update(const msg::ProcessStatus& status, double now_s) {
  const std::string role = status.role().to_string();
  const Key key{RoleOrder(role), role, status.process_id()};
  ProcessView* slot = nullptr;
  if (IsMember(role, status.process_id())) {
    slot = &processes_[key];
  } else {
    // Bounded: the newest kUnknownPerHost per host, kUnknownHosts hosts (the least recently
    // heard-from one gives way), so that a flood of invented processes cannot grow the view.
    const std::string host = status.host().to_string();
    if (!unknown_.contains(host) && unknown_.size() >= kUnknownHosts) {
      auto oldest = unknown_.begin();
      double oldest_s = INFINITY;
      for (auto it = unknown_.begin(); it != unknown_.end(); ++it) {
        double newest = -INFINITY;
        for (const auto& [k, p] : it->second) newest = std::max(newest, p.last_seen_s);
        if (newest < oldest_s) oldest_s = newest, oldest = it;
      }
      unknown_dropped_ += oldest->second.size();
      unknown_.erase(oldest);
    }
    auto& rows = unknown_[host];
    if (!rows.contains(key) && rows.size() >= kUnknownPerHost) {
      auto oldest = std::min_element(rows.begin(), rows.end(), [](const auto& a, const auto& b) {
        return a.second.last_seen_s < b.second.last_seen_s;
      });
      rows.erase(oldest);
      ++unknown_dropped_;
    }
    slot = &rows[key];
    slot->member = false;
  }
  ProcessView& p = *slot;
  p.role = role;
  p.id = status.process_id();
  p.host = status.host().to_string();
  p.pid = status.pid();
  p.state = status.state().to_string();
  p.weights_version = status.weights_version();
  p.last_seen_s = now_s;
  p.send_time_s = static_cast<double>(status.header().send_time_ns()) * 1e-9;
  p.metrics.clear();
  for (const auto& m : status.metrics()) p.metrics[m.name().to_string()] = m.value();
  p.recent_returns = status.recent_returns();
}

std::vector<const ProcessView*> RunView::Processes() const {
  std::vector<const ProcessView*> out;
  for (const auto& [key, p] : processes_) out.push_back(&p);
  for (const auto& [host, rows] : unknown_) {
    for (const auto& [key, p] : rows) out.push_back(&p);
  }
  return out;
}

size_t RunView::AliveCount(double now_s) const {
  size_t n = 0;
  for (const auto& [key, p] : processes_) n += Alive(p, now_s) ? 1 : 0;
  return n;
}

size_t RunView::UnknownAliveCount(double now_s) const {
  size_t n = 0;
  for (const auto& [host, rows] : unknown_) {
    for (const auto& [key, p] : rows) n += Alive(p, now_s) ? 1 : 0;
  }
  return n;
}

int64_t RunView::Staleness(const ProcessView& p) const {
  int64_t newest = -1;
  for (const auto& [key, q] : processes_) {  // members only: an unknown learner is not the run's
    if (q.role == names::kRoleLearner) newest = std::max<int64_t>(newest, q.weights_version);
  }
  if (newest < 0) return 0;
  // Not clipped: an actor ahead of every learner (< 0) acts with weights no learner of this run
  // published, which the table marks.
  return newest - static_cast<int64_t>(p.weights_version);
}

nlohmann::json RunView::ToJson(const std::string& run, double now_s) const {
  nlohmann::json procs = nlohmann::json::array();
  double env_rate = 0, rejected = 0;
  for (const ProcessView* p : Processes()) {
    nlohmann::json j;
    j["role"] = p->role;
    j["id"] = p->id;
    j["host"] = p->host;
    j["pid"] = p->pid;
    j["state"] = p->state;
    j["member"] = p->member;
    j["alive"] = Alive(*p, now_s);
    j["age_s"] = now_s - p->last_seen_s;
    j["weights_version"] = p->weights_version;
    if (p->role == names::kRoleActor) {
      j["staleness"] = Staleness(*p);
      j["weights_stale"] = p->Metric("weights_stale") > 0;
    }
    j["metrics"] = p->metrics;
    j["recent_returns"] = p->recent_returns;
    j["rejected"] = p->Rejected();
    procs.push_back(std::move(j));
    if (!p->member) continue;  // totals are the run's own
    if (Alive(*p, now_s) && p->role == names::kRoleActor)
      env_rate += p->Metric(std::string(names::kEnvStepsPerS));
    rejected += p->Rejected();
  }
  return {{"run", run},
          {"processes", procs},
          {"alive", AliveCount(now_s)},
          {"unknown_alive", UnknownAliveCount(now_s)},
          {"unknown_dropped", unknown_dropped_},
          {"totals", {{"env_steps_per_s", env_rate}, {"rejected", rejected}}}};
}

std::string RunView::RenderTable(const std::string& run, double now_s, int width,
                                 bool color) const {
  const char* bold = color ? "\033[1m" : "";
  const char* dim = color ? "\033[2m" : "";
  const char* red = color ? "\033[31m" : "";
  const char* reset = color ? "\033[0m" : "";
  std::string out;
  out += std::string(bold) + "FLAM run '" + run + "'" + reset +
         "  processes alive: " + std::to_string(AliveCount(now_s)) + "/" +
         std::to_string(processes_.size()) + "\n";
  out += std::string(bold) + Pad("ROLE", 8) + Pad("ID", 4, true) + "  " + Pad("HOST", 14) +
         Pad("STATE", 9) + Pad("STEPS/s", 9, true) + Pad("SEG/s", 8, true) + Pad("UPD/s", 8, true) +
         Pad("WTS", 6, true) + Pad("STALE", 6, true) + Pad("QUEUE", 6, true) + Pad("REJ", 6, true) +
         "  RECENT RETURNS" + reset + "\n";
  for (const ProcessView* p : Processes()) {
    const bool alive = Alive(*p, now_s);
    std::string steps = "", seg = "", upd = "", stale = "", queue = "";
    if (p->role == names::kRoleActor) {
      steps = Fixed(p->Metric(std::string(names::kEnvStepsPerS)), 0);
      seg = Fixed(p->Metric(std::string(names::kSegmentsPerS)), 2);
      stale = std::to_string(Staleness(*p));
      // The actor's own verdict: behind the learner's newest for longer than it allows.
      if (p->Metric("weights_stale") > 0) stale += "!";
    } else if (p->role == names::kRoleReward) {
      seg = Fixed(p->Metric(std::string(names::kSegmentsPerS)), 2);
      queue = Fixed(p->Metric(std::string(names::kQueueDepth)), 0);
    } else if (p->role == names::kRoleLearner) {
      upd = Fixed(p->Metric(std::string(names::kUpdatesPerS)), 2);
      steps = Fixed(p->Metric(std::string(names::kEnvStepsPerS)), 0);  // ingest rate
    }
    std::string returns;
    const size_t n = p->recent_returns.size();
    for (size_t i = n > 5 ? n - 5 : 0; i < n; ++i) returns += Fixed(p->recent_returns[i], 1) + " ";
    const double rej = p->Rejected();
    // "?": a process the run did not start (Membership), e.g. a stray or forged status.
    std::string line =
        Pad(p->member ? p->role : "?" + p->role, 8) + Pad(std::to_string(p->id), 4, true) + "  " +
        Pad(p->host, 14) + Pad(alive ? p->state : "LOST", 9) + Pad(steps, 9, true) +
        Pad(seg, 8, true) + Pad(upd, 8, true) + Pad(std::to_string(p->weights_version), 6, true) +
        Pad(stale, 6, true) + Pad(queue, 6, true) + Pad(Fixed(rej, 0), 6, true) + "  " + returns;
    if (static_cast<int>(line.size()) > width) line.resize(static_cast<size_t>(std::max(width, 0)));
    // A few versions ahead is the learner's status lagging its weights (status every second);
    // far ahead is weights no learner of this run published.
    constexpr int64_t kAheadOfStatusLag = 100;
    const bool stale_weights = p->role == names::kRoleActor && (p->Metric("weights_stale") > 0 ||
                                                                Staleness(*p) < -kAheadOfStatusLag);
    const char* tint = !alive ? dim : (!p->member || rej > 0 || stale_weights ? red : "");
    out += std::string(tint) + line + reset + "\n";
  }
  if (!unknown_.empty() || unknown_dropped_ > 0) {
    size_t shown = 0;
    for (const auto& [host, rows] : unknown_) shown += rows.size();
    out += std::string(red) + "?: " + std::to_string(shown) +
           " process(es) the run did not start (not run.learner_id or run.actor_ids)" +
           (unknown_dropped_ > 0 ? ", " + std::to_string(unknown_dropped_) + " more not shown"
                                 : std::string()) +
           reset + "\n";
  }
  for (const ProcessView* p : Processes()) {
    const double over = p->Metric(std::string(names::kSegmentsOverShare));
    if (!p->member || p->role != names::kRoleLearner || over <= 0) continue;
    out += std::string(red) + "learner " + std::to_string(p->id) + ": " + Fixed(over, 0) +
           " segment(s) of actors beyond their fair share not trained on "
           "(learner.fair_share_factor)" +
           reset + "\n";
  }
  if (processes_.empty() && unknown_.empty()) {
    out += "(no process has reported yet: check --run, --domain and --dds)\n";
  }
  return out;
}

}  // namespace flam::monitor
