// Every manipulation reward against the reference formula (docs/humanoid_bench.md §11; the
// humanoid_bench/envs/*.py named per test) evaluated by hand at crafted states of the built-in
// h1hand (tests/actors/crafted_state.h): the door open, the box at the goal, the package at its
// destination, the ball in the hoop, cubes in the cabinet, packages on the table, a handstand on
// the bar; and the reference's quirks this project keeps or fixes.
#include "actors/sim/manipulation_tasks.h"

#include <gtest/gtest.h>

#include <algorithm>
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
using ManipulationTest = testing::CraftedStateTest;

double Linear(double d, double value_at_margin) {  // docs/humanoid_bench.md §9, linear
  return std::max(0.0, 1 - d * (1 - value_at_margin));
}

double Norm(double x, double y, double z) { return std::sqrt(x * x + y * y + z * z); }

TEST(ManipulationTasksTest, NamesTheSevenTasksOfThePaper) {
  EXPECT_EQ(tasks::TaskNames(tasks::Kind::kManipulation),
            (std::vector<std::string_view>{"door", "push", "cabinet", "truck", "package",
                                           "basketball", "highbar_hard"}));
  EXPECT_THROW(MakeManipulationTask("kitchen"), std::invalid_argument);
}

TEST(ManipulationTasksTest, EpisodeLengthsAndSuccessBarsAreTheReferences) {
  // docs/humanoid_bench.md §11, §12: (id, episode length, success bar).
  const struct {
    const char* id;
    int steps;
    double bar;
  } expected[] = {{"h1hand-door-v0", 1000, 600},          {"h1hand-push-v0", 500, 700},
                  {"h1hand-cabinet-v0", 1000, 2500},      {"h1hand-truck-v0", 1000, 3000},
                  {"h1hand-package-v0", 1000, 1500},      {"h1hand-basketball-v0", 500, 1200},
                  {"h1strong-highbar_hard-v0", 1000, 750}};
  for (const auto& e : expected) {
    const auto env = MakeEnv(e.id);
    EXPECT_EQ(env->spec().max_episode_steps, e.steps) << e.id;
    EXPECT_EQ(env->spec().success_bar, e.bar) << e.id;
  }
}

TEST_F(ManipulationTest, DoorPaysForTheDoorTheHatchTheHandsAndThePassage) {
  Use("h1hand-door-v0");
  State s = Still();
  auto r = Eval(s);
  // door.py at the start: closed door (0), closed hatch: tol(0, [0.75, 2], 0.75, linear, 0.1).
  const double hatch_x = Body("door_hatch", 0), hatch_y = Body("door_hatch", 1),
               hatch_z = Body("door_hatch", 2);
  auto hand = [&](const char* site) {
    return Norm(Site(site, 0) - hatch_x, Site(site, 1) - hatch_y, Site(site, 2) - hatch_z);
  };
  const double d = std::min(hand("left_hand"), hand("right_hand"));
  const double proximity = d <= 0.25 ? 1 : Linear(d - 0.25, 0.1);
  EXPECT_NEAR(Term(r, "stand_reward"), 1.0, kEps);
  EXPECT_NEAR(Term(r, "door_openness_reward"), 0.0, kEps);
  EXPECT_NEAR(Term(r, "door_hatch_openness_reward"), 0.1, kEps);
  EXPECT_NEAR(Term(r, "hand_hatch_proximity_reward"), proximity, kEps);
  EXPECT_NEAR(Term(r, "passage_reward"), 0.0, kEps);  // imu x ~ 0, 1.2 m short: 0
  EXPECT_NEAR(r.reward, 0.1 + 0.05 * 0.1 + 0.05 * proximity, kEps);

  // Half open: min(1, q |q|) = 0.25; hatch 0.5 rad: 1 - (0.25 / 0.75) 0.9 = 0.7.
  s.qpos[Qpos("door_hinge")] = 0.5;
  s.qpos[Qpos("door_hatch_hinge")] = 0.5;
  r = Eval(s);
  EXPECT_NEAR(Term(r, "door_openness_reward"), 0.25, kEps);
  EXPECT_NEAR(Term(r, "door_hatch_openness_reward"), 0.7, kEps);

  // Open door, open hatch, robot through the doorway: imu x >= 1.2 pays the full passage.
  s.qpos[Qpos("door_hinge")] = 1.2;
  s.qpos[Qpos("door_hatch_hinge")] = 1.0;
  s.qpos[0] = 1.5;
  r = Eval(s);
  ASSERT_GE(Site("imu", 0), 1.2);
  EXPECT_NEAR(Term(r, "door_openness_reward"), 1.0, kEps);
  EXPECT_NEAR(Term(r, "door_hatch_openness_reward"), 1.0, kEps);
  EXPECT_NEAR(Term(r, "passage_reward"), 1.0, kEps);
  EXPECT_FALSE(r.terminated);
  s.qpos[2] = 0.57;
  EXPECT_TRUE(Eval(s).terminated);  // Door.get_terminated: qpos[2] < 0.58
}

