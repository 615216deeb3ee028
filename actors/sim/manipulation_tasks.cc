#include "actors/sim/manipulation_tasks.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "actors/sim/humanoid.h"
#include "actors/sim/humanoid_task.h"
#include "actors/sim/mujoco_util.h"
#include "actors/sim/tolerance.h"

namespace flam::sim {
namespace {

double Distance(const mjtNum* a, const mjtNum* b) {
  const double dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2];
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

int JointQposAdr(const mjModel& m, const char* joint) {
  return m.jnt_qposadr[RequireId(m, mjOBJ_JOINT, joint, "joint")];
}

int JointDofAdr(const mjModel& m, const char* joint) {
  return m.jnt_dofadr[RequireId(m, mjOBJ_JOINT, joint, "joint")];
}

// Writes n doubles as floats and returns the position after them.
float* Put(float* o, const mjtNum* x, int n) {
  for (int i = 0; i < n; ++i) *o++ = static_cast<float>(x[i]);
  return o;
}

// The robot's own qpos and qvel (the pelvis subtree's joints, which come first): HB's
// qpos[:robot.dof], qvel[:robot.dof - 1].
float* PutRobotState(const HumanoidView& v, const mjData& d, float* o) {
  o = Put(o, d.qpos, v.robot_nq());
  return Put(o, d.qvel, v.robot_nv());
}

// Door (door.py): open a sprung door, using its hatch, and walk through.
//   0.1 stand_reward small_control + 0.45 min(1, q_d |q_d|) + 0.05 hatch_open + 0.05 hand_hatch
//   + 0.35 passage. The stand reward's upright margin is 0.9 (not 1.9).
class DoorTask : public HumanoidTask {
 public:
  DoorTask()
      : HumanoidTask(
            {"stand_reward", "small_control", "door_openness_reward", "door_hatch_openness_reward",
             "hand_hatch_proximity_reward", "passage_reward"},
            "door") {}

  void Bind(const mjModel& m) override {
    HumanoidTask::Bind(m);
    door_ = JointQposAdr(m, "door_hinge");
    hatch_ = JointQposAdr(m, "door_hatch_hinge");
    hatch_body_ = RequireId(m, mjOBJ_BODY, "door_hatch", "body");
  }

  double Reward(const mjModel& m, const mjData& d, std::span<double> t) override {
    const double stand_reward = standing_(view().HeadHeight(d)) * upright_(view().TorsoUpright(d));
    const double small_control = small_control_(m, d);
    const double q = d.qpos[door_];
    const double door_open = std::min(1.0, q * std::abs(q));
    const double hatch_open = hatch_open_(d.qpos[hatch_]);
    const mjtNum* hatch = d.xpos + 3 * hatch_body_;
    const double hand =
        std::min(Distance(hatch, view().LeftHandPos(d)), Distance(hatch, view().RightHandPos(d)));
    const double proximity = proximity_(hand);
    const double passage = passage_(view().ImuPos(d)[0]);
    t[0] = stand_reward, t[1] = small_control, t[2] = door_open, t[3] = hatch_open;
    t[4] = proximity, t[5] = passage;
    return 0.1 * stand_reward * small_control + 0.45 * door_open + 0.05 * hatch_open +
           0.05 * proximity + 0.35 * passage;
  }

  bool Terminated(const mjModel& m, const mjData& d) const override { return d.qpos[2] < 0.58; }

 private:
  int door_ = -1, hatch_ = -1, hatch_body_ = -1;
  Tolerance standing_{hb::Standing()};
  Tolerance upright_{hb::Upright(0.9, 0.9)};
  Tolerance hatch_open_{{0.75, 2, 0.75, Sigmoid::kLinear}};
  Tolerance proximity_{{0, 0.25, 1, Sigmoid::kLinear}};
  Tolerance passage_{{1.2, kInf, 1, Sigmoid::kLinear, 0}};
};

// Push (push.py): push the box on the table to a goal drawn at reset; 500 steps.
//   -0.1 |left_hand - box| - |box - goal| + 1000 [|box - goal| < 0.05]; ends on success.
// Observation: robot qpos, robot qvel, left hand site, goal, box position, box linear velocity.
class PushTask : public HumanoidTask {
 public:
  PushTask() : HumanoidTask({"target_dist", "hand_dist", "reward_success"}, "push") {}

  void Bind(const mjModel& m) override {
    HumanoidTask::Bind(m);
    box_q_ = JointQposAdr(m, "free_object");
    box_v_ = JointDofAdr(m, "free_object");
  }

