#include "bench/system/system_bench.h"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "actors/actor/actor.h"
#include "actors/sim/registry.h"
#include "common/child_process.h"
#include "common/config.h"
#include "common/log.h"
#include "common/seed.h"
#include "common/statistics.h"
#include "idl/robot_pose.h"
#include "learner/service/learner_service.h"
#include "learner/tdmpc2/agent.h"
#include "learner/tdmpc2/policy.h"
#include "learner/tdmpc2/runtime.h"
#include "transport/transport.h"

namespace flam::bench {
namespace {

using common::Median;
using namespace std::chrono_literals;
using Json = nlohmann::json;
using Clock = std::chrono::steady_clock;
namespace fs = std::filesystem;

constexpr const char* kTask = "h1-stand-v0";
constexpr uint64_t kRunSeed = 11;
constexpr int kSeedSteps = 500;

// The tiny TD-MPC2 model (learner-section keys): acting with its prior costs about what the
// network part of a small actor costs, so the rate is the simulation's and the system's.
const std::vector<std::pair<std::string, std::string>>& TinyModel() {
  static const std::vector<std::pair<std::string, std::string>> keys = {
      {"model_size", "custom"}, {"enc_dim", "16"},    {"mlp_dim", "32"},     {"latent_dim", "16"},
      {"num_enc_layers", "2"},  {"num_q", "2"},       {"batch_size", "8"},   {"horizon", "3"},
      {"num_samples", "32"},    {"num_elites", "4"},  {"num_pi_trajs", "4"}, {"iterations", "2"},
      {"threads", "1"},         {"blas_threads", "1"}};
  return keys;
}

double CpuSecondsOf(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const size_t close = text.rfind(')');
  if (close == std::string::npos) return 0;
  std::istringstream fields(text.substr(close + 2));
  std::string f;
  double utime = 0, stime = 0;
  for (int i = 3; fields >> f; ++i) {  // field 3 is the state; utime is 14, stime 15
    if (i == 14) utime = std::stod(f);
    if (i == 15) {
      stime = std::stod(f);
      break;
    }
  }
  return (utime + stime) / static_cast<double>(sysconf(_SC_CLK_TCK));
}

// ---- raw worker
// -----------------------------------------------------------------------------------

// Steps `seconds` (after a short warm-up) and prints {"env_steps", "seconds", "cpu_s"}.
int RawWorker(uint32_t actor_id, double seconds) {
  learner::ConfigureRuntime(1, 1);
  auto env = sim::MakeEnv(kTask, {});
  const sim::EnvSpec& spec = env->spec();
  learner::TdMpc2Config cfg;
  for (const auto& [k, v] : TinyModel()) common::ApplyOverride(cfg, fmt::format("{}={}", k, v));
  // The system's learner's initial weights and actor `actor_id`'s episode seeds: with the learner's
  // lr 0 (RunYaml) both act with the same policy from the same starts.
  learner::Agent agent(cfg, {spec.obs_dim, spec.action_dim, spec.max_episode_steps},
                       learner::AgentSeed(kRunSeed));
  learner::ActingPolicy policy(agent.ExportPolicy(), common::DeriveSeed(kRunSeed, {actor_id}));
  std::vector<float> obs(spec.obs_dim), action(spec.action_dim);
  std::array<float, msg::kRobotPoseDim> pose{};
  uint64_t episode = 0;
  bool running = false;
  const auto step = [&] {
    if (!running) {
      const auto o = env->Reset(actor::EpisodeSeed(kRunSeed, actor_id, 0, episode++, false));
      std::copy(o.begin(), o.end(), obs.begin());
      running = true;
    }
    policy.ActWithPrior(obs, false, action);
    for (float& x : action) x = std::clamp(x, -1.0f, 1.0f);
    const sim::StepResult& r = env->Step(action);
    std::copy(r.obs.begin(), r.obs.end(), obs.begin());
    env->WriteRobotPose(pose);  // what an actor records for the reward service
    running = !(r.terminated || r.truncated);
  };
  for (int i = 0; i < 200; ++i) step();
  const double cpu0 = CpuSecondsOf(getpid());
  const auto start = Clock::now();
  int64_t steps = 0;
  while (std::chrono::duration<double>(Clock::now() - start).count() < seconds) {
    step();
    ++steps;
  }
  const double wall = std::chrono::duration<double>(Clock::now() - start).count();
  std::cout << Json{{"env_steps", steps},
                    {"seconds", wall},
                    {"cpu_s", CpuSecondsOf(getpid()) - cpu0}}
                   .dump()
            << std::endl;
  return 0;
}

// ---- processes
// ------------------------------------------------------------------------------------

using Child = common::ChildProcess;

// SIGTERM, then up to `timeout` for a clean exit (status 0); the destructor SIGKILLs a child that
// outlived it.
bool Stop(Child& c, std::chrono::seconds timeout) { return c.Terminate(timeout) == 0; }

using Settings = SystemBenchSettings;

std::string Self() { return fs::read_symlink("/proc/self/exe").string(); }
fs::path BinDir() { return fs::read_symlink("/proc/self/exe").parent_path(); }

Json MeasureRaw(int n, const Settings& s) {
  std::vector<std::unique_ptr<Child>> workers;
  workers.reserve(static_cast<size_t>(n));
  const fs::path dir = s.work_dir / fmt::format("raw-{}", n);
  fs::create_directories(dir);
  for (int i = 0; i < n; ++i) {
    workers.push_back(std::make_unique<Child>(
        std::vector<std::string>{Self(), "--raw-worker", "--actor-id", std::to_string(i),
                                 "--raw-seconds", fmt::format("{}", s.raw_seconds)},
        dir / fmt::format("worker-{}.log", i)));
  }
  double steps_per_s = 0, cpu = 0;
  for (int i = 0; i < n; ++i) {
    if (workers[i]->Wait(std::chrono::seconds(static_cast<int>(s.raw_seconds) + 120)) != 0) {
      throw std::runtime_error(fmt::format("raw worker {} failed; see {}", i, dir.string()));
    }
    std::ifstream in(dir / fmt::format("worker-{}.log", i));
    std::string line, last;
    while (std::getline(in, line)) {
      if (line.starts_with("{")) last = line;
    }
    const Json r = Json::parse(last);
    steps_per_s += r["env_steps"].get<double>() / r["seconds"].get<double>();
    cpu += r["cpu_s"].get<double>() / r["seconds"].get<double>();
  }
  return {{"env_steps_per_s", steps_per_s},
          {"cores_used", cpu},
          {"env_steps_per_cpu_s", cpu > 0 ? steps_per_s / cpu : 0.0}};
}

// The system run's config. Its learner updates as usual but with learning rate 0, so its weights
// stay the initial ones and the actors act as the raw workers do: a policy that learns changes the
// physics an env step costs (a robot that falls or stands has other contacts), which the ratio
// would count as the system's cost (docs/transport.md §6).
std::string RunYaml() {
  std::string yaml = fmt::format(
      "run:\n  task: {}\n  seed: {}\n"
      "actor:\n  max_steps_per_s: 0\n  acting: prior\n  status_period_ms: 250\n"
      "reward:\n  status_period_ms: 250\n"
      "learner:\n  steps: 0\n  seed_steps: {}\n  update_ratio: 0.02\n  max_update_lag: 0\n  lr: 0\n"
      "  publish_every: 5\n  status_period_ms: 250\n",
      kTask, kRunSeed, kSeedSteps);
  for (const auto& [k, v] : TinyModel()) yaml += fmt::format("  {}: {}\n", k, v);
  return yaml;
}

// The newest status of every (role, id), with the times of its arrival.
struct Statuses {
  std::map<std::pair<std::string, uint32_t>, msg::ProcessStatus> newest;

