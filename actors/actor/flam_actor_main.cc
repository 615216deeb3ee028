// flam-actor: runs environments of the run's task, acts with the learner's newest weights and
// publishes trajectory segments (actors/actor/actor.h).
//   flam-actor --run R --actor-id N [--config FILE] [--set actor.envs=2] [--eval --episodes 10]
#include <iostream>

#include "actors/actor/actor.h"
#include "common/cli.h"
#include "common/config.h"

int main(int argc, char** argv) {
  CLI::App app{"FLAM actor: step environments, act with the newest weights, publish segments"};
  flam::common::ProcessFlags flags;
  flam::common::AddProcessFlags(app, flags);
  int actor_id = -1, episodes = 0;
  bool eval = false;
  app.add_option("--actor-id", actor_id, "actor id, unique per run (default: the config's)")
      ->check(CLI::Range(0, 1'000'000));
  app.add_flag("--eval", eval, "run evaluation episodes with the current weights, then exit");
  app.add_option("--episodes", episodes, "--eval: episodes to run (default: the config's)")
      ->check(CLI::Range(1, 1'000'000));
  return flam::common::RunProcess("flam-actor", argc, argv, app, flags, [&]() -> int {
    auto overrides = flags.AllOverrides();
    if (actor_id >= 0) overrides.push_back("actor.id=" + std::to_string(actor_id));
    if (eval) overrides.push_back("actor.eval=true");
    if (episodes > 0) overrides.push_back("actor.episodes=" + std::to_string(episodes));
    flam::actor::ActorProcessConfig config;
    flam::common::LoadConfig(config, flags.config_path, overrides);
    if (!config.run.AdmittedActors().Contains(config.actor.id)) {
      throw flam::common::ConfigError(
          "config key 'actor.id': actor " + std::to_string(config.actor.id) +
          " is not admitted by run.actor_ids '" + config.run.actor_ids +
          "'; the run's reward services and learner would drop its segments. Give every process "
          "of the run a run.actor_ids that contains it");
    }
    if (flags.print_config) {
      std::cout << flam::common::DumpConfig(config, true);
      return 0;
    }
    return flam::actor::RunActorProcess(config, flags.metrics_port, flags.metrics_bind);
  });
}
