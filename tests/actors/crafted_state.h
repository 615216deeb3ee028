// The fixture of the reward tests (tests/actors/sim/*_tasks_test.cc): an env evaluated at crafted
// states, and its reward terms by name.
//
// A crafted state starts from the keyframe with every servo target equal to its joint angle (tendon
// length for the hand's J0 servos) and all velocities zero, so every actuator force is exactly 0
// and small_control is exactly 1; a base velocity v makes the whole-robot centre-of-mass velocity
// exactly v (a rigid translation).
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "actors/sim/registry.h"

namespace flam::sim::testing {

// docs/humanoid_bench.md §9: gaussian, 0.1 at one margin.
inline double Gauss(double d) { return std::pow(0.1, d * d); }

struct State {
  std::vector<double> qpos, qvel, ctrl;
};

class CraftedStateTest : public ::testing::Test {
 protected:
  void Use(const std::string& id) {
    env_ = MakeEnv(id);
    env_->Reset(0);
  }

  // The keyframe, still, with zero actuator forces, moving at (vx, vy) m/s.
  State Still(double vx = 0, double vy = 0) const {
    const mjModel& m = env_->model();
    State s;
    s.qpos.assign(m.key_qpos, m.key_qpos + m.nq);
    s.qvel.assign(m.nv, 0.0);
    s.qvel[0] = vx;
    s.qvel[1] = vy;
    for (int i = 0; i < m.nu; ++i) s.ctrl.push_back(ActuatorLength(s.qpos, i));
    return s;
  }

  // The servo's joint angle, or the length of its fixed tendon (sum of coef x joint angle).
  double ActuatorLength(const std::vector<double>& qpos, int actuator) const {
    const mjModel& m = env_->model();
    const int id = m.actuator_trnid[2 * actuator];
    if (m.actuator_trntype[actuator] == mjTRN_JOINT) return qpos[m.jnt_qposadr[id]];
    double length = 0;
    for (int w = m.tendon_adr[id]; w < m.tendon_adr[id] + m.tendon_num[id]; ++w) {
      length += m.wrap_prm[w] * qpos[m.jnt_qposadr[m.wrap_objid[w]]];
    }
    return length;
  }

  const StepResult& Eval(const State& s) {
    return env_->SetStateAndEvaluate(s.qpos, s.qvel, s.ctrl);
  }

  double Term(const StepResult& r, const std::string& name) const {
    const auto& names = env_->spec().reward_terms;
    for (size_t i = 0; i < names.size(); ++i) {
      if (names[i] == name) return r.reward_terms[i];
    }
    ADD_FAILURE() << "no reward term " << name;
    return NAN;
  }

  int Id(mjtObj type, const char* name) const {
    const int id = mj_name2id(&env_->model(), type, name);
    EXPECT_GE(id, 0) << name;
    return id;
  }
  int Qpos(const char* joint) const { return env_->model().jnt_qposadr[Id(mjOBJ_JOINT, joint)]; }
  int Qvel(const char* joint) const { return env_->model().jnt_dofadr[Id(mjOBJ_JOINT, joint)]; }

  double Site(const char* name, int axis) const {
    return env_->data().site_xpos[3 * Id(mjOBJ_SITE, name) + axis];
  }
  double Body(const char* name, int axis) const {
    return env_->data().xpos[3 * Id(mjOBJ_BODY, name) + axis];
  }

  // Base pitched forward by 90 degrees at height z: torso z axis horizontal.
  static void Fall(State& s, double z) {
    s.qpos[2] = z;
    s.qpos[3] = std::sqrt(0.5), s.qpos[4] = 0, s.qpos[5] = std::sqrt(0.5), s.qpos[6] = 0;
  }

  std::unique_ptr<Env> env_;
};

}  // namespace flam::sim::testing
