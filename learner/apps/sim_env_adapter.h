// Wraps a task of the simulation library (actors/sim) as the trainer's Env. Lives with the mains,
// not in the learner library, so that the library does not depend on actors/.
#pragma once

#include <memory>

#include "actors/sim/env.h"
#include "idl/robot_pose.h"
#include "learner/train/env.h"

namespace flam::learner {

class SimEnvAdapter : public Env {
 public:
  explicit SimEnvAdapter(std::unique_ptr<sim::Env> env) : env_(std::move(env)) {}

  std::string name() const override { return env_->spec().id; }
  int obs_dim() const override { return env_->spec().obs_dim; }
  int action_dim() const override { return env_->spec().action_dim; }
  int max_episode_steps() const override { return env_->spec().max_episode_steps; }
  void Reset(uint64_t seed, std::span<float> obs) override;
  StepResult Step(std::span<const float> action, std::span<float> obs) override;
  int pose_dim() const override {
    return env_->spec().has_robot_pose() ? static_cast<int>(msg::kRobotPoseDim) : 0;
  }
  void WritePose(std::span<float> pose) const override;

  const sim::Env& env() const { return *env_; }

 private:
  std::unique_ptr<sim::Env> env_;
};

}  // namespace flam::learner