  int ObsDim(const mjModel& m) const override {
    const HumanoidView v(m);
    return v.robot_nq() + v.robot_nv() + 12;
  }
  void Reset(const mjModel& m, mjData& d, Rng& rng) override {
    goal_[0] = rng.Uniform(0.7, 1.0);
    goal_[1] = rng.Uniform(-0.5, 0.5);
    goal_[2] = 1.0;
  }

  void Observe(const mjModel& m, const mjData& d, std::span<float> obs) const override {
    float* o = PutRobotState(view(), d, obs.data());
    o = Put(o, view().LeftHandPos(d), 3);
    o = Put(o, goal_, 3);
    o = Put(o, d.qpos + box_q_, 3);
    Put(o, d.qvel + box_v_, 3);
  }

  double Reward(const mjModel& m, const mjData& d, std::span<double> t) override {
    const mjtNum* box = d.qpos + box_q_;
    const double target = Distance(box, goal_);
    const double hand = Distance(view().LeftHandPos(d), box);
    const double success = target < kSuccessDistance ? 1000 : 0;
    t[0] = target, t[1] = hand, t[2] = success;
    return -0.1 * hand - target + success;
  }

  bool Terminated(const mjModel& m, const mjData& d) const override {
    return Distance(d.qpos + box_q_, goal_) < kSuccessDistance;
  }

 private:
  static constexpr double kSuccessDistance = 0.05;
  int box_q_ = -1, box_v_ = -1;
  mjtNum goal_[3] = {1.0, 0.0, 1.0};
};

// Package (package.py): carry the package to a destination drawn at reset.
//   stand_reward(upright bound 0.8) small_control - 3 |pkg - dest| - 0.1 (|lh - pkg| + |rh - pkg|)
//   + min(pkg_z, 1) + 1000 [|pkg - dest| < 0.1]; ends on success.
// Observation: robot qpos, robot qvel, destination, package qpos (7), package qvel (6), both hands.
class PackageTask : public HumanoidTask {
 public:
  PackageTask()
      : HumanoidTask(
            {"stand_reward", "small_control", "dist_package_destination", "dist_hand_package_right",
             "dist_hand_package_left", "package_height", "success"},
            "package") {}

  void Bind(const mjModel& m) override {
    HumanoidTask::Bind(m);
    package_q_ = JointQposAdr(m, "free_package");
    package_v_ = JointDofAdr(m, "free_package");
    destination_ = RequireId(m, mjOBJ_SITE, "destination_loc", "site");
    destination_body_ = RequireId(m, mjOBJ_BODY, "package_destination", "body");
  }

  int ObsDim(const mjModel& m) const override {
    const HumanoidView v(m);
    return v.robot_nq() + v.robot_nv() + 3 + 7 + 6 + 3 + 3;
  }

  void Reset(const mjModel& m, mjData& d, Rng& rng) override {
    // Package.reset_model: the package's x, y (noise replaced) and height 0.35 m.
    d.qpos[package_q_] = rng.Uniform(-2, 2);
    d.qpos[package_q_ + 1] = rng.Uniform(-2, 2);
    d.qpos[package_q_ + 2] = 0.35;
  }

  void ResetModel(mjModel& m, Rng& rng) override {
    // model.body_pos[-1] = (U(-2, 2), U(-2, 2), 0): the destination body moves.
    const double x = rng.Uniform(-2, 2);
    const double y = rng.Uniform(-2, 2);
    m.body_pos[3 * destination_body_] = x;
    m.body_pos[3 * destination_body_ + 1] = y;
    m.body_pos[3 * destination_body_ + 2] = 0;
  }

  void Observe(const mjModel& m, const mjData& d, std::span<float> obs) const override {
    float* o = PutRobotState(view(), d, obs.data());
    o = Put(o, d.site_xpos + 3 * destination_, 3);
    o = Put(o, d.qpos + package_q_, 7);
    o = Put(o, d.qvel + package_v_, 6);
    o = Put(o, view().LeftHandPos(d), 3);
    Put(o, view().RightHandPos(d), 3);
  }

