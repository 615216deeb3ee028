#include "actors/sim/env.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "actors/sim/task.h"

namespace flam::sim {
namespace {

// The free joint of the robot base (the first free joint of body "pelvis"), or -1.
int BaseJoint(const mjModel& m) {
  const int pelvis = mj_name2id(&m, mjOBJ_BODY, "pelvis");
  if (pelvis < 0) return -1;
  for (int j = 0; j < m.njnt; ++j) {
    if (m.jnt_bodyid[j] == pelvis && m.jnt_type[j] == mjJNT_FREE) return j;
  }
  return -1;
}

}  // namespace

Env::Env(EnvSpec identity, LoadedModel loaded, std::unique_ptr<Task> task)
    : spec_(std::move(identity)),
      model_(std::move(loaded.model)),
      task_(std::move(task)),
      gravcomp_(std::move(loaded.gravcomp)) {
  const mjModel& m = *model_;
  if (m.nkey < 1) throw EnvError(loaded.source + ": the model has no keyframe to reset to");
  if (m.nu < 1) throw EnvError(loaded.source + ": the model has no actuators");
  try {
    task_->Bind(m);
  } catch (const std::runtime_error& e) {
    throw EnvError(spec_.id + ": " + loaded.source + " does not fit the task: " + e.what());
  }
  data_ = MakeData(m);

  spec_.obs_dim = task_->ObsDim(m);
  spec_.action_dim = m.nu;
  spec_.max_episode_steps = task_->MaxEpisodeSteps();
  spec_.frame_skip = task_->FrameSkip();
  spec_.control_dt = spec_.frame_skip * m.opt.timestep;
  spec_.success_bar = task_->SuccessBar();
  spec_.reward_terms = task_->TermNames();
  spec_.model_source = loaded.source;
  spec_.patches = std::move(loaded.patches);
  spec_.action_names.clear();
  ctrl_low_.resize(m.nu);
  ctrl_high_.resize(m.nu);
  for (int i = 0; i < m.nu; ++i) {
    const char* name = mj_id2name(&m, mjOBJ_ACTUATOR, i);
    spec_.action_names.push_back(name ? name : "actuator" + std::to_string(i));
    if (!m.actuator_ctrllimited[i]) {
      throw EnvError(loaded.source + ": actuator " + spec_.action_names.back() +
                     " has no control range to map actions onto");
    }
    ctrl_low_[i] = static_cast<float>(m.actuator_ctrlrange[2 * i]);
    ctrl_high_[i] = static_cast<float>(m.actuator_ctrlrange[2 * i + 1]);
  }

  obs_.assign(spec_.obs_dim, 0.0f);
  terms_.assign(spec_.reward_terms.size(), 0.0);
  substep_terms_.assign(spec_.reward_terms.size(), 0.0);
  result_.obs = obs_;
  result_.reward_terms = terms_;

  if (const int b = mj_name2id(&m, mjOBJ_BODY, "support"); b >= 0)
    support_mocap_ = m.body_mocapid[b];

  pose_qpos_adr_.assign(msg::kRobotPoseDim, -1);
  if (const int base = BaseJoint(m); base >= 0) {
    for (size_t k = 0; k < msg::kPoseFirstJoint; ++k) pose_qpos_adr_[k] = m.jnt_qposadr[base] + k;
  }
  for (size_t k = 0; k < msg::kRobotPoseJoints.size(); ++k) {
    const int j = mj_name2id(&m, mjOBJ_JOINT, std::string(msg::kRobotPoseJoints[k]).c_str());
    if (j >= 0 && m.jnt_type[j] == mjJNT_HINGE) {
      pose_qpos_adr_[msg::kPoseFirstJoint + k] = m.jnt_qposadr[j];
    }
  }
}

Env::~Env() = default;

std::span<const float> Env::Reset(uint64_t seed) {
  const mjModel& m = *model_;
  mjData& d = *data_;
  rng_.Seed(seed);
  try {
    ResetPhysics();
  } catch (const MujocoError& e) {
    started_ = false;
    throw EnvError(spec_.id + ": " + e.what() + " (during Reset)");
  }
  task_->Observe(m, d, obs_);
  result_.reward = 0;
  std::fill(terms_.begin(), terms_.end(), 0.0);
  result_.terminated = result_.truncated = false;
  result_.episode_step = 0;
  started_ = true;
  done_ = false;
  return obs_;
}

void Env::MoveSupport(std::span<const double, 3> pos, std::span<const double, 4> quat) {
  if (support_mocap_ < 0) throw std::logic_error(spec_.id + ": this scene has no support");
  std::copy(pos.begin(), pos.end(), data_->mocap_pos + 3 * support_mocap_);
  std::copy(quat.begin(), quat.end(), data_->mocap_quat + 4 * support_mocap_);
}

void Env::ResetPhysics() {
  const mjModel& m = *model_;
  mjData& d = *data_;
  // docs/humanoid_bench.md §8: keyframe 0 (qpos, qvel, ctrl), forward, U(-w, w) on every qpos
  // entry, forward, then the task's randomisation and one more forward (so, unlike package's
  // reference reset, the first observation already sees where the task moved things).
  mj_resetData(&m, &d);
  mj_resetDataKeyframe(&m, &d, 0);
  for (const GravComp& g : gravcomp_) {
    d.xfrc_applied[6 * g.body + 2] = g.gravcomp * m.body_mass[g.body] * -m.opt.gravity[2];
  }
  mj_forward(&m, &d);
  const double w = task_->ResetNoise();
  for (int i = 0; i < m.nq; ++i) d.qpos[i] += rng_.Uniform(-w, w);
  mj_forward(&m, &d);
  task_->Reset(m, d, rng_);
  task_->ResetModel(*model_, rng_);
  mj_forward(&m, &d);
}

const StepResult& Env::Step(std::span<const float> action) {
  if (!started_) throw std::logic_error(spec_.id + ": Step called before Reset");
  if (done_) throw std::logic_error(spec_.id + ": Step called after the episode ended; call Reset");
  const mjModel& m = *model_;
  mjData& d = *data_;
  if (action.size() != static_cast<size_t>(m.nu)) {
    throw EnvError(spec_.id + ": action has " + std::to_string(action.size()) +
                   " entries, expected " + std::to_string(m.nu));
  }
  for (int i = 0; i < m.nu; ++i) {
    if (!std::isfinite(action[i])) {
      throw EnvError(spec_.id + ": action[" + std::to_string(i) + "] (" + spec_.action_names[i] +
                     ") is " + (std::isnan(action[i]) ? "NaN" : "infinite"));
    }
  }
  // docs/humanoid_bench.md §6, in float32 as numpy computes it from the float32 action box.
  for (int i = 0; i < m.nu; ++i) {
    const float a = action[i];
    d.ctrl[i] = (a + 1.0f) / 2.0f * (ctrl_high_[i] - ctrl_low_[i]) + ctrl_low_[i];
  }
  try {
    Advance();
  } catch (const MujocoError& e) {
    started_ = false;  // mjData may be inconsistent (e.g. its stack): only Reset may follow
    throw EnvError(spec_.id + ": " + e.what() + " (the episode is lost; call Reset)");
  }
  ++result_.episode_step;
  result_.truncated = result_.episode_step >= spec_.max_episode_steps;
  done_ = result_.terminated || result_.truncated;
  return result_;
}

void Env::Advance() {
  const mjModel& m = *model_;
  mjData& d = *data_;
  if (task_->stepping() == Task::Stepping::kGymnasium) {
    for (int k = 0; k < spec_.frame_skip; ++k) mj_step(&m, &d);
    mj_rnePostConstraint(&m, &d);
    Evaluate();
  } else {
    result_.reward = 0;
    std::fill(terms_.begin(), terms_.end(), 0.0);
    for (int k = 0; k < spec_.frame_skip; ++k) {
      mj_step(&m, &d);
      mj_step1(&m, &d);
      result_.reward += task_->Reward(m, d, substep_terms_);
      for (size_t i = 0; i < terms_.size(); ++i) terms_[i] += substep_terms_[i] / spec_.frame_skip;
    }
    task_->Observe(m, d, obs_);
    result_.terminated = task_->Terminated(m, d);
  }
}

void Env::Evaluate() {
  // docs/humanoid_bench.md §8: straight after the substeps, derived quantities are those of the
  // last substep's start.
  const mjModel& m = *model_;
  const mjData& d = *data_;
  task_->Observe(m, d, obs_);
  result_.reward = task_->Reward(m, d, terms_);
  result_.terminated = task_->Terminated(m, d);
}

const StepResult& Env::SetStateAndEvaluate(std::span<const double> qpos,
                                           std::span<const double> qvel,
                                           std::span<const double> ctrl) {
  const mjModel& m = *model_;
  mjData& d = *data_;
  if (qpos.size() != static_cast<size_t>(m.nq) || qvel.size() != static_cast<size_t>(m.nv) ||
      (!ctrl.empty() && ctrl.size() != static_cast<size_t>(m.nu))) {
    throw EnvError(spec_.id + ": state sizes (" + std::to_string(qpos.size()) + ", " +
                   std::to_string(qvel.size()) + ", " + std::to_string(ctrl.size()) +
                   ") do not match nq, nv, nu (" + std::to_string(m.nq) + ", " +
                   std::to_string(m.nv) + ", " + std::to_string(m.nu) + ")");
  }
  std::copy(qpos.begin(), qpos.end(), d.qpos);
  std::copy(qvel.begin(), qvel.end(), d.qvel);
  if (!ctrl.empty()) std::copy(ctrl.begin(), ctrl.end(), d.ctrl);
  mj_forward(&m, &d);
  mj_rnePostConstraint(&m, &d);
  Evaluate();
  return result_;
}

void Env::WriteRobotPose(std::span<float, msg::kRobotPoseDim> pose) const {
  for (size_t k = 0; k < msg::kRobotPoseDim; ++k) {
    const int adr = pose_qpos_adr_[k];
    pose[k] = adr >= 0 ? static_cast<float>(data_->qpos[adr]) : 0.0f;
  }
}

void Env::WriteQposFromRobotPose(std::span<const float, msg::kRobotPoseDim> pose,
                                 std::span<double> qpos) const {
  if (qpos.size() != static_cast<size_t>(model_->nq)) {
    throw EnvError("a qpos of " + std::to_string(qpos.size()) + " entries for a model with nq " +
                   std::to_string(model_->nq));
  }
  for (size_t k = 0; k < msg::kRobotPoseDim; ++k) {
    if (const int adr = pose_qpos_adr_[k]; adr >= 0) qpos[adr] = pose[k];
  }
}

}  // namespace flam::sim
