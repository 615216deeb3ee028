// The environment interface flam-train-local trains on: any task with a float observation and a
// continuous action in [-1, 1]^A. Plain C++; adapters wrap concrete simulators (flam-train-local
// wraps actors/sim, tests define small MuJoCo tasks inline).
#pragma once

#include <cstdint>
#include <span>
#include <string>

namespace flam::learner {

struct StepResult {
  double reward = 0.0;
  bool terminated = false;  // the task ended the episode (e.g. the robot fell)
  bool truncated = false;   // the time limit ended it
};

class Env {
 public:
  virtual ~Env() = default;
  virtual std::string name() const = 0;
  virtual int obs_dim() const = 0;
  virtual int action_dim() const = 0;
  // Time limit; Step reports truncated at this step at the latest.
  virtual int max_episode_steps() const = 0;
  // Starts an episode whose randomness comes only from `seed`; writes obs_dim values into obs.
  virtual void Reset(uint64_t seed, std::span<float> obs) = 0;
  // Applies `action` (action_dim values in [-1, 1]) and writes the next observation into obs.
  virtual StepResult Step(std::span<const float> action, std::span<float> obs) = 0;

  // The robot's pose in the current state (idl/robot_pose.h layout), for the stabilizing reward;
  // 0 (the default) when the env has no robot pose.
  virtual int pose_dim() const { return 0; }
  virtual void WritePose(std::span<float> /*pose*/) const {}
};

}  // namespace flam::learner