  double Reward(const mjModel& m, const mjData& d, std::span<double> t) override {
    const double stand_reward = standing_(view().HeadHeight(d)) * upright_(view().TorsoUpright(d));
    const double small_control = small_control_(m, d);
    const mjtNum* package = d.qpos + package_q_;
    const double dist = Distance(package, d.site_xpos + 3 * destination_);
    const double right = Distance(view().RightHandPos(d), package);
    const double left = Distance(view().LeftHandPos(d), package);
    const double height = std::min(package[2], 1.0);
    const double success = dist < kSuccessDistance ? 1 : 0;
    t[0] = stand_reward, t[1] = small_control, t[2] = dist, t[3] = right, t[4] = left;
    t[5] = height, t[6] = success;
    return stand_reward * small_control - 3 * dist - 0.1 * (left + right) + height + 1000 * success;
  }

  bool Terminated(const mjModel& m, const mjData& d) const override {
    return Distance(d.qpos + package_q_, d.site_xpos + 3 * destination_) < kSuccessDistance;
  }

 private:
  static constexpr double kSuccessDistance = 0.1;
  int package_q_ = -1, package_v_ = -1, destination_ = -1, destination_body_ = -1;
  Tolerance standing_{hb::Standing()};
  Tolerance upright_{hb::Upright(0.8)};
};

// Basketball (basketball.py): catch the ball thrown at the robot, then throw it into the hoop;
// 500 steps. Catch: 0.5 stand_reward small_control + 0.5 proximity. From the ball's first contact
// with anything (the floor included) on, throw: 0.15 stand_reward small_control + 0.05 proximity +
// 0.8 tol(|ball - hoop|, 0, margin 7, linear). +1000 within 5 cm of the hoop centre.
class BasketballTask : public HumanoidTask {
 public:
  BasketballTask()
      : HumanoidTask({"reward_hand_proximity", "reward_ball_success", "stand_reward",
                      "small_control", "success_subtasks", "success"},
                     "basketball") {}

  void Bind(const mjModel& m) override {
    HumanoidTask::Bind(m);
    ball_ = RequireId(m, mjOBJ_BODY, "basketball", "body");
    ball_geom_ = RequireId(m, mjOBJ_GEOM, "basketball_collision", "geom");
    ball_q_ = JointQposAdr(m, "free_basketball");
    ball_v_ = JointDofAdr(m, "free_basketball");
    hoop_ = RequireId(m, mjOBJ_SITE, "hoop_center", "site");
  }

  void Reset(const mjModel& m, mjData& d, Rng& rng) override {
    // Basketball.reset_model: angle U(0, 1) * 1.45 * (+-1); the ball 1.5 m away at that angle,
    // 0.3924 m above the left hand site, flying at the robot at 7.5 m/s.
    const double magnitude = rng.Uniform01() * 1.45;
    const double angle = rng.Uniform01() < 0.5 ? magnitude : -magnitude;
    d.qvel[ball_v_] = -7.5 * std::cos(angle);
    d.qvel[ball_v_ + 1] = -7.5 * std::sin(angle);
    d.qpos[ball_q_] = 1.5 * std::cos(angle);
    d.qpos[ball_q_ + 1] = 1.5 * std::sin(angle);
    d.qpos[ball_q_ + 2] = 0.3924 + view().LeftHandPos(d)[2];
    throwing_ = false;
  }

  double Reward(const mjModel& m, const mjData& d, std::span<double> t) override {
    const double stand_reward = standing_(view().HeadHeight(d)) * upright_(view().TorsoUpright(d));
    const double small_control = small_control_(m, d);
    const mjtNum* ball = d.xpos + 3 * ball_;
    const double proximity = proximity_(
        std::max(Distance(view().LeftHandPos(d), ball), Distance(view().RightHandPos(d), ball)));
    const double hoop = Distance(ball, d.site_xpos + 3 * hoop_);
    const double ball_success = ball_success_(hoop);
    if (!throwing_) {
      throwing_ =
          AnyContact(d, [&](int g1, int g2) { return g1 == ball_geom_ || g2 == ball_geom_; });
    }
    double reward =
        throwing_ ? 0.15 * stand_reward * small_control + 0.05 * proximity + 0.8 * ball_success
                  : 0.5 * stand_reward * small_control + 0.5 * proximity;
    const bool success = hoop < kSuccessDistance;
    if (success) reward += 1000;
    t[0] = proximity, t[1] = ball_success, t[2] = stand_reward, t[3] = small_control;
    t[4] = throwing_ ? 1 : 0, t[5] = success ? 1 : 0;
    return reward;
  }

