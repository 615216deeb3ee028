// Every locomotion reward against the reference formula (docs/humanoid_bench.md §9, §10; the
// humanoid_bench/envs/*.py named per test) evaluated by hand at crafted states of the built-in H1:
// standing, fallen, moving at a known velocity, touching a wall, on the chair, on the board
// (tests/actors/crafted_state.h says how a crafted state is made).
#include "actors/sim/locomotion_tasks.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "tasks/catalogue.h"
#include "tests/actors/crafted_state.h"

namespace flam::sim {
namespace {

constexpr double kEps = 1e-9;

using testing::Gauss;
using testing::State;
using TaskTest = testing::CraftedStateTest;

TEST_F(TaskTest, WalkPaysOneForStandingStillAtTheTargetSpeed) {
  Use("h1-walk-v0");
  const auto& r = Eval(Still(1.0));
  // basic_locomotion_envs.py Walk: head 1.68 >= 1.65, zz = 1, forces 0, v_x = 1 m/s.
  EXPECT_NEAR(Term(r, "standing"), 1.0, kEps);
  EXPECT_NEAR(Term(r, "upright"), 1.0, kEps);
  EXPECT_NEAR(Term(r, "small_control"), 1.0, kEps);
  EXPECT_NEAR(Term(r, "move"), 1.0, kEps);
  EXPECT_NEAR(r.reward, 1.0, kEps);
  EXPECT_FALSE(r.terminated);
}

TEST_F(TaskTest, WalkMovePaysFiveSixthsOfTheSpeedFraction) {
  Use("h1-walk-v0");
  // docs/humanoid_bench.md §9: move(1) = (5 clip(v_x / 1, 0, 1) + 1) / 6.
  EXPECT_NEAR(Eval(Still(0.5)).reward, (5 * 0.5 + 1) / 6, kEps);
  EXPECT_NEAR(Eval(Still(0.0)).reward, 1.0 / 6, kEps);
  EXPECT_NEAR(Eval(Still(-2.0)).reward, 1.0 / 6, kEps);
}

TEST_F(TaskTest, SmallControlAveragesTheQuadraticToleranceOverAllActuators) {
  Use("h1-walk-v0");
  State s = Still(1.0);
  const int knee = mj_name2id(&env_->model(), mjOBJ_ACTUATOR, "left_knee");
  s.ctrl[knee] += 0.01;  // force kp * 0.01 = 3 N (knee kp 300, docs/humanoid_bench.md §3)
  const auto& r = Eval(s);
  EXPECT_NEAR(env_->data().actuator_force[knee], 3.0, 1e-9);
  // docs/humanoid_bench.md §9: (4 + mean_i max(0, 1 - (F_i / 10)^2)) / 5 over the 19 actuators.
  const double expected = (4 + (18 + (1 - 0.09)) / 19) / 5;
  EXPECT_NEAR(Term(r, "small_control"), expected, kEps);
  EXPECT_NEAR(r.reward, expected, kEps);
}

TEST_F(TaskTest, AFallenRobotLosesStandingAndUprightAndTerminatesBelowTwentyCentimetres) {
  Use("h1-walk-v0");
  State s = Still(1.0);
  Fall(s, 0.3);
  const auto& r = Eval(s);
  const double h = Site("head", 2);
  const double zz = env_->data().xmat[9 * mj_name2id(&env_->model(), mjOBJ_BODY, "torso_link") + 8];
  // docs/humanoid_bench.md §9: standing = 0.1^(((1.65 - h) / 0.4125)^2),
  // upright = min(1, (1 + zz) / 1.9).
  EXPECT_NEAR(Term(r, "standing"), Gauss((1.65 - h) / 0.4125), kEps);
  EXPECT_NEAR(Term(r, "upright"), (1 + zz) / 1.9, kEps);
  EXPECT_NEAR(r.reward, Gauss((1.65 - h) / 0.4125) * (1 + zz) / 1.9, kEps);
  EXPECT_FALSE(r.terminated);  // pelvis z 0.3
  s.qpos[2] = 0.19;
  EXPECT_TRUE(Eval(s).terminated);  // Walk.get_terminated: qpos[2] < 0.2
}

TEST_F(TaskTest, StandPenalisesHorizontalSpeed) {
  Use("h1-stand-v0");
  EXPECT_NEAR(Eval(Still()).reward, 1.0, kEps);
  const auto& r = Eval(Still(1.0, -2.0));
  // docs/humanoid_bench.md §9: dont_move = mean over x, y of 0.1^((v / 2)^2).
  EXPECT_NEAR(Term(r, "dont_move"), (Gauss(0.5) + Gauss(1.0)) / 2, kEps);
  EXPECT_NEAR(r.reward, (Gauss(0.5) + Gauss(1.0)) / 2, kEps);
}

TEST_F(TaskTest, RunNeedsFiveMetresPerSecond) {
  Use("h1-run-v0");
  EXPECT_NEAR(Eval(Still(5.0)).reward, 1.0, kEps);
  EXPECT_NEAR(Eval(Still(2.5)).reward, (5 * 0.5 + 1) / 6, kEps);  // move(5)
}

TEST_F(TaskTest, HurdleDiscountsSideWallContactsButNotHurdleContacts) {
  Use("h1-hurdle-v0");
  EXPECT_NEAR(Eval(Still(5.0)).reward, 1.0, kEps);
  State s = Still(5.0);
  s.qpos[1] = -4.40;  // pelvis box (half width 0.154 m) into the left wall (inner face y = -4.45)
  auto r = Eval(s);
  ASSERT_GT(env_->data().ncon, 0);
  EXPECT_EQ(Term(r, "wall_collision_discount"), 0.1);
  EXPECT_NEAR(r.reward, 0.1, kEps);  // basic_locomotion_envs.py Hurdle: x 0.1
  s.qpos[1] = 0;
  s.qpos[0] = 6.95;  // straddling the first hurdle (x = 7, 0.375 m tall)
  r = Eval(s);
  ASSERT_GT(env_->data().ncon, 4);  // more than the two feet on the floor
  EXPECT_EQ(Term(r, "wall_collision_discount"), 1.0);
}

TEST_F(TaskTest, HurdleKeepsTheLowerUprightBound) {
  Use("h1-hurdle-v0");
  State s = Still(5.0);
  // Torso pitched so that zz = cos(0.6) = 0.825: inside Hurdle's bound 0.8, outside Walk's 0.9.
  s.qpos[3] = std::cos(0.3), s.qpos[5] = std::sin(0.3);
  const auto& r = Eval(s);
  EXPECT_NEAR(Term(r, "upright"), 1.0, kEps);
}

TEST_F(TaskTest, CrawlRewardsALowHeadInsideTheTunnel) {
  Use("h1-crawl-v0");
  const auto& r = Eval(Still(1.0));
  const double h = Site("head", 2), imu_z = Site("imu", 2);
  // basic_locomotion_envs.py Crawl: tol(x, [0.6, 1.0], 1) for head and imu heights; pelvis quat
  // (1, 0, 0, 0) is |(0.25, 0, -0.65, 0)| from (0.75, 0, 0.65, 0).
  const double crawling_head = Gauss(h - 1.0), crawling = Gauss(imu_z - 1.0);
  const double xquat = Gauss(std::sqrt(0.25 * 0.25 + 0.65 * 0.65));
  EXPECT_NEAR(Term(r, "crawling_head"), crawling_head, kEps);
  EXPECT_NEAR(Term(r, "crawling"), crawling, kEps);
  EXPECT_NEAR(Term(r, "reward_xquat"), xquat, kEps);
  EXPECT_EQ(Term(r, "in_tunnel"), 1.0);
  EXPECT_NEAR(r.reward, 0.1 + 0.25 * std::min(crawling, crawling_head) + 0.4 + 0.25 * xquat, kEps);
  State out = Still(1.0);
  out.qpos[1] = 2.0;  // beside the tunnel: imu y > 1
  EXPECT_EQ(Eval(out).reward, 0.0);
  Fall(out, 0.1);
  EXPECT_FALSE(Eval(out).terminated);  // crawl never terminates
}

TEST_F(TaskTest, MazeAdvancesStagesWithBonusesAndTurns) {
  Use("h1-maze-v0");
  // maze.py: the start is checkpoint 0, so the first evaluation advances to stage 1 (+100) and
  // commands +x at 2 m/s toward checkpoint (3, 0).
  auto r = Eval(Still(2.0));
  EXPECT_EQ(Term(r, "success_subtasks"), 1);
  EXPECT_EQ(Term(r, "stage_convert_reward"), 100);
  const double dx = 3 - Site("imu", 0), dy = 0 - Site("imu", 1);
  const double prox = Gauss(std::sqrt(dx * dx + dy * dy));
  EXPECT_NEAR(Term(r, "checkpoint_proximity_reward"), prox, kEps);
  EXPECT_NEAR(Term(r, "move"), 1.0, kEps);
  EXPECT_NEAR(r.reward, 0.2 + 0.4 + 0.4 * prox + 100, kEps);
  r = Eval(Still(2.0));
  EXPECT_EQ(Term(r, "stage_convert_reward"), 0);  // no second bonus for the same checkpoint
  State s = Still(0.0, 2.0);
  s.qpos[0] = 3.0;
  r = Eval(s);  // at checkpoint 1: stage 2 (+200), now commanded +y
  EXPECT_EQ(Term(r, "success_subtasks"), 2);
  EXPECT_EQ(Term(r, "stage_convert_reward"), 200);
  EXPECT_NEAR(Term(r, "move"), 1.0, kEps);
}

TEST_F(TaskTest, MazeDiscountsWallContacts) {
  Use("h1-maze-v0");
  State s = Still(2.0);
  s.qpos[1] = -1.0;  // into block_collision_61 (y from -1.5 to 0 in world)
  const auto& r = Eval(s);
  EXPECT_EQ(Term(r, "wall_collision_discount"), 0.1);
}

TEST_F(TaskTest, PoleDiscountsPoleContactsButNotFloorContacts) {
  Use("h1-pole-v0");
  const auto& clear = Eval(Still(0.5));
  EXPECT_EQ(Term(clear, "collision_discount"), 1.0);
  EXPECT_NEAR(clear.reward, 1.0, kEps);  // pole.py: 0.5 sc stand + 0.5 move(0.5)
  State s = Still(0.5);
  s.qpos[0] = 1.0, s.qpos[1] = 0.75;  // the robot around pole_r1_c2
  const auto& hit = Eval(s);
  EXPECT_EQ(Term(hit, "collision_discount"), 0.1);
  EXPECT_NEAR(hit.reward, 0.1, kEps);
  s.qpos[2] = 0.45;
  EXPECT_TRUE(Eval(s).terminated);  // Pole.get_terminated: qpos[2] < 0.5
}

TEST_F(TaskTest, SitPaysOneOnTheChairAtSeatHeight) {
  Use("h1-sit_simple-v0");
  State s = Still();
  s.qpos[0] = -0.25, s.qpos[2] = 0.70;  // over the chair (body at x = -0.25), pelvis at 0.70 m
  auto r = Eval(s);
  const double posture = Site("head", 2) - Site("imu", 2);  // 0.7 - 0.2776: inside [0.35, 0.45]
  ASSERT_GT(posture, 0.35);
  ASSERT_LT(posture, 0.45);
  EXPECT_NEAR(Term(r, "sitting"), 1.0, kEps);
  EXPECT_NEAR(r.reward, 1.0, kEps);
  // Standing at the keyframe: sitting = tol(0.98, [0.68, 0.72], 0.2), on_chair x = tol(0.25,
  // [-0.19, 0.19], 0.2).
  r = Eval(Still());
  const double sitting = Gauss((0.98 - 0.72) / 0.2), on_chair = Gauss((0.25 - 0.19) / 0.2);
  EXPECT_NEAR(Term(r, "sitting"), sitting, kEps);
  EXPECT_NEAR(Term(r, "sit_reward"), 0.5 * sitting + 0.5 * on_chair, kEps);
  s.qpos[2] = 0.49;
  EXPECT_TRUE(Eval(s).terminated);  // Sit.get_terminated: qpos[2] < 0.5
}

TEST_F(TaskTest, SitHardRandomisesTheRobotBaseFromTheSeed) {
  Use("h1-sit_hard-v0");
  for (uint64_t seed : {1, 2, 3}) {
    env_->Reset(seed);
    const auto q = env_->qpos();
    // SitHard.reset_model: x ~ U(0.2, 0.4), y ~ U(-0.15, 0.15), yaw ~ U(-1.8, 1.8) about z.
    EXPECT_GE(q[0], 0.2);
    EXPECT_LT(q[0], 0.4);
    EXPECT_GE(q[1], -0.15);
    EXPECT_LT(q[1], 0.15);
    EXPECT_EQ(q[4], 0.0);
    EXPECT_EQ(q[5], 0.0);
    EXPECT_NEAR(q[3] * q[3] + q[6] * q[6], 1.0, 1e-12);
    EXPECT_LE(std::abs(2 * std::atan2(q[6], q[3])), 1.8);
  }
  EXPECT_EQ(env_->spec().obs_dim, 64);  // + the chair's free joint, docs/humanoid_bench.md §7
  // The free chair is where the keyframe puts it; the reward is Sit's.
  State s = Still();
  s.qpos[0] = -0.25, s.qpos[2] = 0.70;
  const auto& r = Eval(s);
  EXPECT_NEAR(env_->data().xpos[3 * mj_name2id(&env_->model(), mjOBJ_BODY, "chair")], -0.25, 1e-12);
  EXPECT_NEAR(r.reward, 1.0, kEps);
}

TEST_F(TaskTest, BalanceNeedsTheHeadAboveTwoMetresAndEndsOnForbiddenContacts) {
  Use("h1-balance_simple-v0");
  auto r = Eval(Still());
  EXPECT_NEAR(Term(r, "standing"), 1.0, kEps);  // head 2.08 >= 1.65 + 0.37
  EXPECT_NEAR(r.reward, 1.0, kEps);
  EXPECT_FALSE(r.terminated);  // feet on the board, sphere on the floor and under the board
  State s = Still();
  s.qpos[0] = 2.0, s.qpos[2] = 0.98;  // beside the board, feet on the floor
  r = Eval(s);
  EXPECT_NEAR(Term(r, "standing"), Gauss((2.02 - Site("head", 2)) / 0.4125), kEps);
  EXPECT_TRUE(r.terminated);  // balance.py: a floor contact without the sphere
  s.qpos[0] = -0.1, s.qpos[2] = 0.79;
  EXPECT_TRUE(Eval(s).terminated);  // qpos[2] < 0.8
}

TEST_F(TaskTest, BalanceHardHasTheSameRewardOnARollingSphere) {
  Use("h1-balance_hard-v0");
  EXPECT_EQ(env_->spec().obs_dim, 77);  // two free bodies, docs/humanoid_bench.md §7
  const auto& r = Eval(Still(0.0, 1.0));
  EXPECT_NEAR(r.reward, (1 + Gauss(0.5)) / 2, kEps);  // dont_move with v_y = 1
  EXPECT_FALSE(r.terminated);
}

TEST_F(TaskTest, StairUsesTheHeadHeightAboveEachFoot) {
  Use("h1-stair-v0");
  auto r = Eval(Still(1.0));
  EXPECT_NEAR(r.reward, 1.0, kEps);  // head 1.6 m above the feet >= 1.2
  State s = Still(1.0);
  Fall(s, 0.3);
  r = Eval(s);
  const double h = Site("head", 2);
  const double standing = Gauss((1.2 - (h - Site("left_foot", 2))) / 0.45) *
                          Gauss((1.2 - (h - Site("right_foot", 2))) / 0.45);
  // ClimbingUpwards: upright bound 0.5, margin 1.9: zz = 0 gives 1 - 0.5 / 1.9.
  EXPECT_NEAR(Term(r, "standing"), standing, kEps);
  EXPECT_NEAR(Term(r, "upright"), 1 - 0.5 / 1.9, 1e-9);
  EXPECT_TRUE(r.terminated);  // torso zz < 0.1
}

TEST_F(TaskTest, SlideIsTheClimbingRewardOnRamps) {
  Use("h1-slide-v0");
  EXPECT_NEAR(Eval(Still(1.0)).reward, 1.0, kEps);
  EXPECT_NEAR(Eval(Still(0.0)).reward, 1.0 / 6, kEps);
}

TEST_F(TaskTest, ReachPaysUprightnessAndHandProximity) {
  Use("h1-reach-v0");
  // reach.py: 5 R_pelvis[2,2] - 1e-4 |qvel|^2 + 5 [d < 1] + 10 [d < 0.05]; find a seed whose goal
  // is within 1 m of the hand at the keyframe.
  for (uint64_t seed = 0; seed < 200; ++seed) {
    env_->Reset(seed);
    State s = Still(3.0);  // |qvel|^2 = 9
    const auto& r = Eval(s);
    const auto obs = r.obs;
    const size_t n = obs.size();
    ASSERT_EQ(n, 57u);  // docs/humanoid_bench.md §7: 26 + 25 + hand 3 + goal 3
    const double dx = obs[n - 6] - obs[n - 3], dy = obs[n - 5] - obs[n - 2],
                 dz = obs[n - 4] - obs[n - 1];
    const double d = std::sqrt(dx * dx + dy * dy + dz * dz);
    EXPECT_NEAR(Term(r, "hand_dist"), d, 1e-6);  // obs are float32
    EXPECT_NEAR(r.reward, 5.0 - 1e-4 * 9 + (d < 1 ? 5 : 0) + (d < 0.05 ? 10 : 0), 1e-9);
    if (d < 1) {
      EXPECT_EQ(Term(r, "reward_close"), 5);
      return;
    }
  }
  FAIL() << "no seed in 0..199 put the goal within 1 m of the hand";
}

TEST_F(TaskTest, ReachGoalIsDrawnInsideTheReferenceBox) {
  Use("h1-reach-v0");
  for (uint64_t seed = 0; seed < 20; ++seed) {
    const auto obs = env_->Reset(seed);
    const float* goal = obs.data() + obs.size() - 3;
    EXPECT_GE(goal[0], -2);
    EXPECT_LE(goal[0], 2);
    EXPECT_GE(goal[1], -2);
    EXPECT_LE(goal[1], 2);
    EXPECT_GE(goal[2], 0.2f);
    EXPECT_LE(goal[2], 2);
  }
}

TEST(LocomotionTasksTest, NamesTheFourteenTasksOfThePaper) {
  const auto names = tasks::TaskNames(tasks::Kind::kLocomotion);
  EXPECT_EQ(names.size(), 14u);
  for (auto name : names) EXPECT_NO_THROW(MakeLocomotionTask(name)) << name;
  EXPECT_THROW(MakeLocomotionTask("door"), std::invalid_argument);
}

}  // namespace
}  // namespace flam::sim