TEST_F(ManipulationTest, StandRewardsKeepEachTasksUprightShaping) {
  // stand_reward = standing tol(zz, [bound, inf), margin, linear, 0): door.py margin 0.9,
  // package.py bound 0.8, basketball.py and cabinet.py the default of
  // docs/humanoid_bench.md §9 (0.9, 1.9).
  const struct {
    const char* id;
    double bound, margin;
  } tasks[] = {{"h1hand-door-v0", 0.9, 0.9},
               {"h1hand-package-v0", 0.8, 1.9},
               {"h1hand-basketball-v0", 0.9, 1.9},
               {"h1hand-cabinet-v0", 0.9, 1.9}};
  for (const auto& t : tasks) {
    Use(t.id);
    State s = Still();
    Fall(s, 1.0);
    const auto& r = Eval(s);
    const double zz = env_->data().xmat[9 * Id(mjOBJ_BODY, "torso_link") + 8];
    const double standing = Gauss((1.65 - Site("head", 2)) / 0.4125);
    EXPECT_NEAR(Term(r, "stand_reward"), standing * std::max(0.0, 1 - (t.bound - zz) / t.margin),
                kEps)
        << t.id;
  }
}

TEST_F(ManipulationTest, DoorHatchIsWeightlessThroughEmulatedGravityCompensation) {
  Use("h1hand-door-v0");
  const int hatch = Id(mjOBJ_BODY, "door_hatch");
  EXPECT_NEAR(env_->model().body_mass[hatch], 2.1614, 1e-3);  // docs/humanoid_bench.md §5
  EXPECT_DOUBLE_EQ(env_->data().xfrc_applied[6 * hatch + 2], env_->model().body_mass[hatch] * 9.81);
  env_->Reset(1);  // re-applied after the reset zeroed it
  EXPECT_DOUBLE_EQ(env_->data().xfrc_applied[6 * hatch + 2], env_->model().body_mass[hatch] * 9.81);
}

TEST_F(ManipulationTest, PushPaysTheBoxAtTheGoalAndEnds) {
  Use("h1hand-push-v0");
  const auto obs = env_->Reset(5);
  // Observation: robot qpos (76), robot qvel (75), left hand (3), goal (3), box (3), box vel (3).
  ASSERT_EQ(obs.size(), 163u);
  const double gx = obs[154], gy = obs[155], gz = obs[156];
  EXPECT_GE(gx, 0.7);
  EXPECT_LE(gx, 1.0);  // push.py reset_model: U(0.7, 1.0) x U(-0.5, 0.5) x {1}
  EXPECT_GE(gy, -0.5);
  EXPECT_LE(gy, 0.5);
  EXPECT_EQ(gz, 1.0f);
  State s = Still();
  const int box = Qpos("free_object");
  s.qpos[box] = gx, s.qpos[box + 1] = gy, s.qpos[box + 2] = gz;
  s.qvel[Qvel("free_object")] = 0.25;
  auto r = Eval(s);
  const double hand =
      Norm(Site("left_hand", 0) - gx, Site("left_hand", 1) - gy, Site("left_hand", 2) - gz);
  EXPECT_NEAR(Term(r, "target_dist"), 0, 1e-6);  // the goal is read back from float32
  EXPECT_NEAR(Term(r, "hand_dist"), hand, 1e-6);
  EXPECT_EQ(Term(r, "reward_success"), 1000);
  EXPECT_NEAR(r.reward, -0.1 * hand + 1000, 1e-6);
  EXPECT_TRUE(r.terminated);
  EXPECT_FLOAT_EQ(r.obs[157], static_cast<float>(gx));
  EXPECT_EQ(r.obs[160], 0.25f);  // box linear velocity x
  EXPECT_FLOAT_EQ(r.obs[151], static_cast<float>(Site("left_hand", 0)));

  s.qpos[box] = gx + 0.3;  // 0.3 m from the goal: -0.1 hand - 0.3, no success
  r = Eval(s);
  const double hand2 =
      Norm(Site("left_hand", 0) - gx - 0.3, Site("left_hand", 1) - gy, Site("left_hand", 2) - gz);
  EXPECT_NEAR(r.reward, -0.1 * hand2 - 0.3, 1e-6);
  EXPECT_FALSE(r.terminated);
}

