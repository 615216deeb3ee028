// flam-learner: the DDS learner (learner/service/learner_service.h).
//   flam-learner --run R --run-dir DIR [--resume] [--lambda X] [--config FILE] [--set learner.k=v]
#include <iostream>

#include "common/cli.h"
#include "common/config.h"
#include "learner/service/learner_service.h"

int main(int argc, char** argv) {
  CLI::App app{"FLAM learner: replay buffer, TD-MPC2 updates, weights, checkpoints, logs"};
  flam::common::ProcessFlags flags;
  flam::common::AddProcessFlags(app, flags);
  std::string run_dir;
  bool resume = false;
  double lambda = -1;
  app.add_option("--run-dir", run_dir, "checkpoints, log.csv and learning_curve.png go here");
  app.add_flag("--resume", resume, "continue from the newest checkpoint in --run-dir");
  auto* lambda_opt =
      app.add_option("--lambda", lambda,
                     "train on R = R_T + X q/l_e R_S (Eq. 7; 0: plain TD-MPC2) instead of the "
                     "reward service's R")
          ->check(CLI::Range(0.0, 100.0));
  return flam::common::RunProcess("flam-learner", argc, argv, app, flags, [&]() -> int {
    auto overrides = flags.AllOverrides();
    if (!run_dir.empty()) overrides.push_back("learner.run_dir=" + run_dir);
    if (resume) overrides.push_back("learner.resume=true");
    if (lambda_opt->count() > 0) overrides.push_back("learner.lambda=" + std::to_string(lambda));
    auto config = flam::learner::LoadLearnerConfig(flags.config_path, overrides);
    if (flags.print_config) {
      std::cout << flam::common::DumpConfig(config, true);
      return 0;
    }
    return flam::learner::RunLearnerProcess(config, flags.metrics_port, flags.metrics_bind);
  });
}
