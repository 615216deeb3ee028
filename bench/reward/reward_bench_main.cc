// flam-bench-reward: the stabilizing reward's speed (segments per second on one core, beside a
// RoHM-PoseNet-sized forward pass) and its quality on the robot (bench/reward/reward_quality.h)
// for both distances, as one JSON object.
//   flam-bench-reward [--prior FILE] [--sample-steps K] [--start-step T] [--seconds S] [--threads
//   1]
//                     [--quality] [--speed] [--mocap-dir DIR] [--distance
//                     world_pose|joint_angles|both]
#include <CLI/CLI.hpp>
#include <iostream>

#include "bench/reward/reward_quality.h"
#include "bench/reward/reward_speed.h"
#include "common/log.h"
#include "reward_service/service/reward_config.h"

int main(int argc, char** argv) {
  CLI::App app{"Stabilizing reward: labelling speed on one core and quality on the H1"};
  std::string prior_file, distance = "both";
  double seconds = 5;
  int threads = 1, sample_steps = flam::reward_service::kServiceSampleSteps, start_step = 0;
  bool quality = false, speed = false, official_quirks = false;
  flam::bench::QualityOptions options;
  app.add_option("--prior", prior_file, "model file (default: the project's)");
  app.add_option("--sample-steps", sample_steps, "DDIM steps (default: the service's)")
      ->check(CLI::Range(1, 1000));
  app.add_option("--start-step", start_step,
                 "SDEdit: sample from the condition noised to this step")
      ->check(CLI::Range(0, 100000));
  app.add_option("--seconds", seconds, "speed: measuring time per batch size");
  app.add_option("--threads", threads, "torch threads")->check(CLI::Range(1, 256));
  app.add_flag("--speed", speed, "measure segments per second (default: both parts)");
  app.add_flag("--quality", quality, "measure the reward on H1 rollouts (default: both parts)");
  app.add_option("--distance", distance, "reward.distance to measure")
      ->check(CLI::IsMember({"world_pose", "joint_angles", "both"}));
  app.add_flag("--official-quirks", official_quirks, "joint_angles with the official code's bugs");
  app.add_option("--mocap-dir", options.mocap_dir, "also score the held-out human clips from here");
  app.add_option("--postures", options.postures, "random upright postures")
      ->check(CLI::Range(1, 100000));
  app.add_option("--supported-episodes", options.supported_episodes, "supported rollouts")
      ->check(CLI::Range(1, 100000));
  app.add_option("--falls", options.falls_per_policy, "unsupported rollouts per policy")
      ->check(CLI::Range(1, 100000));
  app.add_option("--seed", options.seed, "seed of the rollouts and postures");
  CLI11_PARSE(app, argc, argv);
  if (!quality && !speed) quality = speed = true;
  try {
    flam::common::InitLogging("flam-bench-reward", "warn");
    flam::reward_service::SetTorchThreads(threads);
    flam::reward_service::PriorOptions prior_options;
    prior_options.model_file = prior_file;
    prior_options.sample_steps = sample_steps;
    prior_options.start_step = start_step;
    auto prior = flam::reward_service::MotionPrior::Load(prior_options);
    nlohmann::json j = {{"prior", prior->version()},
                        {"parameters", prior->parameter_count()},
                        {"ddim_steps", prior->sample_steps()},
                        {"start_step", prior->start_step()},
                        {"torch_threads", threads}};
    std::vector<std::string> distances = {distance};
    if (distance == "both") distances = {"world_pose", "joint_angles"};
    for (const auto& d : distances) {
      flam::reward_service::RewardConfig config;
      config.distance = d;
      config.official_quirks = official_quirks && d == "joint_angles";
      if (speed) j["speed"][d] = flam::bench::MeasureRewardSpeed(*prior, config, seconds);
      if (quality) {
        j["quality"][d] = flam::bench::MeasureRewardQuality(*prior, config, options);
        const std::string failed = flam::bench::CheckRewardQuality(j["quality"][d]);
        j["quality"][d]["meets_thresholds"] = failed.empty();
        if (!failed.empty()) j["quality"][d]["failed"] = failed;
      }
    }
    std::cout << j.dump(2) << std::endl;
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "flam-bench-reward: " << e.what() << "\n";
    return 1;
  }
}
