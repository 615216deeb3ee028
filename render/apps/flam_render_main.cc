// flam-render: renders an episode of a task off screen (no display needed) to an H.264 MP4 and a
// contact-sheet PNG, with each frame captioned by its step, task reward, return, R_S and similar
// joints (docs/render.md).
//
//   flam-render --task h1-walk-v0 --policy random --out walk.mp4
//   flam-render --task h1-walk-v0 --policy RUN/learner/checkpoints/checkpoint-000004 --out a.mp4
//   flam-render --task h1-stand-v0 --segments falls.csv --episode 1 --out falls.mp4
//
// The policy is `random` (U(-1, 1) actions), `zero` (a = 0) or a learner checkpoint (its directory
// or agent.pt) acting with MPPI or its prior. --segments replays a recorded segment file
// (flam-env --write-segments) instead. R_S comes from the run file's reward section (--config,
// --set reward.*, --prior), labelled exactly as the reward service labels the episode's segments;
// --no-reward leaves it out (the cart-pole has no robot pose and gets none).
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <memory>
#include <optional>

#include "actors/sim/registry.h"
#include "actors/sim/rng.h"
#include "common/cli.h"
#include "common/config.h"
#include "common/run_config.h"
#include "common/seed.h"
#include "common/segment_file.h"
#include "learner/tdmpc2/agent.h"
#include "learner/tdmpc2/policy.h"
#include "render/episode/episode_video.h"
#include "render/gl_context.h"
#include "reward_service/reward/segment_labeler.h"
#include "reward_service/service/reward_config.h"