  bool Terminated(const mjModel& m, const mjData& d) const override {
    return d.qpos[ball_q_ + 2] < 0.5 || d.qpos[2] < 0.5 ||
           Distance(d.xpos + 3 * ball_, d.site_xpos + 3 * hoop_) < kSuccessDistance;
  }

 private:
  static constexpr double kSuccessDistance = 0.05;
  int ball_ = -1, ball_geom_ = -1, ball_q_ = -1, ball_v_ = -1, hoop_ = -1;
  bool throwing_ = false;
  Tolerance standing_{hb::Standing()};
  Tolerance upright_{hb::Upright()};
  Tolerance proximity_{{0, 0.2, 1}};
  Tolerance ball_success_{{0, 0, 7, Sigmoid::kLinear}};
};

// Cabinet (cabinet.py): five subtasks in turn, each paying 0.2 stand_reward small_control + 0.8 r_k
// and 100 k on completion: (1) slide the sliding door open, (2) pull the drawer out, (3) put the
// drawer's cube into the middle shelf behind the hinged doors, (4) put the middle shelf's cube into
// the top shelf behind the pull-up door, (5) r_5 = 1000 per step, never paid: the episode ends in
// the step that completes subtask 4 (kept as in the reference).
class CabinetTask : public HumanoidTask {
 public:
  CabinetTask()
      : HumanoidTask({"stand_reward", "small_control", "success_subtasks", "success",
                      "subtask_reward", "door_openness_reward", "drawer_cube_proximity_reward",
                      "secondary_door_openness_reward"},
                     "cabinet") {}

  void Bind(const mjModel& m) override {
    HumanoidTask::Bind(m);
    drawer_ = JointQposAdr(m, "drawer_slide");
    left_door_ = JointQposAdr(m, "left_door_hinge");
    right_door_ = JointQposAdr(m, "right_door_hinge");
    pull_door_ = JointQposAdr(m, "pull_door_slide");
    pullup_door_ = JointQposAdr(m, "pullup_door_hinge");
    drawer_cube_ = RequireId(m, mjOBJ_BODY, "drawer_cube", "body");
    lateral_cube_ = RequireId(m, mjOBJ_BODY, "lateral_cabinet_cube", "body");
  }

  void Reset(const mjModel& m, mjData& d, Rng& rng) override { subtask_ = 1; }

  double Reward(const mjModel& m, const mjData& d, std::span<double> t) override {
    const double stand_reward = standing_(view().HeadHeight(d)) * upright_(view().TorsoUpright(d));
    const double small_control = small_control_(m, d);
    double r = 0, door_open = 0, cube_proximity = 0, secondary = 0;
    bool complete = false;
    const double hinged_open = std::max(std::min(1.0, std::abs(d.qpos[left_door_])),
                                        std::min(1.0, std::abs(d.qpos[right_door_])));
    switch (subtask_) {
      case 1:  // the sliding door, range [-0.4, 0]
        r = door_open = std::abs(d.qpos[pull_door_] / 0.4);
        complete = r > 0.95;
        break;
      case 2:  // the drawer, range [0, 0.45]
        r = door_open = std::abs(d.qpos[drawer_] / 0.45);
        complete = r > 0.95;
        break;
      case 3: {  // drawer_cube into the middle shelf (centre z 0.94), either hinged door open
        const mjtNum* cube = d.xpos + 3 * drawer_cube_;
        door_open = hinged_open;
        cube_proximity = CubeProximity(cube, 0.94);
        r = 0.5 * cube_proximity + 0.5 * door_open;
        complete = InShelf(cube, 0.94);
        break;
      }
      case 4: {  // lateral_cabinet_cube into the top shelf (centre z 1.54), pull-up door open
        const mjtNum* cube = d.xpos + 3 * lateral_cube_;
        door_open = std::min(1.0, std::abs(d.qpos[pullup_door_]));
        secondary = hinged_open;
        cube_proximity = CubeProximity(cube, 1.54);
        r = 0.5 * cube_proximity + 0.5 * door_open;
        complete = InShelf(cube, 1.54);
        break;
      }
      default:
        r = 1000;
    }
    double reward = subtask_ < 5 ? 0.2 * stand_reward * small_control + 0.8 * r : r;
    if (complete) {
      reward += 100.0 * subtask_;
      ++subtask_;
    }
    t[0] = stand_reward, t[1] = small_control, t[2] = subtask_ - 1, t[3] = subtask_ == 5;
    t[4] = r, t[5] = door_open, t[6] = cube_proximity, t[7] = secondary;
    return reward;
  }