TEST_F(ManipulationTest, PushStartsWithTheWristsTurnedAndTheGoalFromTheSeed) {
  Use("h1hand-push-v0");
  const mjModel& m = env_->model();
  // Kept quirk: push.py's keyframe sets qpos 22 and 47 to 1.57, the left wrist yaw and, meant as
  // the right wrist yaw (51 on h1hand), the right shoulder pitch.
  EXPECT_EQ(m.key_qpos[Qpos("left_wrist_yaw")], 1.57);
  EXPECT_EQ(m.key_qpos[Qpos("right_shoulder_pitch")], 1.57);
  EXPECT_EQ(m.key_qpos[Qpos("right_wrist_yaw")], 0);
  const auto a = env_->Reset(1);
  const float ax = a[154];
  EXPECT_EQ(env_->Reset(1)[154], ax);
  EXPECT_NE(env_->Reset(2)[154], ax);
}

TEST_F(ManipulationTest, PackagePaysThePackageAtItsDestination) {
  Use("h1hand-package-v0");
  env_->Reset(3);
  const double dx = Site("destination_loc", 0), dy = Site("destination_loc", 1),
               dz = Site("destination_loc", 2);
  State s = Still();
  const int p = Qpos("free_package");
  s.qpos[p] = dx, s.qpos[p + 1] = dy, s.qpos[p + 2] = dz;
  auto r = Eval(s);
  auto hand = [&](const char* site) {
    return Norm(Site(site, 0) - dx, Site(site, 1) - dy, Site(site, 2) - dz);
  };
  const double hands = hand("left_hand") + hand("right_hand");
  // package.py: stand_reward small_control - 3 dist - 0.1 hands + min(z, 1) + 1000 [dist < 0.1].
  EXPECT_NEAR(Term(r, "dist_package_destination"), 0, kEps);
  EXPECT_NEAR(Term(r, "package_height"), 0.35, kEps);
  EXPECT_EQ(Term(r, "success"), 1);
  EXPECT_NEAR(r.reward, 1 - 0.1 * hands + 0.35 + 1000, kEps);
  EXPECT_TRUE(r.terminated);
  // Observation: destination, package qpos and qvel, hands after the robot state.
  ASSERT_EQ(r.obs.size(), 173u);
  EXPECT_FLOAT_EQ(r.obs[151], static_cast<float>(dx));
  EXPECT_FLOAT_EQ(r.obs[154], static_cast<float>(dx));
  EXPECT_FLOAT_EQ(r.obs[167], static_cast<float>(Site("left_hand", 0)));
  EXPECT_FLOAT_EQ(r.obs[170], static_cast<float>(Site("right_hand", 0)));

  s.qpos[p] = dx + 2, s.qpos[p + 2] = 1.4;  // 2 m off, lifted 1.4 m: height counts up to 1
  r = Eval(s);
  EXPECT_NEAR(Term(r, "dist_package_destination"), Norm(2, 0, 1.4 - dz), kEps);
  EXPECT_NEAR(Term(r, "package_height"), 1.0, kEps);
  EXPECT_FALSE(r.terminated);
}

