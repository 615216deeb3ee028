// flam-env: runs episodes of a task with a fixed policy and prints one JSON line per episode.
//
//   flam-env --task h1-walk-v0 --episodes 10 --policy random --seed 1
//   flam-env --task h1hand-push-v0 --episodes 2
//   flam-env --task h1hand-push-v0 --assets <humanoid-bench>/humanoid_bench/assets --episodes 2
//   flam-env --list [--assets DIR]
//   flam-env --task h1-stand-v0 --support --policy scripted --episodes 4 --write-segments
//   stable.csv flam-env --task h1-stand-v0 --policy zero --episodes 4 --write-segments falls.csv
//
// --support holds the base with a mocap support welded to the pelvis; --policy scripted then drives
// small arm swings, knee bends, weight shifts and waist turns (actors/sim/scripted_motion.h), the
// stable reference rollouts of the stabilizing reward. --write-segments writes every state of every
// episode as a segment file (common/segment_file.h) that `flam-reward --score FILE` labels as the
// reward service labels an actor's segments.
//
// Episode k resets with seed DeriveSeed(seed, {k}); the random policy draws U(-1, 1) actions from
// DeriveSeed(seed, {k, 1}). SIGINT/SIGTERM stop after the current step; the partial episode is
// reported with "interrupted": true and the process exits 0.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "actors/sim/registry.h"
#include "actors/sim/scripted_motion.h"
#include "common/log.h"
#include "common/seed.h"
#include "common/segment_file.h"
#include "common/shutdown.h"
#include "common/statistics.h"

