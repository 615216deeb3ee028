// A task: the small class that gives an env its observation, reward, termination and randomisation
// (the model file gives everything physical). Tasks are created by the registry and bound to one
// compiled model; they read mjData and never step it.
#pragma once

#include <mujoco/mujoco.h>

#include <span>
#include <string>
#include <vector>

#include "actors/sim/rng.h"

namespace flam::sim {

class Task {
 public:
  virtual ~Task() = default;

  // Resolves names to ids in the model and sizes buffers. Throws std::runtime_error naming a
  // missing body, site, geom or sensor. Called once, before anything else.
  virtual void Bind(const mjModel& m) = 0;

  virtual int ObsDim(const mjModel& m) const { return m.nq + m.nv; }

  // Names of the terms Reward writes, in order; the first is not the reward itself.
  virtual const std::vector<std::string>& TermNames() const = 0;

  // Physics steps per env step and episode length.
  virtual int FrameSkip() const { return 10; }
  virtual int MaxEpisodeSteps() const { return 1000; }

  // How an env step runs its physics steps and rewards:
  //   kGymnasium  (Humanoid-Bench) frame_skip x mj_step, mj_rnePostConstraint, one reward after;
  //   kDmControl  (TD-MPC2 on DMC) per physics step: mj_step, mj_step1 (so kinematics match the new
  //               state, as dm_control's legacy step), reward; the step reward is their sum and the
  //               terms their mean.
  enum class Stepping { kGymnasium, kDmControl };
  virtual Stepping stepping() const { return Stepping::kGymnasium; }

  // Width of the U(-w, w) noise added to every qpos entry at reset (docs/humanoid_bench.md §8).
  virtual double ResetNoise() const { return 0.01; }

  // Task randomisation after the generic reset (keyframe + noise + mj_forward). May change
  // qpos/qvel; the env runs mj_forward afterwards. Resets task state (e.g. maze stage).
  virtual void Reset(const mjModel& m, mjData& d, Rng& rng) {}

  // Task randomisation that lives in the model, right after Reset: Humanoid-Bench's package moves
  // its destination body (model.body_pos). The change persists until the next reset, as there.
  virtual void ResetModel(mjModel& m, Rng& rng) {}

  // Writes ObsDim floats. Default: qpos then qvel (docs/humanoid_bench.md §7).
  virtual void Observe(const mjModel& m, const mjData& d, std::span<float> obs) const;

  // Returns the reward and writes one value per TermNames() entry.
  virtual double Reward(const mjModel& m, const mjData& d, std::span<double> terms) = 0;

  virtual bool Terminated(const mjModel& m, const mjData& d) const = 0;

  virtual double SuccessBar() const = 0;
};

}  // namespace flam::sim
