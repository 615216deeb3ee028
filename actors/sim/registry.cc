#include "actors/sim/registry.h"

#include <fmt/format.h>

#include "actors/sim/cartpole.h"
#include "actors/sim/hb_assets.h"
#include "actors/sim/locomotion_tasks.h"
#include "actors/sim/manipulation_tasks.h"
#include "actors/sim/task.h"
#include "common/data_path.h"
#include "tasks/catalogue.h"

namespace flam::sim {
namespace {

const tasks::TaskEntry& Lookup(std::string_view id) {
  try {
    return tasks::FindTask(id);
  } catch (const tasks::UnknownTask& e) {
    throw EnvError(e.what());
  }
}

LoadedModel LoadBuiltIn(const std::string& relative) {
  std::filesystem::path path;
  try {
    path = common::FindDataFile(relative);
  } catch (const std::runtime_error& e) {
    throw EnvError(std::string("built-in model missing: ") + e.what());
  }
  LoadedModel out;
  try {
    out.model = LoadModelFile(path);
    out.gravcomp = GravCompFromCustom(*out.model);
  } catch (const std::runtime_error& e) {
    throw EnvError(e.what());
  }
  out.source = path.string();
  return out;
}

}  // namespace

std::vector<std::string> EnvIds() {
  std::vector<std::string> ids;
  for (const tasks::TaskEntry& e : tasks::AllTasks()) ids.push_back(e.id);
  return ids;
}

bool IsEnvId(std::string_view id) { return tasks::TryFindTask(id) != nullptr; }

std::unique_ptr<Env> MakeEnv(std::string_view id, const EnvOptions& options) {
  const tasks::TaskEntry& entry = Lookup(id);
  const std::string& robot = entry.robot;
  const std::string task(entry.def->name);
  EnvSpec identity;
  identity.id = std::string(id);
  identity.robot = robot;
  identity.task = task;
  if (options.support) {
    if (!options.assets_dir.empty() || (robot != "h1" && robot != "h1hand") ||
        (task != "stand" && task != "walk" && task != "run")) {
      throw EnvError(
          "a support (--support) needs a built-in h1 or h1hand stand, walk or run task; '" +
          std::string(id) + "'" + (options.assets_dir.empty() ? "" : " with --assets") +
          " has none");
    }
  }
  std::unique_ptr<Env> env;
  if (entry.def->kind == tasks::Kind::kControl) {
    env = std::make_unique<Env>(identity, LoadBuiltIn("actors/models/cartpole.xml"),
                                MakeCartpoleSwingupTask());
  } else {
    LoadedModel model = options.support ? LoadBuiltIn("actors/scenes/" + robot + "_supported.xml")
                        : options.assets_dir.empty()
                            ? LoadBuiltIn("actors/scenes/" + robot + "_" + task + ".xml")
                            : LoadHumanoidBenchEnv(options.assets_dir, robot, task);
    env = std::make_unique<Env>(identity, std::move(model),
                                entry.def->kind == tasks::Kind::kManipulation
                                    ? MakeManipulationTask(task)
                                    : MakeLocomotionTask(task));
  }
  // The catalogue owns the sizes every other process relies on; a model that disagrees is refused.
  const EnvSpec& spec = env->spec();
  if (spec.obs_dim != entry.obs_dim || spec.action_dim != entry.action_dim) {
    throw EnvError(fmt::format(
        "{}: {} gives observations of {} and actions of {}, but the task catalogue "
        "(tasks/catalogue.cc) says {} and {}",
        id, spec.model_source, spec.obs_dim, spec.action_dim, entry.obs_dim, entry.action_dim));
  }
  return env;
}

}  // namespace flam::sim