  bool Terminated(const mjModel& m, const mjData& d) const override { return subtask_ == 5; }

 private:
  // 0.3 horizontal + 0.7 vertical, horizontal the mean over x and y (both subtasks 3 and 4).
  double CubeProximity(const mjtNum* cube, double shelf_z) const {
    const double horizontal = (near_x_(cube[0] - 0.9) + near_y_(cube[1])) / 2;
    return 0.3 * horizontal + 0.7 * near_z_(cube[2] - shelf_z);
  }
  static bool InShelf(const mjtNum* cube, double shelf_z) {
    return 0.9 - 0.3 <= cube[0] && cube[0] <= 0.9 + 0.3 && -0.6 <= cube[1] && cube[1] <= 0.6 &&
           shelf_z - 0.15 <= cube[2] && cube[2] <= shelf_z + 0.15;
  }

  int drawer_ = -1, left_door_ = -1, right_door_ = -1, pull_door_ = -1, pullup_door_ = -1;
  int drawer_cube_ = -1, lateral_cube_ = -1;
  int subtask_ = 1;
  Tolerance standing_{hb::Standing()};
  Tolerance upright_{hb::Upright()};
  Tolerance near_x_{{-0.3, 0.3, 0.3, Sigmoid::kLinear}};
  Tolerance near_y_{{-0.6, 0.6, 0.3, Sigmoid::kLinear}};
  Tolerance near_z_{{-0.15, 0.15, 0.3, Sigmoid::kLinear}};
};

// Truck (truck.py): unload the five packages from the truck onto the table.
//   Events: +100 when a package first rises 0.1 m above its height at the episode's first reward,
//   +100 when a picked package lands on the table top region, -100 when it leaves it, +1000 per
//   step with all five on the table (which ends the episode). Shaping: upright (1 + robot-to-
//   nearest-package-on-truck + robot-to-nearest-picked-package + nearest-picked-package-to-table),
//   each tol(distance, [0, 0.2], 4, linear, 0).
class TruckTask : public HumanoidTask {
 public:
  TruckTask()
      : HumanoidTask({"upright", "reward_robot_package_truck", "reward_robot_package_picked_up",
                      "reward_package_table", "packages_on_truck", "packages_picked_up",
                      "packages_on_table", "success", "event_reward"},
                     "truck") {}

  void Bind(const mjModel& m) override {
    HumanoidTask::Bind(m);
    static constexpr const char* kNames[kPackages] = {"package_a", "package_b", "package_c",
                                                      "package_d", "package_e"};
    for (int i = 0; i < kPackages; ++i) packages_[i] = RequireId(m, mjOBJ_BODY, kNames[i], "body");
    table_ = RequireId(m, mjOBJ_BODY, "table", "body");
  }

  void Reset(const mjModel& m, mjData& d, Rng& rng) override {
    on_truck_.clear(), picked_.clear(), on_table_.clear();
    for (int i = 0; i < kPackages; ++i) on_truck_.push_back(i);
    initialised_ = false;
  }

  double Reward(const mjModel& m, const mjData& d, std::span<double> t) override {
    if (!initialised_) {
      for (int i = 0; i < kPackages; ++i) initial_z_[i] = Pos(d, i)[2];
      initialised_ = true;
    }
    double events = 0;
    // The three loops of truck.py, in order, each skipping the package after one it moves.
    events +=
        100 * Move(on_truck_, picked_, [&](int i) { return Pos(d, i)[2] > initial_z_[i] + 0.1; });
    events += 100 * Move(picked_, on_table_, [&](int i) { return OnTable(d, i); });
    events -= 100 * Move(on_table_, picked_, [&](int i) { return !OnTable(d, i); });

    const double upright = upright_(view().TorsoUpright(d));
    const mjtNum* robot = d.qpos;  // free_base position
    const double truck = Nearest(on_truck_, [&](int i) { return Distance(Pos(d, i), robot); });
    const double picked = Nearest(picked_, [&](int i) { return Distance(Pos(d, i), robot); });
    const double table =
        Nearest(picked_, [&](int i) { return Distance(Pos(d, i), d.xpos + 3 * table_); });
    const bool success = on_table_.size() == kPackages;
    const double reward = events + upright * (1 + truck + picked + table) + (success ? 1000 : 0);
    t[0] = upright, t[1] = truck, t[2] = picked, t[3] = table, t[4] = on_truck_.size();
    t[5] = picked_.size(), t[6] = on_table_.size(), t[7] = success ? 1 : 0, t[8] = events;
    return reward;
  }

