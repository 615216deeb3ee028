// The env contract: spec, seeded resets, action mapping, determinism, truncation, bad input, the
// robot pose, no allocation per step, and a 200-step smoke run of every task id.
#include "actors/sim/env.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "actors/sim/registry.h"
#include "common/seed.h"
#include "tests/actors/alloc_counter.h"
#include "tests/actors/test_support.h"

namespace flam::sim {
namespace {

using testing::HumanoidBenchAssets;
using testing::NoAssetsMessage;
using testing::ReferenceEnv;

std::vector<float> RandomAction(Rng& rng, int n) {
  std::vector<float> a(n);
  for (auto& x : a) x = static_cast<float>(rng.Uniform(-1, 1));
  return a;
}

TEST(EnvTest, SpecComesFromTheModelAndTheTask) {
  const auto env = MakeEnv("h1-walk-v0");
  const EnvSpec& s = env->spec();
  EXPECT_EQ(s.id, "h1-walk-v0");
  EXPECT_EQ(s.robot, "h1");
  EXPECT_EQ(s.task, "walk");
  EXPECT_EQ(s.obs_dim, 51);  // docs/humanoid_bench.md §1: nq + nv = 26 + 25
  EXPECT_EQ(s.action_dim, 19);
  EXPECT_EQ(s.max_episode_steps, 1000);
  EXPECT_EQ(s.frame_skip, 10);
  EXPECT_DOUBLE_EQ(s.control_dt, 0.02);  // 50 Hz
  EXPECT_EQ(s.success_bar, 700);
  // docs/humanoid_bench.md §2 actuator order: left leg, right leg, torso, left arm, right arm.
  ASSERT_EQ(s.action_names.size(), 19u);
  EXPECT_EQ(s.action_names.front(), "left_hip_yaw");
  EXPECT_EQ(s.action_names[10], "torso");
  EXPECT_EQ(s.action_names.back(), "right_elbow");
  EXPECT_EQ(s.reward_terms, (std::vector<std::string>{"stand_reward", "small_control", "move",
                                                      "standing", "upright"}));
  EXPECT_TRUE(s.patches.empty());
}

TEST(EnvTest, ResetAddsAtMostOneCentimetreOfNoiseToEveryQposEntry) {
  const auto env = MakeEnv("h1-walk-v0");
  const mjModel& m = env->model();
  std::vector<double> first;
  for (uint64_t seed : {7, 8}) {
    env->Reset(seed);
    int moved = 0;
    for (int i = 0; i < m.nq; ++i) {
      const double d = env->qpos()[i] - m.key_qpos[i];
      EXPECT_LE(std::abs(d), 0.01) << "qpos " << i;  // docs/humanoid_bench.md §8: U(-0.01, 0.01)
      moved += d != 0;
    }
    EXPECT_EQ(moved, m.nq);
    for (int i = 0; i < m.nv; ++i) EXPECT_EQ(env->qvel()[i], 0.0);
    if (first.empty()) {
      first.assign(env->qpos().begin(), env->qpos().end());
    } else {
      EXPECT_NE(first, std::vector<double>(env->qpos().begin(), env->qpos().end()));
    }
  }
}

TEST(EnvTest, ActionsMapAffinelyOntoTheFloat32ControlRange) {
  const auto env = MakeEnv("h1-walk-v0");
  env->Reset(0);
  const mjModel& m = env->model();
  const int hip_pitch = mj_name2id(&m, mjOBJ_ACTUATOR, "left_hip_pitch");
  const int shoulder_roll = mj_name2id(&m, mjOBJ_ACTUATOR, "left_shoulder_roll");
  env->Step(std::vector<float>(19, 0.0f));
  // docs/humanoid_bench.md §6: a = 0 is the mid-range target, computed in float32.
  EXPECT_EQ(env->data().ctrl[hip_pitch],
            static_cast<double>((0.0f + 1.0f) / 2.0f * (2.53f - -3.14f) + -3.14f));
  EXPECT_NEAR(env->data().ctrl[hip_pitch], -0.305, 1e-6);
  EXPECT_NEAR(env->data().ctrl[shoulder_roll], 1.385, 1e-6);
  env->Step(std::vector<float>(19, -1.0f));
  EXPECT_EQ(env->data().ctrl[hip_pitch], static_cast<double>(-3.14f));
  env->Step(std::vector<float>(19, 1.0f));
  EXPECT_EQ(env->data().ctrl[hip_pitch], static_cast<double>(2.53f));
}

TEST(EnvTest, SameSeedGivesABitIdenticalTrajectoryAndDifferentSeedsDiffer) {
  auto run = [](uint64_t seed) {
    const auto env = MakeEnv("h1-walk-v0");
    Rng policy;
    policy.Seed(99);
    const auto obs = env->Reset(seed);
    std::vector<float> trace(obs.begin(), obs.end());
    for (int t = 0; t < 40; ++t) {
      const auto& r = env->Step(RandomAction(policy, 19));
      trace.insert(trace.end(), r.obs.begin(), r.obs.end());
      trace.push_back(static_cast<float>(r.reward));
      if (r.terminated) break;
    }
    return trace;
  };
  const auto a = run(5), b = run(5), c = run(6);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

TEST(EnvTest, ReachTruncatesAtAThousandSteps) {
  const auto env = MakeEnv("h1-reach-v0");  // never terminates
  env->Reset(3);
  const std::vector<float> zero(19, 0.0f);
  for (int t = 1; t < 1000; ++t) {
    const auto& r = env->Step(zero);
    ASSERT_FALSE(r.truncated) << "step " << t;
    ASSERT_FALSE(r.terminated);
  }
  const auto& r = env->Step(zero);
  EXPECT_TRUE(r.truncated);
  EXPECT_EQ(r.episode_step, 1000);
  EXPECT_THROW(env->Step(zero), std::logic_error);
}

TEST(EnvTest, RejectsBadActionsWithAClearError) {
  const auto env = MakeEnv("h1-walk-v0");
  EXPECT_THROW(env->Step(std::vector<float>(19, 0.0f)), std::logic_error);  // before Reset
  env->Reset(0);
  try {
    env->Step(std::vector<float>(18, 0.0f));
    FAIL() << "wrong size accepted";
  } catch (const EnvError& e) {
    EXPECT_NE(std::string(e.what()).find("expected 19"), std::string::npos) << e.what();
  }
  std::vector<float> a(19, 0.0f);
  a[4] = NAN;
  try {
    env->Step(a);
    FAIL() << "NaN accepted";
  } catch (const EnvError& e) {
    EXPECT_NE(std::string(e.what()).find("action[4] (left_ankle) is NaN"), std::string::npos)
        << e.what();
  }
  a[4] = INFINITY;
  EXPECT_THROW(env->Step(a), EnvError);
  EXPECT_EQ(env->Step(std::vector<float>(19, 0.0f)).episode_step, 1);  // still usable
}

// MuJoCo calls this control callback inside mj_step; it raises a MuJoCo error as a failing engine
// would (2.2.2 exits the process after an error unless the hook throws).
void FailingControl(const mjModel*, mjData*) { mju_error("deliberate engine failure"); }

TEST(EnvTest, AMujocoErrorWhileSteppingIsAnEnvErrorAndTheProcessGoesOn) {
  const auto env = MakeEnv("h1-walk-v0");
  env->Reset(0);
  mjcb_control = FailingControl;
  try {
    env->Step(std::vector<float>(19, 0.0f));
    mjcb_control = nullptr;
    FAIL() << "the engine error went unnoticed";
  } catch (const EnvError& e) {
    mjcb_control = nullptr;
    EXPECT_NE(std::string(e.what()).find("deliberate engine failure"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(env->Step(std::vector<float>(19, 0.0f)), std::logic_error);  // Reset first
  env->Reset(0);
  EXPECT_EQ(env->Step(std::vector<float>(19, 0.0f)).episode_step, 1);
}

TEST(EnvTest, StepsWithoutAllocating) {
  // Hurdle's contact penalty, and truck's package lists and cabinet's stages on the hand robot.
  for (const char* id : {"h1-hurdle-v0", "h1hand-truck-v0", "h1hand-cabinet-v0"}) {
    const auto env = MakeEnv(id);
    env->Reset(1);
    Rng policy;
    policy.Seed(1);
    const auto action = RandomAction(policy, env->spec().action_dim);
    testing::AllocationCounter counter;
    for (int t = 0; t < 50; ++t) {
      if (env->Step(action).terminated) break;
    }
    EXPECT_EQ(counter.count(), 0) << id;
    std::vector<int> one(3);  // the counter does count
    EXPECT_EQ(counter.count(), 1);
  }
}

TEST(EnvTest, ATaskThatMovesModelBodiesStillReplaysItsEpisodesBitForBit) {
  // package moves its destination body in the model at every reset; basketball throws the ball.
  for (const char* id : {"h1hand-package-v0", "h1hand-basketball-v0"}) {
    const auto env = MakeEnv(id);
    auto run = [&](uint64_t seed) {
      Rng policy;
      policy.Seed(7);
      const auto obs = env->Reset(seed);
      std::vector<float> trace(obs.begin(), obs.end());
      for (int t = 0; t < 20; ++t) {
        const auto& r = env->Step(RandomAction(policy, env->spec().action_dim));
        trace.insert(trace.end(), r.obs.begin(), r.obs.end());
        trace.push_back(static_cast<float>(r.reward));
        if (r.terminated) break;
      }
      return trace;
    };
    const auto a = run(5), b = run(6), c = run(5);
    EXPECT_EQ(a, c) << id;
    EXPECT_NE(a, b) << id;
  }
}

TEST(EnvTest, WritesTheRobotPoseByJointName) {
  const auto env = MakeEnv("h1-walk-v0");
  env->Reset(4);
  std::array<float, msg::kRobotPoseDim> pose;
  env->WriteRobotPose(pose);
  const auto q = env->qpos();
  for (int i = 0; i < 7; ++i) EXPECT_EQ(pose[i], static_cast<float>(q[i]));
  // qpos addresses: docs/humanoid_bench.md §2.
  EXPECT_EQ(pose[msg::PoseIndex("left_hip_pitch")], static_cast<float>(q[9]));
  EXPECT_EQ(pose[msg::PoseIndex("right_knee")], static_cast<float>(q[15]));
  EXPECT_EQ(pose[msg::PoseIndex("right_elbow")], static_cast<float>(q[25]));
  EXPECT_EQ(pose[msg::PoseIndex("left_wrist_yaw")], 0.0f);  // h1 has no wrist yaw
}

// The wrist yaws land in the pose by name (docs/humanoid_bench.md §2 qpos addresses).
void CheckWristYawPose(Env& env) {
  env.Reset(0);
  std::vector<double> q(env.qpos().begin(), env.qpos().end()), v(env.model().nv, 0.0);
  q[22] = 0.5;   // left_wrist_yaw, docs/humanoid_bench.md §2
  q[47] = -0.7;  // right_shoulder_pitch: after the left hand's 25 joints
  q[51] = 1.2;   // right_wrist_yaw
  env.SetStateAndEvaluate(q, v);
  std::array<float, msg::kRobotPoseDim> pose;
  env.WriteRobotPose(pose);
  EXPECT_EQ(pose[msg::PoseIndex("left_wrist_yaw")], 0.5f);
  EXPECT_EQ(pose[msg::PoseIndex("right_shoulder_pitch")], -0.7f);
  EXPECT_EQ(pose[msg::PoseIndex("right_wrist_yaw")], 1.2f);
  EXPECT_EQ(pose[msg::PoseIndex("left_elbow")], static_cast<float>(q[21]));
}

TEST(EnvTest, WritesTheWristYawOfTheHandRobot) {
  const auto builtin = MakeEnv("h1hand-walk-v0");
  CheckWristYawPose(*builtin);
  if (!HumanoidBenchAssets()) GTEST_SKIP() << NoAssetsMessage();
  CheckWristYawPose(ReferenceEnv("h1hand-walk-v0"));
}

TEST(EnvTest, RandomPolicyOnWalkScoresLikeAnUntrainedAgent) {
  // docs/humanoid_bench.md §12: untrained (step 0) walk returns are 3-5.
  const auto env = MakeEnv("h1-walk-v0");
  double total = 0;
  const int episodes = 20;
  for (int k = 0; k < episodes; ++k) {
    env->Reset(common::DeriveSeed(1, {static_cast<uint64_t>(k)}));
    Rng policy;
    policy.Seed(common::DeriveSeed(1, {static_cast<uint64_t>(k), 1}));
    for (;;) {
      const auto& r = env->Step(RandomAction(policy, 19));
      total += r.reward;
      if (r.terminated || r.truncated) break;
    }
  }
  EXPECT_GE(total / episodes, 3.0);
  EXPECT_LE(total / episodes, 5.0);
}

// Every id loads, resets and runs `steps` steps (random actions, resetting at episode ends) with
// finite observations and rewards.
void RunFiniteSteps(Env& env, int steps = 200) {
  Rng policy;
  policy.Seed(2);
  env.Reset(2);
  for (int t = 0; t < steps; ++t) {
    const auto& r = env.Step(RandomAction(policy, env.spec().action_dim));
    ASSERT_EQ(r.obs.size(), static_cast<size_t>(env.spec().obs_dim));
    for (float x : r.obs) ASSERT_TRUE(std::isfinite(x)) << env.spec().id << " step " << t;
    ASSERT_TRUE(std::isfinite(r.reward)) << env.spec().id << " step " << t;
    for (double x : r.reward_terms) ASSERT_TRUE(std::isfinite(x));
    if (r.terminated || r.truncated) env.Reset(3 + t);
  }
}

// The built-in env and Humanoid-Bench's for the same id agree on everything a learner sees.
void ExpectSameInterface(const Env& builtin, const Env& reference) {
  EXPECT_EQ(builtin.spec().obs_dim, reference.spec().obs_dim) << builtin.spec().id;
  EXPECT_EQ(builtin.spec().action_names, reference.spec().action_names) << builtin.spec().id;
  EXPECT_EQ(builtin.spec().reward_terms, reference.spec().reward_terms) << builtin.spec().id;
  EXPECT_EQ(builtin.spec().max_episode_steps, reference.spec().max_episode_steps);
  EXPECT_EQ(builtin.model().nq, reference.model().nq) << builtin.spec().id;
  EXPECT_EQ(builtin.model().nv, reference.model().nv) << builtin.spec().id;
}

class EveryTaskTest : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryTaskTest, BuiltInRunsTwoHundredFiniteSteps) {
  const auto env = MakeEnv("h1-" + GetParam() + "-v0");
  RunFiniteSteps(*env);
  // The hand robot on the same scene: 100 steps (it is ~4x slower).
  const auto hand = MakeEnv("h1hand-" + GetParam() + "-v0");
  RunFiniteSteps(*hand, 100);
  // docs/humanoid_bench.md §7: the hands add 50 qpos and 50 qvel entries (reach: robot part only,
  // likewise).
  EXPECT_EQ(hand->spec().obs_dim, env->spec().obs_dim + 100);
  EXPECT_EQ(hand->spec().reward_terms, env->spec().reward_terms);
}

TEST_P(EveryTaskTest, HumanoidBenchAssetsRunTwoHundredFiniteSteps) {
  if (!HumanoidBenchAssets()) GTEST_SKIP() << NoAssetsMessage();
  for (const char* robot : {"h1", "h1hand"}) {
    const std::string id = std::string(robot) + "-" + GetParam() + "-v0";
    Env& env = ReferenceEnv(id);
    RunFiniteSteps(env);
    ExpectSameInterface(*MakeEnv(id), env);
  }
}

INSTANTIATE_TEST_SUITE_P(Locomotion, EveryTaskTest,
                         ::testing::Values("stand", "walk", "run", "reach", "hurdle", "crawl",
                                           "maze", "sit_simple", "sit_hard", "balance_simple",
                                           "balance_hard", "stair", "slide", "pole"));

class EveryManipulationTaskTest : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryManipulationTaskTest, BuiltInRunsTwoHundredFiniteSteps) {
  RunFiniteSteps(*MakeEnv(GetParam()));
}

TEST_P(EveryManipulationTaskTest, HumanoidBenchAssetsRunTwoHundredFiniteSteps) {
  if (!HumanoidBenchAssets()) GTEST_SKIP() << NoAssetsMessage();
  Env& env = ReferenceEnv(GetParam());
  RunFiniteSteps(env);
  ExpectSameInterface(*MakeEnv(GetParam()), env);
}

INSTANTIATE_TEST_SUITE_P(Manipulation, EveryManipulationTaskTest,
                         ::testing::Values("h1hand-door-v0", "h1hand-push-v0", "h1hand-cabinet-v0",
                                           "h1hand-truck-v0", "h1hand-package-v0",
                                           "h1hand-basketball-v0", "h1strong-highbar_hard-v0"),
                         testing::IdParamName);

}  // namespace
}  // namespace flam::sim