namespace {

// The sections of the run file flam-render reads: the run (seed, l_s) and the reward.
using RenderConfig = flam::reward_service::OfflineRewardConfig;

flam::render::RewardTrace LabelStates(const RenderConfig& config,
                                      const flam::render::EpisodeStates& states) {
  flam::reward_service::SetTorchThreads(1);
  auto prior = flam::reward_service::MotionPrior::Load(config.reward.prior);
  flam::reward_service::SegmentLabeler labeler(*prior, config.reward.equations);
  flam::reward_service::EpisodeLabels labels;
  const flam::reward_service::TaskRewardParams params;  // R_S only
  flam::reward_service::LabelEpisode(labeler, states.pose, {}, states.task_reward, params,
                                     config.run.seed, 0, 0, config.run.segment_steps, labels);
  flam::render::RewardTrace trace;
  trace.r_s = labels.stab_reward;
  trace.similar_joints = labels.similar_joints;
  trace.joints = flam::reward_service::ComparedJoints(config.reward.equations);
  return trace;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"FLAM-DDS: render an episode off screen to MP4 and a PNG contact sheet"};
  flam::common::ProcessFlags flags;
  flam::common::AddProcessFlags(app, flags, /*with_transport=*/false);
  std::string task, policy = "random", acting = "mppi", segments, assets, prior_file;
  std::filesystem::path out, sheet;
  int steps = 0, width = 640, height = 480, episode = 0, sheet_frames = 12;
  uint64_t seed = 1;
  bool no_reward = false;
  flam::render::CameraSettings camera;
  app.add_option("--task", task, "task id (flam-env --list)")->required();
  app.add_option("--policy", policy,
                 "random, zero, or a learner checkpoint (checkpoint-NNNNNN directory or agent.pt)");
  app.add_option("--acting", acting, "with a checkpoint: mppi (planning) or prior")
      ->check(CLI::IsMember({"mppi", "prior"}));
  app.add_option("--segments", segments,
                 "replay this recorded segment file (flam-env --write-segments) instead of acting");
  app.add_option("--episode", episode, "with --segments: which episode of the file (from 0)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--steps", steps, "env steps at most (0: the task's episode length)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--seed", seed, "episode seed (the reset and the random policy)");
  app.add_option("--width", width, "frame width in pixels (even)")->check(CLI::Range(16, 8192));
  app.add_option("--height", height, "frame height in pixels (even)")->check(CLI::Range(16, 8192));
  app.add_option("--out", out, "the MP4 to write")->required();
  app.add_option("--sheet", sheet, "the contact-sheet PNG (default: --out with .png)");
  app.add_option("--sheet-frames", sheet_frames, "frames on the contact sheet")
      ->check(CLI::Range(1, 200));
  app.add_option("--assets", assets, "Humanoid-Bench assets directory (default: built-in models)");
  app.add_option("--prior", prior_file, "motion prior for R_S (= --set reward.prior.model_file)");
  app.add_flag("--no-reward", no_reward, "do not compute R_S (faster; no prior needed)");
  app.add_option("--camera-distance", camera.distance, "camera distance from the pelvis (m)");
  app.add_option("--camera-azimuth", camera.azimuth, "camera azimuth (deg)");
  app.add_option("--camera-elevation", camera.elevation, "camera elevation (deg)");
  return flam::common::RunProcess("flam-render", argc, argv, app, flags, [&]() -> int {
    auto overrides = flags.AllOverrides();
    if (!prior_file.empty()) overrides.push_back("reward.prior.model_file=" + prior_file);
    RenderConfig config;
    flam::common::LoadConfig(config, flags.config_path, overrides);
    if (flags.print_config) {
      std::cout << flam::common::DumpConfig(config, true);
      return 0;
    }
    if (width % 2 != 0 || height % 2 != 0) {
      throw std::invalid_argument("--width and --height must be even (H.264's 4:2:0 sampling)");
    }
    flam::sim::EnvOptions options;
    options.assets_dir = assets;
    auto env = flam::sim::MakeEnv(task, options);
    const flam::sim::EnvSpec& spec = env->spec();

    const std::filesystem::path sheet_path =
        sheet.empty() ? std::filesystem::path(out).replace_extension(".png") : sheet;
    for (const auto& file : {out, sheet_path}) {
      if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path());
    }
    // The context first: a missing EGL is reported before any time is spent simulating.
    flam::render::GlContext gl;
    spdlog::info("rendering with {}", gl.description());

    flam::render::EpisodeStates states;
    std::string source;
    if (!segments.empty()) {
      const flam::common::SegmentFile file = flam::common::ReadSegmentFile(segments);
      const auto episodes = file.Episodes();
      if (static_cast<size_t>(episode) >= episodes.size()) {
        throw std::invalid_argument(segments + " has " + std::to_string(episodes.size()) +
                                    " episode(s); --episode " + std::to_string(episode) +
                                    " is not one of them");
      }
      auto [first, last] = episodes[episode];
      if (steps > 0) last = std::min(last, first + static_cast<size_t>(steps) + 1);
      states = flam::render::StatesFromPoses(
          *env, seed,
          std::span<const float>(&file.pose[first * flam::msg::kRobotPoseDim],
                                 (last - first) * flam::msg::kRobotPoseDim),
          std::span<const double>(&file.task_reward[first], last - first));
      source = "recorded (" + std::filesystem::path(segments).filename().string() + ")";
    } else if (policy == "random" || policy == "zero") {
      flam::sim::Rng rng;
      rng.Seed(flam::common::DeriveSeed(seed, {1}));
      const bool random = policy == "random";
      states = flam::render::PlayEpisode(
          *env, seed, steps, [&](std::span<const float>, bool, std::span<float> action) {
            for (float& a : action) a = random ? static_cast<float>(rng.Uniform(-1, 1)) : 0.0f;
          });
      source = policy;
    } else {
      flam::learner::ActingPolicy actor(flam::learner::PolicyFromCheckpoint(policy), seed);
      if (actor.obs_dim() != spec.obs_dim || actor.action_dim() != spec.action_dim) {
        throw std::invalid_argument(policy + " acts on obs_dim " + std::to_string(actor.obs_dim()) +
                                    ", action_dim " + std::to_string(actor.action_dim()) + "; " +
                                    task + " has " + std::to_string(spec.obs_dim) + " and " +
                                    std::to_string(spec.action_dim));
      }
      states = flam::render::PlayEpisode(
          *env, seed, steps, [&](std::span<const float> obs, bool t0, std::span<float> action) {
            if (acting == "mppi") {
              actor.Plan(obs, t0, /*eval_mode=*/true, action);
            } else {
              actor.ActWithPrior(obs, /*eval_mode=*/true, action);
            }
          });
      source = std::filesystem::path(policy).filename().string() + " (" + acting + ")";
    }
    spdlog::info("{}: {} steps{} ({})", task, states.steps(),
                 states.terminated ? ", terminated" : "", source);

    std::optional<flam::render::RewardTrace> reward;
    if (!no_reward && spec.has_robot_pose() && states.steps() > 0) {
      reward = LabelStates(config, states);
    }
    flam::render::EpisodeVideoJob job;
    job.render = flam::render::EpisodeRenderSettings(spec, width, height);
    job.render.camera.distance = camera.distance;
    job.render.camera.azimuth = camera.azimuth;
    job.render.camera.elevation = camera.elevation;
    job.video = flam::render::EpisodeVideoSettings(spec);
    job.mp4 = out;
    job.sheet = sheet_path;
    job.sheet_frames = sheet_frames;
    job.header = {{"task", task}, {"policy", source}};
    const auto result =
        flam::render::RenderEpisodeVideo(env->model(), states, reward ? &*reward : nullptr, job);
    spdlog::info("wrote {} ({} frames {}x{}, {:.1f} frames/s rendered, {:.1f} encoded) and {}",
                 out.string(), result.frames, width, height,
                 result.frames / std::max(result.render_s, 1e-9),
                 result.frames / std::max(result.encode_s, 1e-9), job.sheet.string());
    return 0;
  });
}
