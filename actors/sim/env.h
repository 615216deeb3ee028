// The environment API every consumer of the simulation codes against (actor, single-process
// trainer, flam-env, benchmarks): a spec kept apart from stepping, Reset(seed), Step(action), the
// robot pose in the wire layout of idl/robot_pose.h, and MakeEnv for a task id of the catalogue
// (tasks/catalogue.h; actors/sim/registry.h builds the env).
//
//   auto env = flam::sim::MakeEnv("h1-walk-v0");          // throws EnvError on a bad id or asset
//   std::span<const float> obs = env->Reset(seed);
//   const flam::sim::StepResult& r = env->Step(action);  // action in [-1, 1]^action_dim
//
// An Env is single-threaded: one Env (one mjData) per worker thread. Step and Reset never allocate;
// the spans they return point into buffers the Env owns and stay valid until the next Step/Reset.
#pragma once

#include <mujoco/mujoco.h>

#include <cstdint>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "actors/sim/mujoco_util.h"
#include "actors/sim/rng.h"
#include "idl/robot_pose.h"

namespace flam::sim {

// Bad user input: unknown task id, wrong action size, non-finite action, missing or malformed asset
// directory, a model MuJoCo cannot compile. The message names the problem.
class EnvError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// What a task is, independent of any episode. Sizes come from the compiled model.
struct EnvSpec {
  std::string id;             // e.g. "h1-walk-v0"
  std::string robot;          // "h1", "h1hand", "h1strong", ... or "dmc" (the cart-pole)
  std::string task;           // "walk", "swingup", ...
  int obs_dim = 0;            // floats per observation
  int action_dim = 0;         // = model nu; actions live in [-1, 1]
  int max_episode_steps = 0;  // Step() reports truncated at this many steps
  int frame_skip = 0;         // physics steps per env step
  double control_dt = 0;      // s per env step = frame_skip * timestep
  double success_bar = 0;     // return that indicates success (docs/humanoid_bench.md §12)
  std::vector<std::string> reward_terms;  // names of StepResult::reward_terms, in order
  std::vector<std::string> action_names;  // actuator names, in action order
  std::string model_source;               // the MJCF file compiled (built-in or the user's assets)
  std::vector<std::string> patches;       // asset patches applied at load (empty for built-in)

  // Whether WriteRobotPose describes a humanoid (every H1 variant; not the DMC cart-pole), so that
  // R_S can be computed for this task.
  bool has_robot_pose() const { return robot != "dmc"; }
};

// The outcome of one Step (or of SetStateAndEvaluate). Views into Env-owned buffers.
struct StepResult {
  std::span<const float> obs;            // spec().obs_dim
  double reward = 0;                     // the task reward of this step
  std::span<const double> reward_terms;  // spec().reward_terms, same order
  bool terminated = false;               // the task's failure/success condition fired
  bool truncated = false;                // the step limit was reached
  int episode_step = 0;                  // steps taken in this episode, this one included
};

class Task;

class Env {
 public:
  // Takes a compiled model and the task to bind to it; `identity` gives id, robot and task name,
  // the rest of the spec is derived from the model and the task. Prefer MakeEnv (registry.h).
  Env(EnvSpec identity, LoadedModel model, std::unique_ptr<Task> task);
  ~Env();
  Env(const Env&) = delete;
  Env& operator=(const Env&) = delete;

  const EnvSpec& spec() const { return spec_; }

  // Starts an episode: keyframe 0, U(-0.01, 0.01) noise on every qpos entry, then the task's own
  // randomisation, all drawn from `seed` (same seed, same episode, bit for bit). Returns o_0.
  std::span<const float> Reset(uint64_t seed);

  // Maps action a in [-1, 1] to ctrl = (a+1)/2*(high-low)+low in float32 (docs/humanoid_bench.md
  // §6; not clipped, MuJoCo clamps), runs frame_skip mj_step calls, and computes obs, reward and
  // termination straight after them (§8 there). Throws EnvError on a wrong size or a non-finite
  // entry, std::logic_error when called before Reset or after the episode ended.
  const StepResult& Step(std::span<const float> action);

  // Writes the robot pose in the layout of idl/robot_pose.h (base pos, base quat w x y z, then the
  // 21 named hinge angles; 0 for joints this robot lacks), read from the current qpos by joint
  // name.
  void WriteRobotPose(std::span<float, msg::kRobotPoseDim> pose) const;

  // The inverse: writes a robot pose (same layout) into `qpos` (size nq) at the entries the pose
  // names; the other entries (hand joints, objects) are left as they are. For replaying recorded
  // poses (flam-render). Throws EnvError on a wrong qpos size.
  void WriteQposFromRobotPose(std::span<const float, msg::kRobotPoseDim> pose,
                              std::span<double> qpos) const;

  // Overwrites qpos and qvel (sizes nq and nv) and, if given, ctrl (size nu; else it is kept), runs
  // mj_forward, and evaluates observation, reward and termination at that state without advancing
  // the episode. For tests, tools and crafted states. Stateful tasks (maze stages) update their
  // state as a step would. Throws EnvError on wrong sizes.
  const StepResult& SetStateAndEvaluate(std::span<const double> qpos, std::span<const double> qvel,
                                        std::span<const double> ctrl = {});

  // Scenes with a support (EnvOptions::support): true, and MoveSupport places the mocap body the
  // pelvis is welded to (world position, quaternion w x y z); it holds until moved again or the
  // next Reset (which puts it back at its model position). Throws std::logic_error without one.
  bool has_support() const { return support_mocap_ >= 0; }
  void MoveSupport(std::span<const double, 3> pos, std::span<const double, 4> quat);

  const mjModel& model() const { return *model_; }
  const mjData& data() const { return *data_; }
  std::span<const double> qpos() const { return {data_->qpos, static_cast<size_t>(model_->nq)}; }
  std::span<const double> qvel() const { return {data_->qvel, static_cast<size_t>(model_->nv)}; }
  const Task& task() const { return *task_; }

 private:
  void ResetPhysics();  // keyframe, noise and task randomisation from rng_
  void Advance();       // the physics of one env step, and its reward
  void Evaluate();      // obs, reward and termination at the current state

  EnvSpec spec_;
  ModelPtr model_;
  DataPtr data_;
  std::unique_ptr<Task> task_;
  Rng rng_;
  // float32 ctrlrange, as gymnasium builds the action box (docs/humanoid_bench.md §6).
  std::vector<float> ctrl_low_;
  std::vector<float> ctrl_high_;
  std::vector<float> obs_;
  std::vector<double> terms_;
  std::vector<double> substep_terms_;  // kDmControl stepping: one physics step's terms
  std::vector<int> pose_qpos_adr_;     // per pose slot: qpos address, or -1
  std::vector<GravComp> gravcomp_;
  StepResult result_;
  int support_mocap_ = -1;  // mocap index of the support body, or -1
  bool started_ = false;    // Reset was called
  bool done_ = false;       // the episode terminated or was truncated
};

}  // namespace flam::sim
