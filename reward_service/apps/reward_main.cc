// flam-reward: the stabilizing-reward service (DDS), or offline scoring of one file.
//   flam-reward --run R [--shard i/M] [--workers N] [--config FILE] [--set reward.k=v]
//       label flam/segments -> flam/labelled (config: the `reward` section of the run file)
//   flam-reward --score clip.bvh|segment.csv [--out PREFIX] [--render]   per-frame R_S as CSV +
//       PNG; --render adds the reward view (PREFIX_view.mp4, PREFIX_view.png)
#include <iostream>

#include "common/cli.h"
#include "common/config.h"
#include "common/log.h"
#include "common/run_config.h"
#include "reward_service/reward/score_file.h"
#if FLAM_REWARD_WITH_VIEW
#include "reward_service/reward/reward_view.h"
#endif
#include "reward_service/reward/segment_labeler.h"
#include "reward_service/service/reward_config.h"
#if FLAM_REWARD_WITH_DDS
#include "reward_service/service/reward_service.h"
#endif

namespace {

#if !FLAM_REWARD_WITH_DDS
// Without the transport only --score exists; it reads the same `run` and `reward` sections.
using ScoreConfig = flam::reward_service::OfflineRewardConfig;
#endif

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"FLAM stabilizing reward: label trajectory segments, or score a file offline"};
  flam::common::ProcessFlags flags;
  flam::common::AddProcessFlags(app, flags, FLAM_REWARD_WITH_DDS);
  std::string score, out, prior_file, torchscript, shard;
  int workers = 0;
  app.add_option("--score", score, "score this .bvh/.amc clip or .csv segment file and exit");
  bool render = false;
  app.add_flag(
      "--render", render,
      "with --score: also write PREFIX_view.mp4 and PREFIX_view.png, the mapped pose beside "
      "the prior's reconstruction with every joint coloured by Eq. 4 (docs/render.md)");
  app.add_option("--out", out,
                 "output prefix for --score (default: the input without extension + _scores)");
  app.add_option(
      "--prior", prior_file,
      "motion prior model file (default: the project's; = --set reward.prior.model_file)");
  app.add_option("--torchscript", torchscript,
                 "external TorchScript denoiser (= --set reward.prior.torchscript)");
  app.add_option("--shard", shard,
                 "i/M: label only segments with actor_id % M == i (= --set reward.shard)");
  app.add_option("--workers", workers, "labelling threads (= --set reward.workers)")
      ->check(CLI::Range(1, 64));
  return flam::common::RunProcess("flam-reward", argc, argv, app, flags, [&]() -> int {
    auto overrides = flags.AllOverrides();
    if (!prior_file.empty()) overrides.push_back("reward.prior.model_file=" + prior_file);
    if (!torchscript.empty()) overrides.push_back("reward.prior.torchscript=" + torchscript);
    if (!shard.empty()) overrides.push_back("reward.shard=" + shard);
    if (workers > 0) overrides.push_back("reward.workers=" + std::to_string(workers));
#if FLAM_REWARD_WITH_DDS
    flam::reward_service::RewardProcessConfig config;
#else
    ScoreConfig config;
#endif
    flam::common::LoadConfig(config, flags.config_path, overrides);
    if (flags.print_config) {
      std::cout << flam::common::DumpConfig(config, true);
      return 0;
    }
    if (!score.empty()) {
      flam::reward_service::SetTorchThreads(1);
      auto prior = flam::reward_service::MotionPrior::Load(config.reward.prior);
      flam::reward_service::SegmentLabeler labeler(*prior, config.reward.equations);
      labeler.set_keep_views(render);
#if !FLAM_REWARD_WITH_VIEW
      if (render)
        throw std::runtime_error("this build has no video library: --render is not available");
#endif
      const std::filesystem::path input(score);
      // Never the input's own name: a segment file is itself a .csv.
      const std::filesystem::path prefix =
          out.empty() ? input.parent_path() / (input.stem().string() + "_scores")
                      : std::filesystem::path(out);
      const auto result = flam::reward_service::ScoreFile(input, prefix, labeler, config.run.seed);
      spdlog::info(
          "{}: {} transitions, R_S > 0 on {:.1f}% of them (prior {}, {} distance); wrote {}{}",
          score, result.scores.size(), 100 * result.rewarded_fraction, prior->version(),
          config.reward.equations.distance, result.csv.string(),
          result.png.empty() ? "" : " and " + result.png.string());
#if FLAM_REWARD_WITH_VIEW
      if (render) {
        const auto view = flam::reward_service::WriteRewardView(
            result, flam::reward_service::ComparedJoints(config.reward.equations), prefix);
        spdlog::info("wrote the reward view {} and {}", view.mp4.string(), view.png.string());
      }
#endif
      return 0;
    }
#if FLAM_REWARD_WITH_DDS
    return flam::reward_service::RunRewardService(config, flags.metrics_port, flags.metrics_bind);
#else
    throw std::runtime_error("this build has no DDS (FLAM_WITH_DDS=OFF): only --score is available");
#endif
  });
}