TEST_F(ManipulationTest, PackageDrawsPackageAndDestinationFromTheSeed) {
  Use("h1hand-package-v0");
  const int body = Id(mjOBJ_BODY, "package_destination");
  std::vector<double> xs;
  for (uint64_t seed : {1, 2, 3}) {
    env_->Reset(seed);
    const mjtNum* pos = env_->model().body_pos + 3 * body;
    EXPECT_LE(std::abs(pos[0]), 2.0);  // package.py: model.body_pos[-1] = (U(-2,2), U(-2,2), 0)
    EXPECT_LE(std::abs(pos[1]), 2.0);
    EXPECT_EQ(pos[2], 0.0);
    EXPECT_NEAR(Site("destination_loc", 0), pos[0], kEps);  // the first obs sees it (fixed quirk)
    const int p = Qpos("free_package");
    EXPECT_LE(std::abs(env_->qpos()[p]), 2.0);
    EXPECT_EQ(env_->qpos()[p + 2], 0.35);
    xs.push_back(pos[0]);
  }
  EXPECT_NE(xs[0], xs[1]);
  env_->Reset(1);
  EXPECT_EQ(env_->model().body_pos[3 * body], xs[0]);
}

TEST_F(ManipulationTest, BasketballPaysTheBallInTheHoop) {
  Use("h1hand-basketball-v0");
  State s = Still();
  const int ball = Qpos("free_basketball");
  const double hx = Site("hoop_center", 0), hy = Site("hoop_center", 1),
               hz = Site("hoop_center", 2);
  s.qpos[ball] = hx, s.qpos[ball + 1] = hy, s.qpos[ball + 2] = hz;
  const auto& r = Eval(s);
  auto hand = [&](const char* site) {
    return Norm(Site(site, 0) - hx, Site(site, 1) - hy, Site(site, 2) - hz);
  };
  const double far = std::max(hand("left_hand"), hand("right_hand"));
  const double proximity = Gauss(far - 0.2);  // tol(max hand distance, [0, 0.2], 1)
  // basketball.py, still catching: 0.5 stand_reward small_control + 0.5 proximity, +1000.
  EXPECT_EQ(Term(r, "success_subtasks"), 0);
  EXPECT_NEAR(Term(r, "reward_ball_success"), 1.0, kEps);
  EXPECT_NEAR(r.reward, 0.5 + 0.5 * proximity + 1000, kEps);
  EXPECT_EQ(Term(r, "success"), 1);
  EXPECT_TRUE(r.terminated);
}

TEST_F(ManipulationTest, BasketballThrowsAfterTheBallsFirstContactEvenWithTheFloor) {
  Use("h1hand-basketball-v0");
  State s = Still();
  const int ball = Qpos("free_basketball");
  s.qpos[ball] = 1.0, s.qpos[ball + 1] = 0.0, s.qpos[ball + 2] = 0.11;  // r 0.1193: on the floor
  auto r = Eval(s);
  // Kept quirk (docs/humanoid_bench.md §13): any contact of basketball_collision switches to
  // throwing.
  EXPECT_EQ(Term(r, "success_subtasks"), 1);
  const double hoop =
      Norm(1.0 - Site("hoop_center", 0), -Site("hoop_center", 1), 0.11 - Site("hoop_center", 2));
  EXPECT_NEAR(Term(r, "reward_ball_success"), Linear(hoop / 7, 0.1), kEps);
  EXPECT_NEAR(r.reward,
              0.15 + 0.05 * Term(r, "reward_hand_proximity") + 0.8 * Linear(hoop / 7, 0.1), kEps);
  EXPECT_TRUE(r.terminated);  // ball below 0.5 m
  s.qpos[ball + 2] = 1.5;     // back in the air: still throwing
  r = Eval(s);
  EXPECT_EQ(Term(r, "success_subtasks"), 1);
  EXPECT_FALSE(r.terminated);
  env_->Reset(0);  // a new episode catches again
  EXPECT_EQ(Term(Eval(s), "success_subtasks"), 0);
}

