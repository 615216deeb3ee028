// flam-train-local: single-process TD-MPC2 training (no DDS) on a task of the simulation library.
//   flam-train-local --task h1-walk-v0 [--lambda L] [--assets DIR] [--config FILE]
//                    [--set learner.steps=100000] [--device cpu|cuda] [--threads N]
//                    [--work-dir DIR] [--resume] [--list]
// The config is a run file's dialect (learner/apps/train_local_config.h): run.{task,seed,...},
// learner.{the reference's config.yaml names, lambda, ...} and reward.{prior, Eq. 3-5}; the
// other sections of a run file are ignored. --print-config lists every key with its help.
#include <iostream>

#include "actors/sim/registry.h"
#include "common/cli.h"
#include "common/config.h"
#include "common/log.h"
#include "common/metrics.h"
#include "learner/apps/episode_labeler.h"
#include "learner/apps/eval_video.h"
#include "learner/apps/sim_env_adapter.h"
#include "learner/apps/train_local_config.h"
#include "learner/tdmpc2/runtime.h"
#include "learner/train/trainer.h"

int main(int argc, char** argv) {
  using namespace flam;
  CLI::App app{"Train TD-MPC2 on one simulation task in this process (no DDS)"};
  common::ProcessFlags flags;
  common::AddProcessFlags(app, flags, /*with_transport=*/false);
  std::string task, assets, device, work_dir;
  int threads = -1;
  bool resume = false, list = false;
  app.add_option("--task", task, "task id, e.g. h1-walk-v0 (see --list)");
  app.add_option("--assets", assets, "Humanoid-Bench assets directory (needed for h1hand-*)");
  app.add_option("--device", device, "torch device")->check(CLI::IsMember({"cpu", "cuda"}));
  app.add_option("--threads", threads, "torch threads (0: all cores)")->check(CLI::Range(0, 1024));
  app.add_option("--work-dir", work_dir, "output directory (default runs/<task>/seed<seed>)");
  std::string lambda;
  app.add_option("--lambda", lambda,
                 "Eq. 7 lambda (= --set learner.lambda=L): -1 the task's (default), 0 plain "
                 "TD-MPC2");
  app.add_flag("--resume", resume, "continue from the checkpoint in the work directory");
  app.add_flag("--list", list, "list the task ids and exit");
  return common::RunProcess("flam-train-local", argc, argv, app, flags, [&]() -> int {
    if (list) {
      for (const std::string& id : sim::EnvIds()) std::cout << id << "\n";
      return 0;
    }
    std::vector<std::string> overrides = flags.AllOverrides();
    if (!task.empty()) overrides.push_back("run.task=" + task);
    if (!device.empty()) overrides.push_back("learner.device=" + device);
    if (threads >= 0) overrides.push_back("learner.threads=" + std::to_string(threads));
    if (!work_dir.empty()) overrides.push_back("learner.work_dir=" + work_dir);
    if (!lambda.empty()) overrides.push_back("learner.lambda=" + lambda);
    learner::TrainLocalFile full;
    common::LoadConfig(full, flags.config_path, overrides);
    if (flags.print_config) {
      std::cout << common::DumpConfig(full, /*with_help=*/true);
      return 0;
    }
    const learner::TrainLocalConfig& cfg = full.train;
    learner::CheckDevice(cfg.agent.device);
    const learner::RuntimeInfo rt =
        learner::ConfigureRuntime(cfg.agent.threads, cfg.agent.blas_threads);
    sim::EnvOptions options;
    options.assets_dir = assets;
    learner::SimEnvAdapter env(sim::MakeEnv(cfg.run.task, options));
    learner::Trainer trainer(cfg, env);
    std::unique_ptr<learner::EvalVideo> video;
    if (full.video.video_every > 0) {
      video = std::make_unique<learner::EvalVideo>(env.env(), trainer.work_dir(), full.video);
      trainer.set_eval_observer(video.get());
    }
    std::unique_ptr<learner::FlamEpisodeLabeler> labeler;
    learner::FlamRewardSettings flam = full.flam;
    flam.lambda = learner::EffectiveLambda(flam.lambda, cfg.run.task);
    if (flam.lambda == 0 && flam.stab_metrics && env.pose_dim() <= 0) {
      // Measuring R_S needs a robot; plain TD-MPC2 on another task (the cart-pole anchor) runs on.
      spdlog::info("{} has no robot pose: R_S is not measured", cfg.run.task);
    } else if (flam.lambda != 0 || flam.stab_metrics) {
      labeler = std::make_unique<learner::FlamEpisodeLabeler>(flam, cfg.run.task,
                                                              cfg.run.segment_steps, cfg.run.seed);
      trainer.set_labeler(labeler.get());
      const auto& p = labeler->params();
      spdlog::info("FLAM: R = R_T + {} * {} / {} * R_S, segments of {} steps, prior {}", p.lambda,
                   p.q, p.max_episode_length, cfg.run.segment_steps, labeler->prior_version());
      if (p.lambda == 0) spdlog::info("plain TD-MPC2 (lambda 0): R_S is logged, not trained on");
    } else {
      spdlog::info("plain TD-MPC2 (lambda 0): trained on the task reward");
    }
    spdlog::info("task {} (obs {}, action {}, {} steps per episode), {} parameters, {}; {}",
                 env.name(), env.obs_dim(), env.action_dim(), env.max_episode_steps(),
                 trainer.agent().num_parameters(), rt.Describe(), trainer.work_dir().string());
    common::MetricsRegistry metrics;
    std::unique_ptr<common::MetricsServer> server;
    if (flags.metrics_port >= 0) {
      server =
          std::make_unique<common::MetricsServer>(metrics, flags.metrics_port, flags.metrics_bind);
      spdlog::info("metrics on http://{}:{}/metrics", flags.metrics_bind, server->port());
      trainer.set_metrics(&metrics);
    }
    if (resume) trainer.Resume();
    const learner::TrainResult r = trainer.Run();
    spdlog::info("{} after {} env steps, {} episodes, {} updates",
                 r.interrupted ? "stopped" : "done", r.env_steps, r.episodes, r.updates);
    return 0;
  });
}
