// Loading Humanoid-Bench's own MJCF files (humanoid_bench/assets, MuJoCo 3.1.6 era) on
// MuJoCo 2.2.2.
//
// The env file and every file it includes are read, patched in memory and handed to MuJoCo through
// its virtual file system; meshes and textures are read from the asset directory. The patches
// (docs/humanoid_bench.md §5) keep the physics of MuJoCo 3 except where noted:
//   1. <position kp kv> in a default class -> <general> with gain kp and bias (0, -kp, -kv), and
//      the actuators of those classes <position> -> <general> (2.2.2 has no kv and would drop it).
//   2. <option ls_iterations="50"> removed (2.2.2's Newton linesearch is fixed at 50 iterations).
//   3. <flag eulerdamp="enable"> removed (2.2.2's Euler integrator always damps implicitly).
//   4. Whitespace around attribute values stripped (2.2.2 reads a trailing space as one more
//      number).
//   5. Body gravcomp removed and emulated with xfrc_applied (LoadedModel::gravcomp).
//   6. A texture whose file is missing becomes a flat builtin texture (rendering only).
//   7. An include of assets/locomotion/generated_xml_*.xml that the checkout lacks (they are
//      generated files, absent from some copies) is replaced by the project's file of the same
//      geometry (actors/scenes/*.xml).
//   8. For the hand robots (h1hand, h1strong), a <size nconmax njmax> as the built-in h1hand's:
//      2.2.2 preallocates 100 contacts and 500 constraint rows and drops the rest, where MuJoCo 3
//      allocates as needed (a fallen robot with its 40 finger geoms on an object overflows them).
// LoadedModel::patches says which were applied, one line each.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "actors/sim/mujoco_util.h"

namespace flam::sim {

// Path of Humanoid-Bench's env file for a robot ("h1", "h1hand") and task ("walk"):
// <assets_dir>/envs/<robot>_pos_<task>.xml.
std::filesystem::path HumanoidBenchEnvFile(const std::filesystem::path& assets_dir,
                                           std::string_view robot, std::string_view task);

// Loads and patches Humanoid-Bench's env file for `robot` and `task`. Throws EnvError (env.h) when
// the directory is missing, is not Humanoid-Bench's assets directory, a file is missing or is not
// well-formed XML (naming file and line), or MuJoCo cannot compile the result.
LoadedModel LoadHumanoidBenchEnv(const std::filesystem::path& assets_dir, std::string_view robot,
                                 std::string_view task);

}  // namespace flam::sim