TEST_F(ManipulationTest, BasketballThrowsTheBallAtTheRobotFromTheSeed) {
  Use("h1hand-basketball-v0");
  const int q = Qpos("free_basketball"), v = Qvel("free_basketball");
  for (uint64_t seed : {1, 2, 3, 4}) {
    env_->Reset(seed);
    const double x = env_->qpos()[q], y = env_->qpos()[q + 1];
    // basketball.py reset_model: 1.5 m out at angle |a| <= 1.45, 7.5 m/s towards the origin,
    // 0.3924 m above the left hand site.
    EXPECT_NEAR(std::hypot(x, y), 1.5, kEps);
    EXPECT_LE(std::abs(std::atan2(y, x)), 1.45);
    EXPECT_NEAR(env_->qvel()[v], -5 * x, kEps);
    EXPECT_NEAR(env_->qvel()[v + 1], -5 * y, kEps);
    EXPECT_NEAR(env_->qpos()[q + 2], Site("left_hand", 2) + 0.3924, kEps);
  }
}

TEST_F(ManipulationTest, CabinetWalksThroughItsSubtasksAndEndsBeforePayingTheFifth) {
  Use("h1hand-cabinet-v0");
  State s = Still();
  // (1) Sliding door: |q / 0.4|; 0.2 stand_reward small_control + 0.8 r.
  s.qpos[Qpos("pull_door_slide")] = -0.2;
  auto r = Eval(s);
  EXPECT_NEAR(Term(r, "door_openness_reward"), 0.5, kEps);
  EXPECT_NEAR(r.reward, 0.2 + 0.8 * 0.5, kEps);
  EXPECT_EQ(Term(r, "success_subtasks"), 0);
  s.qpos[Qpos("pull_door_slide")] = -0.39;  // 0.975 > 0.95: done, +100
  r = Eval(s);
  EXPECT_NEAR(r.reward, 0.2 + 0.8 * 0.975 + 100, kEps);
  EXPECT_EQ(Term(r, "success_subtasks"), 1);
  // (2) Drawer: |q / 0.45|.
  r = Eval(s);
  EXPECT_NEAR(r.reward, 0.2, kEps);
  s.qpos[Qpos("drawer_slide")] = 0.45;
  r = Eval(s);
  EXPECT_NEAR(r.reward, 0.2 + 0.8 + 200, kEps);
  EXPECT_EQ(Term(r, "success_subtasks"), 2);
  // (3) drawer_cube still in the drawer (z 0.58): horizontal 1, vertical 1 - (0.21 / 0.3) 0.9.
  r = Eval(s);
  const double vertical = Linear((0.94 - 0.15 - 0.58) / 0.3, 0.1);
  EXPECT_NEAR(Term(r, "drawer_cube_proximity_reward"), 0.3 + 0.7 * vertical, kEps);
  EXPECT_NEAR(r.reward, 0.2 + 0.8 * 0.5 * (0.3 + 0.7 * vertical), kEps);
  const int cube = Qpos("free_drawer_cube");
  s.qpos[cube + 2] = 0.94;                 // in the middle shelf
  s.qpos[Qpos("left_door_hinge")] = -1.2;  // either hinged door open: min(1, |q|)
  r = Eval(s);
  EXPECT_NEAR(r.reward, 0.2 + 0.8 + 300, kEps);
  EXPECT_EQ(Term(r, "success_subtasks"), 3);
  // (4) lateral_cabinet_cube into the top shelf (z 1.54) behind the pull-up door.
  const int lateral = Qpos("free_lateral_cabinet_cube");
  s.qpos[lateral + 2] = 1.54;
  s.qpos[Qpos("pullup_door_hinge")] = 0.5;
  r = Eval(s);
  EXPECT_NEAR(Term(r, "secondary_door_openness_reward"), 1.0, kEps);
  EXPECT_NEAR(r.reward, 0.2 + 0.8 * (0.5 * 1.0 + 0.5 * 0.5) + 400, kEps);
  EXPECT_EQ(Term(r, "success_subtasks"), 4);
  EXPECT_EQ(Term(r, "success"), 1);
  // Kept quirk: subtask 5 (1000 per step) is reached in the step that ends the episode.
  EXPECT_TRUE(r.terminated);
  env_->Reset(0);
  EXPECT_EQ(Term(Eval(Still()), "success_subtasks"), 0);
}

