// flam-prior-train: trains the motion prior on the mocap corpus and writes one model file.
//   flam-prior-train --mocap-dir ../shared/mocap --output reward_service/models/default.flamprior
#include <iostream>

#include "common/cli.h"
#include "common/config.h"
#include "reward_service/prior/trainer.h"

int main(int argc, char** argv) {
  CLI::App app{"Train the FLAM motion prior (conditional diffusion denoiser) on CMU mocap"};
  flam::common::ProcessFlags flags;
  flam::common::AddProcessFlags(app, flags, /*with_transport=*/false);
  std::string mocap_dir, output;
  int steps = -1, threads = -1;
  app.add_option("--mocap-dir", mocap_dir, "folder with iclone_cmu/, cmu_cgspeed/, cmu_asfamc/");
  app.add_option("--output", output, "model file to write");
  app.add_option("--steps", steps, "optimizer steps");
  app.add_option("--threads", threads, "torch threads (1 while others share the CPU)");
  return flam::common::RunProcess("flam-prior-train", argc, argv, app, flags, [&] {
    auto overrides = flags.AllOverrides();
    if (!mocap_dir.empty()) overrides.push_back("mocap_dir=" + mocap_dir);
    if (!output.empty()) overrides.push_back("output=" + output);
    if (steps >= 0) overrides.push_back("steps=" + std::to_string(steps));
    if (threads > 0) overrides.push_back("threads=" + std::to_string(threads));
    flam::reward_service::TrainConfig config;
    flam::common::LoadConfig(config, flags.config_path, overrides);
    if (flags.print_config) {
      std::cout << flam::common::DumpConfig(config, true);
      return 0;
    }
    flam::reward_service::TrainPrior(config);
    return 0;
  });
}