  bool Terminated(const mjModel& m, const mjData& d) const override {
    return on_table_.size() == kPackages;
  }

 private:
  static constexpr int kPackages = 5;

  // A list of package indices with room for all of them (no allocation while stepping).
  class List {
   public:
    void clear() { n_ = 0; }
    void push_back(int i) { items_[n_++] = i; }
    void erase(size_t k) {
      std::copy(items_.begin() + k + 1, items_.begin() + n_, items_.begin() + k);
      --n_;
    }
    size_t size() const { return n_; }
    int operator[](size_t k) const { return items_[k]; }

   private:
    std::array<int, kPackages> items_{};
    size_t n_ = 0;
  };

  // Python's `for p in from_: if cond(p): to.append(p); from_.remove(p)`: after a removal the
  // iteration index still advances, so the package that slid into the freed place is skipped this
  // step. Returns how many moved.
  template <class Cond>
  static int Move(List& from, List& to, Cond cond) {
    int moved = 0;
    for (size_t k = 0; k < from.size(); ++k) {
      const int i = from[k];
      if (!cond(i)) continue;
      to.push_back(i);
      from.erase(k);
      ++moved;
    }
    return moved;
  }

  // tol(min over the list of dist, [0, 0.2], 4, linear, 0); 0 for an empty list.
  template <class Dist>
  double Nearest(const List& list, Dist dist) const {
    if (list.size() == 0) return 0;
    double best = kInf;
    for (size_t k = 0; k < list.size(); ++k) best = std::min(best, dist(list[k]));
    return proximity_(best);
  }

  const mjtNum* Pos(const mjData& d, int i) const { return d.xpos + 3 * packages_[i]; }

  // upon_table: inside the table top's x, y region (strictly) and above z 0.5.
  bool OnTable(const mjData& d, int i) const {
    const mjtNum* p = Pos(d, i);
    return p[0] < 2.35 && p[1] < -1.35 && p[0] > 1.65 && p[1] > -2.05 && p[2] > 0.5;
  }

  std::array<int, kPackages> packages_{};
  int table_ = -1;
  List on_truck_, picked_, on_table_;
  std::array<double, kPackages> initial_z_{};
  bool initialised_ = false;
  Tolerance upright_{hb::Upright()};
  Tolerance proximity_{{0, 0.2, 4, Sigmoid::kLinear, 0}};
};

// HighBarHard (highbar.py, robot h1strong): from hanging below the bar, swing up into a handstand
// on it. upside_down * (1 + feet_high) / 2 * small_control, upside_down = tol(-zz, [0.9, inf), 1.9,
// linear, 0), feet_high = tol(mean foot z, [4.8, inf), 2, linear, 0). Ends when the head drops
// below 2 m. No reset noise (see the header).
class HighbarTask : public HumanoidTask {
 public:
  HighbarTask()
      : HumanoidTask({"upright_reward", "feet_reward", "small_control"}, "highbar_hard") {}

  double ResetNoise() const override { return 0; }

  double Reward(const mjModel& m, const mjData& d, std::span<double> t) override {
    const double upside_down = upside_down_(-view().TorsoUpright(d));
    const double feet = (1 + feet_((view().LeftFootHeight(d) + view().RightFootHeight(d)) / 2)) / 2;
    const double small_control = small_control_(m, d);
    t[0] = upside_down, t[1] = feet, t[2] = small_control;
    return upside_down * feet * small_control;
  }

  bool Terminated(const mjModel& m, const mjData& d) const override {
    return view().HeadHeight(d) < 2.0;
  }

 private:
  Tolerance upside_down_{hb::Upright()};
  Tolerance feet_{{4.8, kInf, 2, Sigmoid::kLinear, 0}};
};

}  // namespace

std::unique_ptr<Task> MakeManipulationTask(std::string_view name) {
  if (name == "door") return std::make_unique<DoorTask>();
  if (name == "push") return std::make_unique<PushTask>();
  if (name == "cabinet") return std::make_unique<CabinetTask>();
  if (name == "truck") return std::make_unique<TruckTask>();
  if (name == "package") return std::make_unique<PackageTask>();
  if (name == "basketball") return std::make_unique<BasketballTask>();
  if (name == "highbar_hard") return std::make_unique<HighbarTask>();
  throw std::invalid_argument("unknown manipulation task '" + std::string(name) + "'");
}

}  // namespace flam::sim