  double Metric(const std::string& role, uint32_t id, const std::string& name) const {
    auto it = newest.find({role, id});
    if (it == newest.end()) return -1;
    for (const auto& m : it->second.metrics()) {
      if (m.name().to_string() == name) return m.value();
    }
    return -1;
  }
  std::string State(const std::string& role, uint32_t id) const {
    auto it = newest.find({role, id});
    return it == newest.end() ? "" : it->second.state().to_string();
  }
};

Json MeasureSystem(int n, const Settings& s) {
  const std::string run = fmt::format("bench-system-{}-{}", getpid(), n);
  const fs::path dir = s.work_dir / fmt::format("system-{}", n);
  fs::create_directories(dir);
  const fs::path config = dir / "run.yaml";
  std::ofstream(config) << RunYaml();
  std::vector<std::string> common = {"--config", config.string(), "--run",
                                     run,        "--domain",      std::to_string(s.domain)};
  for (const auto& set : s.sets) common.insert(common.end(), {"--set", set});
  auto with = [&](const std::string& exe, std::vector<std::string> extra) {
    std::vector<std::string> argv = {(BinDir() / exe).string()};
    argv.insert(argv.end(), common.begin(), common.end());
    argv.insert(argv.end(), extra.begin(), extra.end());
    return argv;
  };

  transport::TransportConfig tc;
  tc.domain = s.domain;
  tc.run = run;
  auto participant = transport::Participant::Create(tc);
  transport::Reader<msg::ProcessStatus> reader(participant);
  Statuses st;
  std::vector<msg::ProcessStatus> batch;
  // Weights latency per actor: one sample per weights version the actor reported using.
  std::map<uint32_t, std::map<uint32_t, double>> latency;  // actor -> version -> ms
  bool measuring = false;
  const auto poll = [&](std::chrono::milliseconds timeout) {
    batch.clear();
    reader.Take(batch, timeout);
    for (auto& status : batch) {
      const std::string role = status.role().to_string();
      if (measuring && role == "actor" && status.weights_version() > 0) {
        for (const auto& m : status.metrics()) {
          if (m.name().to_string() == "weights_latency_ms") {
            latency[status.process_id()].emplace(status.weights_version(), m.value());
          }
        }
      }
      st.newest[{role, status.process_id()}] = std::move(status);
    }
  };

  Child learner(with("flam-learner", {"--run-dir", (dir / "learner").string()}),
                dir / "learner.log");
  Child reward(with("flam-reward", {}), dir / "reward.log");
  std::vector<std::unique_ptr<Child>> actors;
  actors.reserve(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    actors.push_back(std::make_unique<Child>(with("flam-actor", {"--actor-id", std::to_string(i)}),
                                             dir / fmt::format("actor-{}.log", i)));
  }
  // Warm-up: every actor acts with learned weights (state "running" after the seed burst).
  const auto warm_deadline = Clock::now() + std::chrono::duration<double>(s.warmup_timeout_s);
  const auto all_running = [&] {
    if (st.State("learner", 0) != "running" || st.State("reward", 0) != "running") return false;
    for (int i = 0; i < n; ++i) {
      if (st.State("actor", static_cast<uint32_t>(i)) != "running") return false;
    }
    return true;
  };
  while (!all_running()) {
    if (Clock::now() > warm_deadline) {
      throw std::runtime_error(
          fmt::format("{} actors: not every process was running after {} s; "
                      "see the logs in {}",
                      n, s.warmup_timeout_s, dir.string()));
    }
    poll(200ms);
  }
  // A settling period, then the window.
  const auto settle = Clock::now() + 3s;
  while (Clock::now() < settle) poll(100ms);
  const auto sum_actor_steps = [&] {
    double total = 0;
    for (int i = 0; i < n; ++i) total += st.Metric("actor", static_cast<uint32_t>(i), "env_steps");
    return total;
  };
  std::vector<pid_t> pids = {learner.pid(), reward.pid()};
  for (const auto& a : actors) pids.push_back(a->pid());
  std::vector<double> cpu0;
  cpu0.reserve(pids.size());
  for (pid_t p : pids) cpu0.push_back(CpuSecondsOf(p));
  const double steps0 = sum_actor_steps();
  const double ingested0 = st.Metric("learner", 0, "env_steps_ingested");
  const double blocked0 = [&] {
    double b = 0;
    for (int i = 0; i < n; ++i)
      b += st.Metric("actor", static_cast<uint32_t>(i), "publish_blocked");
    return b;
  }();
  measuring = true;
  const auto t0 = Clock::now();
  while (std::chrono::duration<double>(Clock::now() - t0).count() < s.seconds) poll(100ms);
  const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
  measuring = false;
  const double steps1 = sum_actor_steps();
  const double ingested1 = st.Metric("learner", 0, "env_steps_ingested");
  double blocked1 = 0;
  for (int i = 0; i < n; ++i)
    blocked1 += st.Metric("actor", static_cast<uint32_t>(i), "publish_blocked");
  std::vector<double> cores;
  for (size_t i = 0; i < pids.size(); ++i)
    cores.push_back((CpuSecondsOf(pids[i]) - cpu0[i]) / wall);

  Json per_actor = Json::array();
  double worst = 0;
  std::vector<double> all;
  for (int i = 0; i < n; ++i) {
    std::vector<double> v;
    for (const auto& [version, ms] : latency[static_cast<uint32_t>(i)]) v.push_back(ms);
    const double max = v.empty() ? -1 : *std::max_element(v.begin(), v.end());
    worst = std::max(worst, max);
    all.insert(all.end(), v.begin(), v.end());
    per_actor.push_back(
        {{"actor", i}, {"versions", v.size()}, {"median_ms", Median(v)}, {"max_ms", max}});
  }
  double actor_cores = 0;
  for (size_t i = 2; i < cores.size(); ++i) actor_cores += cores[i];

  for (auto& a : actors) Stop(*a, 30s);
  const bool reward_clean = Stop(reward, 30s);
  const bool learner_clean = Stop(learner, 60s);
  if (!reward_clean || !learner_clean) {
    spdlog::warn("{} actors: a process did not stop cleanly; see {}", n, dir.string());
  }
  const double steps_per_s = (steps1 - steps0) / wall;
  return {{"env_steps_per_s", steps_per_s},
          {"env_steps_per_cpu_s", actor_cores > 0 ? steps_per_s / actor_cores : 0.0},
          {"ingested_env_steps_per_s", (ingested1 - ingested0) / wall},
          {"publish_blocked", blocked1 - blocked0},
          {"window_s", wall},
          {"cores_used", {{"actors", actor_cores}, {"reward", cores[1]}, {"learner", cores[0]}}},
          {"weights_latency_ms",
           {{"median", Median(all)}, {"max", all.empty() ? -1 : worst}, {"per_actor", per_actor}}}};
}

}  // namespace

int RunRawWorker(uint32_t actor_id, double seconds) { return RawWorker(actor_id, seconds); }

nlohmann::json MeasureScaling(const SystemBenchSettings& s) {
  Json runs = Json::array();
  for (int n : s.actors) {
    // The raw rate just before and just after the system run: the host is shared, its load
    // drifts.
    const Json raw_before = MeasureRaw(n, s);
    Json sys = MeasureSystem(n, s);
    const Json raw_after = MeasureRaw(n, s);
    const auto mean = [&](const char* key) {
      return 0.5 * (raw_before[key].get<double>() + raw_after[key].get<double>());
    };
    const Json raw = {{"env_steps_per_s", mean("env_steps_per_s")},
                      {"env_steps_per_cpu_s", mean("env_steps_per_cpu_s")},
                      {"before", raw_before},
                      {"after", raw_after}};
    const double ratio =
        sys["env_steps_per_s"].get<double>() / raw["env_steps_per_s"].get<double>();
    const double ratio_cpu =
        sys["env_steps_per_cpu_s"].get<double>() / raw["env_steps_per_cpu_s"].get<double>();
    runs.push_back({{"actors", n},
                    {"raw", raw},
                    {"system", sys},
                    {"ratio", ratio},
                    {"ratio_per_cpu_s", ratio_cpu},
                    {"ratio_target_met", ratio >= kRatioTarget},
                    {"weights_latency_target_met",
                     sys["weights_latency_ms"]["max"].get<double>() >= 0 &&
                         sys["weights_latency_ms"]["max"].get<double>() < 1000}});
  }
  Json out = {{"benchmark", "system"},
              {"task", kTask},
              {"acting", "prior"},
              {"model", "tiny custom (enc 16, mlp 32, latent 16)"},
              {"cores", std::thread::hardware_concurrency()},
              {"seconds", s.seconds},
              {"raw_seconds", s.raw_seconds},
              {"sets", s.sets},
              {"targets", {{"ratio", kRatioTarget}, {"weights_latency_ms", 1000}}},
              {"runs", runs}};
  return out;
}

}  // namespace flam::bench
