// The one table of task ids: {id -> factory}. Ids follow Humanoid-Bench: "<robot>-<task>-v0".
//   h1-<task>-v0              the built-in H1 (actors/models/h1.xml), the 14 locomotion tasks
//   h1hand-<task>-v0          the built-in H1 with two Shadow hands, 61 actuators
//                             (actors/models/h1hand.xml): the 14 locomotion tasks and door, push,
//                             cabinet, truck, package, basketball
//   h1strong-highbar_hard-v0  the h1hand with Humanoid-Bench's stronger hand servos
//                             (actors/models/h1strong.xml), as Humanoid-Bench runs highbar_hard
//   dmc-cartpole-swingup-v0   DeepMind Control cart-pole swing-up (the learner's correctness
//   anchor)
// Built-in models have primitive collision geometry and live in the project's scenes
// (actors/scenes/<robot>_<task>.xml). With EnvOptions::assets_dir set, every h1* id loads
// Humanoid-Bench's own files instead (envs/<robot>_pos_<task>.xml, mesh collisions).
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "actors/sim/env.h"

namespace flam::sim {

struct EnvOptions {
  // Humanoid-Bench's `humanoid_bench/assets` directory. Empty: use the built-in model and scene.
  std::filesystem::path assets_dir;
  // Hold the robot's base with a support (a mocap body welded to the pelvis; Env::MoveSupport),
  // for reference rollouts of a robot that cannot fall. Built-in h1/h1hand stand, walk and run
  // only (their scene is the plain floor).
  bool support = false;
};

// Every registered id, sorted.
std::vector<std::string> EnvIds();

// True if the id is registered.
bool IsEnvId(std::string_view id);

// Builds the env. Throws EnvError naming the problem: an unknown id (listing the known ones), an
// asset directory that is missing or not Humanoid-Bench's, a model that does not compile.
std::unique_ptr<Env> MakeEnv(std::string_view id, const EnvOptions& options = {});

}  // namespace flam::sim