class TruckTest : public ManipulationTest {
 protected:
  void SetUp() override {
    Use("h1hand-truck-v0");
    s_ = Still();
    first_ = Eval(s_);  // the first reward of the episode records the packages' heights
  }
  void Place(const char* package, double x, double y, double z) {
    const int q = Qpos((std::string("free_") + package).c_str());
    s_.qpos[q] = x, s_.qpos[q + 1] = y, s_.qpos[q + 2] = z;
  }
  void Lift(const char* package, double dz) {
    s_.qpos[Qpos((std::string("free_") + package).c_str()) + 2] += dz;
  }
  double Counts(const StepResult& r) {
    return 100 * Term(r, "packages_on_truck") + 10 * Term(r, "packages_picked_up") +
           Term(r, "packages_on_table");
  }
  State s_;
  StepResult first_;
};

TEST_F(TruckTest, PaysUprightnessAndTheWayToTheNearestPackage) {
  double nearest = 1e9;
  for (const char* p : {"package_a", "package_b", "package_c", "package_d", "package_e"}) {
    nearest = std::min(
        nearest, Norm(Body(p, 0) - s_.qpos[0], Body(p, 1) - s_.qpos[1], Body(p, 2) - s_.qpos[2]));
  }
  // truck.py: upright (1 + tol(nearest, [0, 0.2], 4, linear, 0)); nothing picked yet.
  const double truck = 1 - (nearest - 0.2) / 4;
  EXPECT_NEAR(Term(first_, "reward_robot_package_truck"), truck, kEps);
  EXPECT_NEAR(first_.reward, 1 + truck, kEps);
  EXPECT_EQ(Counts(first_), 500);
}

TEST_F(TruckTest, PicksUpPlacesAndRemovesWithEventBonuses) {
  Lift("package_d", 0.2);  // 0.1 m above its start: picked up, +100
  auto r = Eval(s_);
  EXPECT_EQ(Term(r, "event_reward"), 100);
  EXPECT_EQ(Counts(r), 410);
  const double to_table =
      Norm(Body("package_d", 0) - 2, Body("package_d", 1) + 1.7, Body("package_d", 2) - 0.45);
  EXPECT_NEAR(Term(r, "reward_package_table"), std::max(0.0, 1 - (to_table - 0.2) / 4), kEps);
  Place("package_d", 2.0, -1.7, 1.2);  // on the table: +100
  r = Eval(s_);
  EXPECT_EQ(Term(r, "event_reward"), 100);
  EXPECT_EQ(Counts(r), 401);
  Place("package_d", 3.0, -1.7, 1.2);  // off it again: -100
  r = Eval(s_);
  EXPECT_EQ(Term(r, "event_reward"), -100);
  EXPECT_EQ(Counts(r), 410);
}

TEST_F(TruckTest, SkipsThePackageAfterOneThatMovesInTheSameStepAndPaysAllFiveOnTheTable) {
  // Kept quirk (docs/humanoid_bench.md §13): truck.py removes from the list it iterates, so of five
  // packages lifted at once a, c, e move now, b next step, d the step after.
  for (const char* p : {"package_a", "package_b", "package_c", "package_d", "package_e"}) {
    Lift(p, 0.5);
  }
  const double picked[] = {300, 100, 100};
  const double counts[] = {230, 140, 50};
  for (int k = 0; k < 3; ++k) {
    const auto& r = Eval(s_);
    EXPECT_EQ(Term(r, "event_reward"), picked[k]) << k;
    EXPECT_EQ(Counts(r), counts[k]) << k;
  }
  for (const char* p : {"package_a", "package_b", "package_c", "package_d", "package_e"}) {
    Place(p, 2.0, -1.7, 1.3);
  }
  // Picked list a, c, e, b, d: a, e, d land now; then c; then b, and all five end the episode.
  auto r = Eval(s_);
  EXPECT_EQ(Counts(r), 23);
  EXPECT_FALSE(r.terminated);
  r = Eval(s_);
  EXPECT_EQ(Counts(r), 14);
  r = Eval(s_);
  EXPECT_EQ(Counts(r), 5);
  EXPECT_EQ(Term(r, "success"), 1);
  const double table = Term(r, "reward_package_table");
  EXPECT_EQ(table, 0);  // nothing left picked up
  EXPECT_NEAR(r.reward,
              100 + Term(r, "upright") * (1 + Term(r, "reward_robot_package_truck")) + 1000, kEps);
  EXPECT_TRUE(r.terminated);
}