namespace {

using flam::sim::EnvOptions;

int List(const EnvOptions& options) {
  std::printf("%-30s %8s %8s %6s  %s\n", "id", "obs_dim", "act_dim", "steps", "model");
  for (const auto& id : flam::sim::EnvIds()) {
    const auto env = flam::sim::MakeEnv(id, options);
    const auto& s = env->spec();
    std::printf("%-30s %8d %8d %6d  %s\n", id.c_str(), s.obs_dim, s.action_dim, s.max_episode_steps,
                s.model_source.c_str());
  }
  return 0;
}

int Run(const std::string& task, const EnvOptions& options, int episodes, const std::string& policy,
        uint64_t seed, const std::string& segments_path, int max_steps) {
  const auto env = flam::sim::MakeEnv(task, options);
  const auto& spec = env->spec();
  for (const auto& p : spec.patches) spdlog::info("asset patch: {}", p);
  if (policy == "scripted" && !env->has_support()) {
    throw std::invalid_argument("--policy scripted needs --support (the base held by a support)");
  }
  if (!segments_path.empty() && spec.robot == "dmc") {
    throw std::invalid_argument("--write-segments needs a robot task (" + spec.id +
                                " has no robot pose)");
  }
  std::vector<float> action(spec.action_dim, 0.0f);
  std::vector<double> term_sums(spec.reward_terms.size());
  std::vector<double> returns;
  flam::common::SegmentFile segments;
  std::array<float, flam::msg::kRobotPoseDim> pose{};
  std::array<double, 3> support_pos{};
  std::array<double, 4> support_quat{};
  for (int k = 0; k < episodes && !flam::common::ShutdownRequested(); ++k) {
    const uint64_t episode_seed = flam::common::DeriveSeed(seed, {static_cast<uint64_t>(k)});
    flam::sim::Rng policy_rng;
    policy_rng.Seed(flam::common::DeriveSeed(seed, {static_cast<uint64_t>(k), 1}));
    env->Reset(episode_seed);
    std::unique_ptr<flam::sim::ScriptedMotion> script;
    if (policy == "scripted") {
      script = std::make_unique<flam::sim::ScriptedMotion>(
          *env, flam::common::DeriveSeed(seed, {static_cast<uint64_t>(k), 1}));
    }
    if (!segments_path.empty()) {
      env->WriteRobotPose(pose);
      segments.Append(static_cast<uint64_t>(k), pose.data(), std::nan(""));
    }
    std::fill(term_sums.begin(), term_sums.end(), 0.0);
    double ret = 0;
    int length = 0;
    bool terminated = false;
    const auto start = std::chrono::steady_clock::now();
    while (!flam::common::ShutdownRequested()) {
      if (policy == "random") {
        for (auto& a : action) a = static_cast<float>(policy_rng.Uniform(-1, 1));
      } else if (script) {
        script->Act(length, action, support_pos, support_quat);
        env->MoveSupport(support_pos, support_quat);
      }
      const auto& r = env->Step(action);
      if (!segments_path.empty()) {
        env->WriteRobotPose(pose);
        segments.Append(static_cast<uint64_t>(k), pose.data(), r.reward);
      }
      ret += r.reward;
      ++length;
      for (size_t i = 0; i < term_sums.size(); ++i) term_sums[i] += r.reward_terms[i];
      if (r.terminated || r.truncated || (max_steps > 0 && length >= max_steps)) {
        terminated = r.terminated;
        break;
      }
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    nlohmann::json line = {{"task", spec.id},
                           {"episode", k},
                           {"seed", episode_seed},
                           {"policy", policy},
                           {"return", ret},
                           {"length", length},
                           {"terminated", terminated},
                           {"steps_per_s", seconds > 0 ? length / seconds : 0.0}};
    nlohmann::json terms = nlohmann::json::object();
    for (size_t i = 0; i < term_sums.size(); ++i) {
      terms[spec.reward_terms[i]] = length ? term_sums[i] / length : 0.0;
    }
    line["term_means"] = terms;
    returns.push_back(ret);
    if (flam::common::ShutdownRequested()) line["interrupted"] = true;
    std::cout << line.dump() << std::endl;
  }
  if (!returns.empty()) {
    // One last line over every episode: what a baseline comparison reads.
    const flam::common::MeanSd stats = flam::common::SampleMeanSd(returns);
    nlohmann::json summary = {{"summary", true},           {"task", spec.id},
                              {"policy", policy},          {"episodes", returns.size()},
                              {"mean_return", stats.mean}, {"std_return", stats.sd}};
    std::cout << summary.dump() << std::endl;
  }
  if (!segments_path.empty()) {
    flam::common::WriteSegmentFile(segments_path, segments);
    spdlog::info("wrote {} states of {} episode(s) to {}", segments.rows,
                 segments.Episodes().size(), segments_path);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Run episodes of a FLAM-DDS simulation task and print one JSON line per episode"};
  std::string task, assets, policy = "random", log_level = "info", segments_path;
  bool support = false;
  int max_steps = 0;
  int episodes = 1;
  uint64_t seed = 0;
  bool list = false;
  app.add_flag("--list", list, "list the task ids with their observation and action sizes");
  app.add_option("--task", task, "task id, e.g. h1-walk-v0 (see --list)");
  app.add_option("--assets", assets,
                 "Humanoid-Bench's humanoid_bench/assets directory: h1, h1hand and h1strong ids "
                 "then load Humanoid-Bench's own (mesh) models instead of the built-in ones");
  app.add_option("--episodes", episodes, "number of episodes")->check(CLI::Range(1, 1000000));
  app.add_option("--policy", policy,
                 "random: U(-1, 1) actions; zero: a = 0 (mid-range targets); scripted: small "
                 "arm swings, knee bends, weight shifts and waist turns (needs --support)")
      ->check(CLI::IsMember({"random", "zero", "scripted"}));
  app.add_option("--max-steps", max_steps, "end each episode after this many steps (0: the task's)")
      ->check(CLI::Range(0, 100000000));
  app.add_flag("--support", support,
               "hold the base with a support welded to the pelvis (h1/h1hand stand, walk, run)");
  app.add_option("--write-segments", segments_path,
                 "write every state of every episode to this segment file (CSV) for "
                 "flam-reward --score");
  app.add_option("--seed", seed, "run seed; episode seeds are derived from it");
  app.add_option("--log-level", log_level, "trace, debug, info, warn, error, off");
  CLI11_PARSE(app, argc, argv);
  try {
    flam::common::InitLogging("flam-env", log_level);
    flam::common::InstallShutdownHandlers();
    EnvOptions options;
    options.assets_dir = assets;
    options.support = support;
    if (list) return List(options);
    if (task.empty()) {
      std::cerr << "flam-env: give --task <id> or --list\n";
      return 2;
    }
    return Run(task, options, episodes, policy, seed, segments_path, max_steps);
  } catch (const std::exception& e) {
    std::cerr << "flam-env: " << e.what() << "\n";
    return 1;
  }
}
