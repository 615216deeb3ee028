#include "actors/sim/scripted_motion.h"

#include <gtest/gtest.h>

#include <cmath>

#include "actors/sim/registry.h"

namespace flam::sim {
namespace {

// Runs `steps` scripted steps of a supported h1; returns the share of steps with a foot touching
// the floor (geom 0) and the lowest pelvis z-z entry (1 = upright).
struct ScriptedRun {
  double feet_on_floor = 0, min_upright = 1, min_height = 10, max_height = 0;
  double knee_range = 0;
};
ScriptedRun Scripted(const std::string& id, uint64_t seed, int steps) {
  EnvOptions options;
  options.support = true;
  auto env = MakeEnv(id, options);
  env->Reset(seed);
  ScriptedMotion script(*env, seed);
  std::vector<float> action(static_cast<size_t>(env->spec().action_dim));
  std::array<double, 3> pos{};
  std::array<double, 4> quat{};
  const mjModel& m = env->model();
  const int pelvis = mj_name2id(&m, mjOBJ_BODY, "pelvis");
  const int knee = m.jnt_qposadr[mj_name2id(&m, mjOBJ_JOINT, "left_knee")];
  ScriptedRun r;
  double knee_lo = 10, knee_hi = -10;
  int touching = 0;
  for (int t = 0; t < steps; ++t) {
    script.Act(t, action, pos, quat);
    env->MoveSupport(pos, quat);
    const auto& s = env->Step(action);
    EXPECT_FALSE(s.terminated);
    const mjData& d = env->data();
    bool floor = false;
    for (int c = 0; c < d.ncon; ++c) {
      const int b1 = m.geom_bodyid[d.contact[c].geom1], b2 = m.geom_bodyid[d.contact[c].geom2];
      const std::string n1 = mj_id2name(&m, mjOBJ_BODY, b1), n2 = mj_id2name(&m, mjOBJ_BODY, b2);
      floor |= (d.contact[c].geom1 == 0 && n2.find("ankle") != std::string::npos) ||
               (d.contact[c].geom2 == 0 && n1.find("ankle") != std::string::npos);
    }
    touching += floor ? 1 : 0;
    r.min_upright = std::min(r.min_upright, d.xmat[9 * pelvis + 8]);
    r.min_height = std::min(r.min_height, d.xpos[3 * pelvis + 2]);
    r.max_height = std::max(r.max_height, d.xpos[3 * pelvis + 2]);
    knee_lo = std::min(knee_lo, d.qpos[knee]);
    knee_hi = std::max(knee_hi, d.qpos[knee]);
  }
  r.feet_on_floor = static_cast<double>(touching) / steps;
  r.knee_range = knee_hi - knee_lo;
  return r;
}

TEST(ScriptedMotionTest, ASupportedH1MovesWithItsFeetOnTheFloorAndNeverFalls) {
  for (uint64_t seed : {1u, 2u, 3u}) {
    const ScriptedRun r = Scripted("h1-stand-v0", seed, 500);
    EXPECT_GT(r.feet_on_floor, 0.9) << seed;  // standing, not hanging from the support
    EXPECT_GT(r.min_upright, 0.99) << seed;
    EXPECT_GT(r.min_height, 0.7) << seed;
    EXPECT_GT(r.max_height - r.min_height, 0.005) << seed;  // it moves
    EXPECT_GT(r.knee_range, 0.02) << seed;
  }
  EXPECT_GT(Scripted("h1hand-stand-v0", 4, 100).feet_on_floor, 0.9);
}

TEST(ScriptedMotionTest, TheSameSeedGivesTheSameMotion) {
  EnvOptions options;
  options.support = true;
  auto env = MakeEnv("h1-stand-v0", options);
  env->Reset(0);
  ScriptedMotion a(*env, 9), b(*env, 9), c(*env, 10);
  std::vector<float> x(static_cast<size_t>(env->spec().action_dim)), y(x.size()), z(x.size());
  std::array<double, 3> pa{}, pb{}, pc{};
  std::array<double, 4> q{};
  a.Act(37, x, pa, q);
  b.Act(37, y, pb, q);
  c.Act(37, z, pc, q);
  EXPECT_EQ(x, y);
  EXPECT_EQ(pa, pb);
  EXPECT_NE(x, z);
}

TEST(ScriptedMotionTest, ASupportIsOnlyForThePlainFloorAndScriptsNeedOne) {
  EnvOptions options;
  options.support = true;
  EXPECT_THROW(MakeEnv("h1-hurdle-v0", options), EnvError);
  EXPECT_THROW(MakeEnv("dmc-cartpole-swingup-v0", options), EnvError);
  auto plain = MakeEnv("h1-stand-v0");
  EXPECT_FALSE(plain->has_support());
  EXPECT_THROW(ScriptedMotion(*plain, 1), EnvError);
  const std::array<double, 3> pos{};
  const std::array<double, 4> quat{1, 0, 0, 0};
  EXPECT_THROW(plain->MoveSupport(pos, quat), std::logic_error);
}

}  // namespace
}  // namespace flam::sim
