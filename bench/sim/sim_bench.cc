#include "bench/sim/sim_bench.h"

#include <sched.h>
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <map>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "actors/sim/registry.h"
#include "common/seed.h"
#include "common/statistics.h"
#include "tasks/catalogue.h"

namespace flam::bench {
namespace {

using common::Median;
using sim::Env;

// Time consumed by this thread, so that other processes on a shared machine do not count. Both
// loops read it around every env step, so its own cost (~0.5 us) is in both.
double ThreadSeconds() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

double WallSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// CPU and wall seconds spent inside the timed sections.
struct Spent {
  double cpu = 0, wall = 0;
  void Add(double cpu0, double wall0) {
    cpu += ThreadSeconds() - cpu0;
    wall += WallSeconds() - wall0;
  }
};

// Fastest repetition of each loop, in CPU seconds of this thread (wall seconds alongside), and the
// median over repetitions of the paired env/raw ratio.
struct Timing {
  Spent env{1e300, 1e300};  // inside Env::Step only
  Spent raw{1e300, 1e300};  // inside the bare mj_step loop
  std::vector<double> ratios;
  int steps = 0;
  int episodes = 0;
  double contacts = 0;  // mean d.ncon after an env step, last repetition
};

// Replays one episode on `d` with only mj_step: same start state, same controls.
void ReplayRaw(const mjModel& m, mjData& d, int frame_skip, const std::vector<double>& qpos,
               const std::vector<double>& qvel, const std::vector<double>& ctrl, Spent& spent) {
  mj_resetDataKeyframe(&m, &d, 0);
  std::copy(qpos.begin(), qpos.end(), d.qpos);
  std::copy(qvel.begin(), qvel.end(), d.qvel);
  mj_forward(&m, &d);
  for (size_t k = 0; k < ctrl.size(); k += m.nu) {
    const double cpu0 = ThreadSeconds(), wall0 = WallSeconds();
    std::copy(ctrl.begin() + k, ctrl.begin() + k + m.nu, d.ctrl);
    for (int i = 0; i < frame_skip; ++i) mj_step(&m, &d);
    spent.Add(cpu0, wall0);
  }
}

// One repetition: `steps` env steps with uniform random actions, resetting at episode ends, each
// episode followed at once by its bare-mj_step replay (so both see the same machine load). Timed
// inside Env::Step and inside the replay's step loop only.
void MeasureOnce(Env& env, int steps, uint64_t seed, Timing& t) {
  const mjModel& m = env.model();
  const int nu = env.spec().action_dim;
  sim::DataPtr raw_data = sim::MakeData(m);
  sim::Rng policy;
  policy.Seed(common::DeriveSeed(seed, {1}));
  std::vector<float> action(nu);
  std::vector<double> ctrl, qpos, qvel;
  ctrl.reserve(static_cast<size_t>(env.spec().max_episode_steps) * nu);
  Spent e, r;
  int done = 0, episodes = 0;
  long contacts = 0;
  for (uint64_t episode = 0; done < steps; ++episode, ++episodes) {
    env.Reset(common::DeriveSeed(seed, {episode, 0}));
    qpos.assign(env.qpos().begin(), env.qpos().end());
    qvel.assign(env.qvel().begin(), env.qvel().end());
    ctrl.clear();
    for (;;) {
      for (auto& a : action) a = static_cast<float>(policy.Uniform(-1, 1));
      const double cpu0 = ThreadSeconds(), wall0 = WallSeconds();
      const auto& res = env.Step(action);
      e.Add(cpu0, wall0);
      ctrl.insert(ctrl.end(), env.data().ctrl, env.data().ctrl + nu);
      contacts += env.data().ncon;
      if (++done == steps || res.terminated || res.truncated) break;
    }
    ReplayRaw(m, *raw_data, env.spec().frame_skip, qpos, qvel, ctrl, r);
  }
  if (e.cpu < t.env.cpu) t.env = e;
  if (r.cpu < t.raw.cpu) t.raw = r;
  t.ratios.push_back(e.cpu / r.cpu);
  t.steps = steps;
  t.episodes = episodes;
  t.contacts = static_cast<double>(contacts) / steps;
}

nlohmann::json ToJson(const Timing& t) {
  return {{"env_steps_per_s", t.steps / t.env.cpu},
          {"raw_steps_per_s", t.steps / t.raw.cpu},
          {"env_steps_per_wall_s", t.steps / t.env.wall},
          {"task_overhead", Median(t.ratios) - 1},
          {"episodes", t.episodes},
          {"mean_episode_length", static_cast<double>(t.steps) / t.episodes},
          {"mean_contacts", t.contacts}};
}

double GeoMean(const std::vector<double>& v) {
  double log_sum = 0;
  for (double x : v) log_sum += std::log(x);
  return std::exp(log_sum / v.size());
}

// One benchmarked id: the robot's built-in model on a task.
struct Case {
  std::string robot;  // "h1" or "h1hand" (the hand robots: h1hand, and h1strong for highbar)
  std::string task;
  std::string id;
};

std::vector<Case> Cases(const std::vector<std::string>& robots,
                        const std::vector<std::string>& only_tasks) {
  auto wanted = [&](std::string_view task) {
    return only_tasks.empty() ||
           std::find(only_tasks.begin(), only_tasks.end(), task) != only_tasks.end();
  };
  std::vector<Case> out;
  for (const tasks::TaskEntry& e : tasks::AllTasks()) {
    if (e.def->kind == tasks::Kind::kControl) continue;
    // highbar_hard's h1strong is the hand robot with stronger arms: measured with h1hand.
    const std::string robot = e.robot == "h1strong" ? "h1hand" : e.robot;
    if (std::find(robots.begin(), robots.end(), robot) != robots.end() && wanted(e.def->name)) {
      out.push_back({robot, std::string(e.def->name), e.id});
    }
  }
  return out;
}

}  // namespace

nlohmann::json MeasureSimulation(const SimBenchOptions& o) {
  if (o.cpu >= 0) {
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET(o.cpu, &set);
    if (sched_setaffinity(0, sizeof(set), &set) != 0) {
      throw std::runtime_error("cannot pin to CPU " + std::to_string(o.cpu));
    }
  }
  const auto cases = Cases(o.robots, o.tasks);
  if (cases.empty()) throw std::runtime_error("no task of the given robots matches --tasks");
  nlohmann::json out = {{"benchmark", "flam-bench-sim"},
                        {"steps", o.steps},
                        {"hand_steps", o.hand_steps},
                        {"repeats", o.repeats},
                        {"cpu", o.cpu},
                        {"policy", "uniform random actions, reset at episode end"}};
  std::map<std::string, std::vector<double>> overheads, speedups;  // by robot
  for (const auto& c : cases) {
    nlohmann::json row = {{"robot", c.robot}, {"task", c.task}, {"id", c.id}};
    const auto builtin = sim::MakeEnv(c.id);
    const auto ref = o.assets.empty() ? nullptr : sim::MakeEnv(c.id, {.assets_dir = o.assets});
    const int n = c.robot == "h1" ? o.steps : o.hand_steps;
    Timing b, r;
    for (int k = 0; k < o.repeats; ++k) {  // interleaved, so both see the same machine
      MeasureOnce(*builtin, n, o.seed, b);
      if (ref) MeasureOnce(*ref, n, o.seed, r);
    }
    row["builtin"] = ToJson(b);
    overheads[c.robot].push_back(Median(b.ratios) - 1);
    if (ref) {
      row["reference"] = ToJson(r);
      row["builtin_vs_reference"] = r.env.cpu / b.env.cpu;
      speedups[c.robot].push_back(row["builtin_vs_reference"]);
    }
    std::cerr << c.id << ": " << row.dump() << "\n";
    out["tasks"].push_back(row);
  }
  for (const auto& [robot, ov] : overheads) {
    nlohmann::json summary = {{"median_task_overhead", Median(ov)},
                              {"max_task_overhead", *std::max_element(ov.begin(), ov.end())},
                              {"target_task_overhead", 0.05}};
    if (const auto it = speedups.find(robot); it != speedups.end()) {
      summary["geomean_builtin_vs_reference"] = GeoMean(it->second);
      summary["min_builtin_vs_reference"] = *std::min_element(it->second.begin(), it->second.end());
      summary["target_builtin_vs_reference"] = 1.5;
    }
    out["summary"][robot] = summary;
  }
  return out;
}

}  // namespace flam::bench
