#include "actors/sim/registry.h"

#include <map>

#include "actors/sim/cartpole.h"
#include "actors/sim/hb_assets.h"
#include "actors/sim/locomotion_tasks.h"
#include "actors/sim/manipulation_tasks.h"
#include "actors/sim/task.h"
#include "common/data_path.h"

namespace flam::sim {
namespace {

struct Entry {
  std::string robot;  // "h1", "h1hand", "h1strong", "dmc"
  std::string task;
  bool manipulation = false;
};

const std::map<std::string, Entry, std::less<>>& Table() {
  static const std::map<std::string, Entry, std::less<>> table = [] {
    std::map<std::string, Entry, std::less<>> t;
    auto add = [&](const std::string& robot, std::string_view task, bool manipulation) {
      t[robot + "-" + std::string(task) + "-v0"] = {robot, std::string(task), manipulation};
    };
    for (const char* robot : {"h1", "h1hand"}) {
      for (std::string_view task : LocomotionTaskNames()) add(robot, task, false);
    }
    // HB §3.4: the manipulation tasks are h1hand's, but for highbar_hard, which Humanoid-Bench
    // only runs on h1strong (its only env file is envs/h1strong_pos_highbar_hard.xml).
    for (std::string_view task : ManipulationTaskNames()) {
      add(task == "highbar_hard" ? "h1strong" : "h1hand", task, true);
    }
    t["dmc-cartpole-swingup-v0"] = {"dmc", "cartpole-swingup"};
    return t;
  }();
  return table;
}

const Entry& Lookup(std::string_view id) {
  const auto it = Table().find(id);
  if (it == Table().end()) {
    std::string known;
    for (const auto& [k, v] : Table()) known += (known.empty() ? "" : ", ") + k;
    throw EnvError("unknown task id '" + std::string(id) + "'; known ids: " + known);
  }
  return it->second;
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
  for (const auto& [id, entry] : Table()) ids.push_back(id);
  return ids;
}

bool IsEnvId(std::string_view id) { return Table().count(id) > 0; }

std::unique_ptr<Env> MakeEnv(std::string_view id, const EnvOptions& options) {
  const Entry& e = Lookup(id);
  EnvSpec identity;
  identity.id = std::string(id);
  identity.robot = e.robot;
  identity.task = e.task;
  if (options.support) {
    if (!options.assets_dir.empty() || (e.robot != "h1" && e.robot != "h1hand") ||
        (e.task != "stand" && e.task != "walk" && e.task != "run")) {
      throw EnvError(
          "a support (--support) needs a built-in h1 or h1hand stand, walk or run task; '" +
          std::string(id) + "'" + (options.assets_dir.empty() ? "" : " with --assets") +
          " has none");
    }
  }
  if (e.robot == "dmc") {
    return std::make_unique<Env>(identity, LoadBuiltIn("actors/models/cartpole.xml"),
                                 MakeCartpoleSwingupTask());
  }
  LoadedModel model = options.support ? LoadBuiltIn("actors/scenes/" + e.robot + "_supported.xml")
                      : options.assets_dir.empty()
                          ? LoadBuiltIn("actors/scenes/" + e.robot + "_" + e.task + ".xml")
                          : LoadHumanoidBenchEnv(options.assets_dir, e.robot, e.task);
  return std::make_unique<Env>(
      identity, std::move(model),
      e.manipulation ? MakeManipulationTask(e.task) : MakeLocomotionTask(e.task));
}

}  // namespace flam::sim