TEST_F(TruckTest, BookkeepingStartsAfreshEveryEpisode) {
  Lift("package_a", 0.5);
  EXPECT_EQ(Counts(Eval(s_)), 410);
  // Fixed quirk (docs/humanoid_bench.md §13): the reference keeps these lists across episodes;
  // here Reset clears them.
  env_->Reset(1);
  EXPECT_EQ(Counts(Eval(Still())), 500);
}

TEST_F(ManipulationTest, HighbarPaysAHandstandOnTheBarAndEndsWhenTheHeadDrops) {
  Use("h1strong-highbar_hard-v0");
  State s = Still();
  auto r = Eval(s);
  // highbar.py hanging below the bar: tol(-zz = -1, [0.9, inf), 1.9, linear, 0) = 0; feet ~0.7 m
  // up: (1 + 0) / 2.
  EXPECT_NEAR(Term(r, "upright_reward"), 0.0, kEps);
  EXPECT_NEAR(Term(r, "feet_reward"), 0.5, kEps);
  EXPECT_EQ(r.reward, 0);
  // The keyframe's thumbs are beyond their ranges (THJ4 1.35 > 1.22, THJ3 0.27 > 0.209), so those
  // servos, with targets clamped to the range, push even at rest: small_control is just below 1.
  double sum = 0;
  for (int a = 0; a < env_->model().nu; ++a) {
    const double f = env_->data().actuator_force[a] / 10;
    sum += std::max(0.0, 1 - f * f);
  }
  const double small_control = (4 + sum / env_->model().nu) / 5;
  EXPECT_LT(small_control, 1.0);
  EXPECT_NEAR(Term(r, "small_control"), small_control, kEps);
  EXPECT_FALSE(r.terminated);  // head ~2.3 m
  // Upside down (180 degrees about x) with the pelvis 4 m up.
  s.qpos[2] = 4.0;
  s.qpos[3] = 0, s.qpos[4] = 1, s.qpos[5] = 0, s.qpos[6] = 0;
  r = Eval(s);
  const double feet = (Site("left_foot", 2) + Site("right_foot", 2)) / 2;
  const double feet_reward = (1 + (feet >= 4.8 ? 1 : std::max(0.0, 1 - (4.8 - feet) / 2))) / 2;
  EXPECT_NEAR(Term(r, "upright_reward"), 1.0, kEps);
  EXPECT_NEAR(Term(r, "feet_reward"), feet_reward, kEps);
  EXPECT_NEAR(r.reward, feet_reward * small_control, kEps);
  s = Still();
  s.qpos[2] = 1.2;  // head below 2 m
  EXPECT_TRUE(Eval(s).terminated);
}

TEST_F(ManipulationTest, HighbarStartsExactlyAtItsKeyframeGraspWithoutNoise) {
  Use("h1strong-highbar_hard-v0");
  const mjModel& m = env_->model();
  for (uint64_t seed : {1, 2}) {
    env_->Reset(seed);
    // Fixed quirk: the reference adds noise to the first episode only.
    for (int i = 0; i < m.nq; ++i) EXPECT_EQ(env_->qpos()[i], m.key_qpos[i]) << i;
    for (int i = 0; i < m.nu; ++i) EXPECT_EQ(env_->data().ctrl[i], m.key_ctrl[i]) << i;
  }
}

}  // namespace
}  // namespace flam::sim
