#include "actors/sim/locomotion_tasks.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "actors/sim/humanoid.h"
#include "actors/sim/humanoid_task.h"
#include "actors/sim/mujoco_util.h"
#include "actors/sim/tolerance.h"

namespace flam::sim {
namespace {

// A set of geoms whose contacts a task penalises, by geom id.
class GeomSet {
 public:
  void Reset(const mjModel& m) { in_.assign(m.ngeom, 0); }
  void Add(int geom) { in_[geom] = 1; }
  bool empty() const { return std::find(in_.begin(), in_.end(), 1) == in_.end(); }
  // Any contact involving a member; with `ignore_floor`, contacts that also involve geom 0 (the
  // floor) do not count.
  bool Touched(const mjData& d, bool ignore_floor) const {
    return AnyContact(d, [&](int g1, int g2) {
      return (in_[g1] || in_[g2]) && !(ignore_floor && (g1 == 0 || g2 == 0));
    });
  }

 private:
  std::vector<char> in_;
};

// Stand, Walk, Run (basic_locomotion_envs.py: Walk, Stand, Run; docs/humanoid_bench.md §10):
//   speed 0: small_control * standing * upright * dont_move
//   speed s: small_control * standing * upright * move(s)
class WalkTask : public HumanoidTask {
 public:
  // `name`: stand, walk or run; the catalogue owns its speed.
  explicit WalkTask(std::string_view name) : WalkTask(name, tasks::FindTaskDef(name).move_speed) {}

 private:
  WalkTask(std::string_view name, double speed)
      : HumanoidTask(speed == 0 ? std::vector<std::string>{"small_control", "stand_reward",
                                                           "dont_move", "standing", "upright"}
                                : std::vector<std::string>{"stand_reward", "small_control", "move",
                                                           "standing", "upright"},
                     name),
        speed_(speed),
        move_(hb::Move(speed == 0 ? 1 : speed)) {}  // move_ is unused when standing

 public:
  double Reward(const mjModel& m, const mjData& d, std::span<double> t) override {
    const StandMove b = ComputeStandMove(m, d, standing_, upright_, move_);
    if (speed_ == 0) {
      const double dont_move = dont_move_(view().ComVelocity(d));
      t[0] = b.small_control, t[1] = b.stand_reward, t[2] = dont_move, t[3] = b.standing;
      t[4] = b.upright;
      return b.small_control * b.stand_reward * dont_move;
    }
    t[0] = b.stand_reward, t[1] = b.small_control, t[2] = b.move, t[3] = b.standing;
    t[4] = b.upright;
    return b.small_control * b.stand_reward * b.move;
  }

  bool Terminated(const mjModel& m, const mjData& d) const override { return d.qpos[2] < 0.2; }

 private:
  double speed_;
  Tolerance standing_{hb::Standing()};
  Tolerance upright_{hb::Upright()};
  Tolerance move_;
  hb::DontMove dont_move_;
};

// Hurdle (basic_locomotion_envs.py: Hurdle): run at 5 m/s with upright bound 0.8; x 0.1 while
// touching a side or back wall (hurdle contacts are not penalised).
class HurdleTask : public HumanoidTask {
 public:
  HurdleTask()
      : HumanoidTask({"stand_reward", "small_control", "move", "standing", "upright",
                      "wall_collision_discount"},
                     "hurdle") {}

  void Bind(const mjModel& m) override {
    HumanoidTask::Bind(m);
    walls_.Reset(m);
    for (const char* wall :
         {"left_barrier_collision", "right_barrier_collision", "behind_barrier_collision"}) {
      walls_.Add(RequireId(m, mjOBJ_GEOM, wall, "geom"));
    }
  }

  double Reward(const mjModel& m, const mjData& d, std::span<double> t) override {
    const StandMove b = ComputeStandMove(m, d, standing_, upright_, move_);
    const double discount = walls_.Touched(d, /*ignore_floor=*/false) ? 0.1 : 1.0;
    t[0] = b.stand_reward, t[1] = b.small_control, t[2] = b.move, t[3] = b.standing;
    t[4] = b.upright, t[5] = discount;
    return b.small_control * b.stand_reward * b.move * discount;
  }

  bool Terminated(const mjModel& m, const mjData& d) const override { return d.qpos[2] < 0.2; }

 private:
  GeomSet walls_;
  Tolerance standing_{hb::Standing()};
  Tolerance upright_{hb::Upright(0.8)};
  Tolerance move_{hb::Move(5)};
};

// Crawl (basic_locomotion_envs.py: Crawl): through the 1.15 m tunnel, head and imu at 0.6-1.0 m.
//   (0.1 small_control + 0.25 min(crawling, crawling_head) + 0.4 move(1) + 0.25 reward_xquat) *
//   in_tunnel
class CrawlTask : public HumanoidTask {
 public:
  CrawlTask()
      : HumanoidTask(
            {"crawling", "crawling_head", "small_control", "move", "in_tunnel", "reward_xquat"},
            "crawl") {}

  double Reward(const mjModel& m, const mjData& d, std::span<double> t) override {
    const double small_control = small_control_(m, d);
    const double move = hb::MoveBonus(move_(view().ComVelocity(d)[0]));
    const double crawling_head = crawl_height_(view().HeadHeight(d));
    const double crawling = crawl_height_(view().ImuPos(d)[2]);
    // Distance of the pelvis orientation from (0.75, 0, 0.65, 0), a forward pitch of ~82 degrees.
    const mjtNum* q = view().PelvisQuat(d);
    const double dq = std::sqrt((q[0] - 0.75) * (q[0] - 0.75) + q[1] * q[1] +
                                (q[2] - 0.65) * (q[2] - 0.65) + q[3] * q[3]);
    const double xquat = xquat_(dq);
    const double in_tunnel = in_tunnel_(view().ImuPos(d)[1]);
    t[0] = crawling, t[1] = crawling_head, t[2] = small_control, t[3] = move, t[4] = in_tunnel;
    t[5] = xquat;
    return (0.1 * small_control + 0.25 * std::min(crawling, crawling_head) + 0.4 * move +
            0.25 * xquat) *
           in_tunnel;
  }

  bool Terminated(const mjModel& m, const mjData& d) const override { return false; }

 private:
  static constexpr double kCrawlHeight = 0.8;
  Tolerance move_{hb::Move(1)};
  Tolerance crawl_height_{{kCrawlHeight - 0.2, kCrawlHeight + 0.2, 1}};
  Tolerance xquat_{{0, 0, 1}};
  Tolerance in_tunnel_{{-1, 1, 0}};
};

// Maze (maze.py: Maze): walk at 2 m/s along checkpoints (0,0) -> (3,0) -> (3,6) -> (6,6); reaching
// one (pelvis within 0.4 m) pays 100 x the new stage and turns the commanded direction.
//   (0.2 stand_reward small_control + 0.4 move + 0.4 proximity) * wall_discount + stage bonus
class MazeTask : public HumanoidTask {
 public:
  MazeTask()
      : HumanoidTask({"stand_reward", "small_control", "move", "wall_collision_discount",
                      "stage_convert_reward", "checkpoint_proximity_reward", "success_subtasks"},
                     "maze") {}

  void Bind(const mjModel& m) override {
    HumanoidTask::Bind(m);
    // Every geom from the first maze block on is a maze wall (the maze is the last body).
    walls_.Reset(m);
    for (int g = RequireId(m, mjOBJ_GEOM, "block_collision_00", "geom"); g < m.ngeom; ++g) {
      walls_.Add(g);
    }
  }

  void Reset(const mjModel& m, mjData& d, Rng& rng) override {
    stage_ = 0;
    dir_x_ = 1, dir_y_ = 0;
  }

  double Reward(const mjModel& m, const mjData& d, std::span<double> t) override {
    const double stand_reward = standing_(view().HeadHeight(d)) * upright_(view().TorsoUpright(d));
    const double small_control = small_control_(m, d);
    const double discount = walls_.Touched(d, /*ignore_floor=*/false) ? 0.1 : 1.0;
    const double bonus = UpdateStage(view().PelvisPos(d));
    const mjtNum* v = view().ComVelocity(d);
    double move = move_(v[0] - dir_x_ * kSpeed) * move_(v[1] - dir_y_ * kSpeed);
    if (stage_ == kNumCheckpoints - 1) move = 1;
    move = hb::MoveBonus(move);
    const mjtNum* imu = view().ImuPos(d);
    const double dx = kCheckpoints[stage_][0] - imu[0], dy = kCheckpoints[stage_][1] - imu[1];
    const double proximity = proximity_(std::sqrt(dx * dx + dy * dy));
    t[0] = stand_reward, t[1] = small_control, t[2] = move, t[3] = discount, t[4] = bonus;
    t[5] = proximity, t[6] = stage_;
    return (0.2 * stand_reward * small_control + 0.4 * move + 0.4 * proximity) * discount + bonus;
  }

  bool Terminated(const mjModel& m, const mjData& d) const override { return d.qpos[2] < 0.2; }

 private:
  static constexpr double kSpeed = 2.0;
  static constexpr int kNumCheckpoints = 5;
  static constexpr double kCheckpoints[kNumCheckpoints][2] = {
      {0, 0}, {3, 0}, {3, 6}, {6, 6}, {6, 6}};
  // Direction after leaving stage k: +x, +y, +x, +y.
  static constexpr double kDirections[4][2] = {{1, 0}, {0, 1}, {1, 0}, {0, 1}};

  // maze.py update_move_direction: advances at most one stage per step; returns the bonus.
  double UpdateStage(const mjtNum* pelvis) {
    const double dx = pelvis[0] - kCheckpoints[stage_][0], dy = pelvis[1] - kCheckpoints[stage_][1];
    if (std::sqrt(dx * dx + dy * dy) >= 0.4) return 0;
    if (stage_ < 4) {
      dir_x_ = kDirections[stage_][0], dir_y_ = kDirections[stage_][1];
      ++stage_;
      return 100.0 * stage_;
    }
    return 0;
  }

  GeomSet walls_;
  int stage_ = 0;
  double dir_x_ = 1, dir_y_ = 0;
  Tolerance standing_{hb::Standing()};
  Tolerance upright_{hb::Upright()};
  Tolerance move_{{0, 0, 1, Sigmoid::kLinear, 0}};
  Tolerance proximity_{{0, 0, 1}};
};

// Pole (pole.py): walk at 0.5 m/s through a forest of poles; x 0.1 while a pole touches anything
// but the floor.  (0.5 small_control stand_reward + 0.5 move(0.5)) * collision_discount
class PoleTask : public HumanoidTask {
 public:
  PoleTask()
      : HumanoidTask(
            {"stand_reward", "small_control", "move", "standing", "upright", "collision_discount"},
            "pole") {}

  void Bind(const mjModel& m) override {
    HumanoidTask::Bind(m);
    poles_.Reset(m);
    for (int g = 0; g < m.ngeom; ++g) {
      const char* name = mj_id2name(&m, mjOBJ_GEOM, g);
      if (name && std::string_view(name).find("pole_r") != std::string_view::npos) poles_.Add(g);
    }
    if (poles_.empty()) throw std::runtime_error("the model has no geom named pole_r*");
  }

  double Reward(const mjModel& m, const mjData& d, std::span<double> t) override {
    const StandMove b = ComputeStandMove(m, d, standing_, upright_, move_);
    const double discount = poles_.Touched(d, /*ignore_floor=*/true) ? 0.1 : 1.0;
    t[0] = b.stand_reward, t[1] = b.small_control, t[2] = b.move, t[3] = b.standing;
    t[4] = b.upright, t[5] = discount;
    return (0.5 * b.small_control * b.stand_reward + 0.5 * b.move) * discount;
  }

  bool Terminated(const mjModel& m, const mjData& d) const override { return d.qpos[2] < 0.5; }

 private:
  GeomSet poles_;
  Tolerance standing_{hb::Standing()};
  Tolerance upright_{hb::Upright()};
  Tolerance move_{hb::Move(0.5)};
};

// Sit, SitHard (basic_locomotion_envs.py): sit on the chair and keep still.
//   small_control * (0.5 sitting + 0.5 on_chair) * upright * sitting_posture * dont_move
// SitHard's chair is free and the robot starts at a random place and heading.
class SitTask : public HumanoidTask {
 public:
  explicit SitTask(bool hard)
      : HumanoidTask(
            {"small_control", "sit_reward", "dont_move", "sitting", "upright", "sitting_posture"},
            hard ? "sit_hard" : "sit_simple"),
        hard_(hard) {}

  void Bind(const mjModel& m) override {
    HumanoidTask::Bind(m);
    chair_ = RequireId(m, mjOBJ_BODY, "chair", "body");
  }

  void Reset(const mjModel& m, mjData& d, Rng& rng) override {
    if (!hard_) return;
    // SitHard.reset_model: base x, y and yaw replaced (the noise on them is lost, as in HB).
    d.qpos[0] = rng.Uniform(0.2, 0.4);
    d.qpos[1] = rng.Uniform(-0.15, 0.15);
    const double yaw = rng.Uniform(-1.8, 1.8);
    d.qpos[3] = std::cos(yaw / 2), d.qpos[4] = 0, d.qpos[5] = 0, d.qpos[6] = std::sin(yaw / 2);
  }

  double Reward(const mjModel& m, const mjData& d, std::span<double> t) override {
    const mjtNum* chair = d.xpos + 3 * chair_;
    const double sitting = sitting_(d.qpos[2]);
    const double on_chair = on_chair_x_(d.qpos[0] - chair[0]) * on_chair_y_(d.qpos[1] - chair[1]);
    const double posture = posture_(view().HeadHeight(d) - view().ImuPos(d)[2]);
    const double upright = upright_(view().TorsoUpright(d));
    const double sit_reward = (0.5 * sitting + 0.5 * on_chair) * upright * posture;
    const double small_control = small_control_(m, d);
    const double dont_move = dont_move_(view().ComVelocity(d));
    t[0] = small_control, t[1] = sit_reward, t[2] = dont_move, t[3] = sitting, t[4] = upright;
    t[5] = posture;
    return small_control * sit_reward * dont_move;
  }

  bool Terminated(const mjModel& m, const mjData& d) const override { return d.qpos[2] < 0.5; }

 private:
  bool hard_;
  int chair_ = -1;
  Tolerance sitting_{{0.68, 0.72, 0.2}};
  Tolerance on_chair_x_{{-0.19, 0.19, 0.2}};
  Tolerance on_chair_y_{{0, 0, 0.1}};
  Tolerance posture_{{0.35, 0.45, 0.3}};
  Tolerance upright_{hb::Upright(0.95, 0.9)};
  hb::DontMove dont_move_;
};

// BalanceSimple, BalanceHard (balance.py): stand still on a board resting on a sphere (static or
// rolling). Ends when the pelvis drops below 0.8 m, the sphere touches anything but the floor or
// the board, or anything but the sphere touches the floor.
class BalanceTask : public HumanoidTask {
 public:
  explicit BalanceTask(std::string_view name)
      : HumanoidTask({"small_control", "stand_reward", "dont_move", "standing", "upright"}, name) {}

  void Bind(const mjModel& m) override {
    HumanoidTask::Bind(m);
    sphere_ = RequireId(m, mjOBJ_GEOM, "pivot_sphere_collision", "geom");
    board_ = RequireId(m, mjOBJ_GEOM, "stand_board_collision", "geom");
  }

  double Reward(const mjModel& m, const mjData& d, std::span<double> t) override {
    const double standing = standing_(view().HeadHeight(d));
    const double upright = upright_(view().TorsoUpright(d));
    const double stand_reward = standing * upright;
    const double small_control = small_control_(m, d);
    const double dont_move = dont_move_(view().ComVelocity(d));
    t[0] = small_control, t[1] = stand_reward, t[2] = dont_move, t[3] = standing, t[4] = upright;
    return small_control * stand_reward * dont_move;
  }

  bool Terminated(const mjModel& m, const mjData& d) const override {
    if (d.qpos[2] < 0.8) return true;
    constexpr int kFloor = 0;
    return AnyContact(d, [&](int g1, int g2) {
      const bool sphere = g1 == sphere_ || g2 == sphere_;
      if (sphere && g1 != kFloor && g2 != kFloor && g1 != board_ && g2 != board_) return true;
      return (g1 == kFloor || g2 == kFloor) && !sphere;
    });
  }

 private:
  int sphere_ = -1, board_ = -1;
  Tolerance standing_{hb::Standing(0.37)};
  Tolerance upright_{hb::Upright()};
  hb::DontMove dont_move_;
};

// Stair, Slide (basic_locomotion_envs.py: ClimbingUpwards): walk at 1 m/s over the terrain, head
// 1.2 m above each foot.  standing(lfoot) * standing(rfoot) * upright(0.5) * small_control *
// move(1)
class ClimbTask : public HumanoidTask {
 public:
  explicit ClimbTask(std::string_view name)
      : HumanoidTask({"stand_reward", "small_control", "move", "standing", "upright"}, name) {}

  double Reward(const mjModel& m, const mjData& d, std::span<double> t) override {
    const double h = view().HeadHeight(d);
    const double standing =
        above_foot_(h - view().LeftFootHeight(d)) * above_foot_(h - view().RightFootHeight(d));
    const double upright = upright_(view().TorsoUpright(d));
    const double stand_reward = standing * upright;
    const double small_control = small_control_(m, d);
    const double move = hb::MoveBonus(move_(view().ComVelocity(d)[0]));
    t[0] = stand_reward, t[1] = small_control, t[2] = move, t[3] = standing, t[4] = upright;
    return stand_reward * small_control * move;
  }

  bool Terminated(const mjModel& m, const mjData& d) const override {
    return view().TorsoUpright(d) < 0.1;
  }

 private:
  Tolerance above_foot_{{1.2, kInf, 0.45}};
  Tolerance upright_{hb::Upright(0.5)};
  Tolerance move_{hb::Move(1)};
};

// Reach (reach.py): touch a random goal with the left hand site while staying upright.
//   5 R_pelvis[2,2] - 1e-4 |qvel_robot|^2 + 5 [d < 1] + 10 [d < 0.05]
// Observation: robot qpos, robot qvel, left hand site, goal.
class ReachTask : public HumanoidTask {
 public:
  ReachTask()
      : HumanoidTask(
            {"hand_dist", "healthy_reward", "motion_penalty", "reward_close", "reward_success"},
            "reach") {}

  int ObsDim(const mjModel& m) const override {
    const HumanoidView v(m);
    return v.robot_nq() + v.robot_nv() + 6;
  }

  void Reset(const mjModel& m, mjData& d, Rng& rng) override {
    // np.random.uniform([-2, -2, 0.2], [2, 2, 2], size=3): x, y, z in turn.
    goal_[0] = rng.Uniform(-2, 2);
    goal_[1] = rng.Uniform(-2, 2);
    goal_[2] = rng.Uniform(0.2, 2);
  }

  void Observe(const mjModel& m, const mjData& d, std::span<float> obs) const override {
    float* o = obs.data();
    for (int i = 0; i < view().robot_nq(); ++i) *o++ = static_cast<float>(d.qpos[i]);
    for (int i = 0; i < view().robot_nv(); ++i) *o++ = static_cast<float>(d.qvel[i]);
    const mjtNum* hand = view().LeftHandPos(d);
    for (int i = 0; i < 3; ++i) *o++ = static_cast<float>(hand[i]);
    for (int i = 0; i < 3; ++i) *o++ = static_cast<float>(goal_[i]);
  }

  double Reward(const mjModel& m, const mjData& d, std::span<double> t) override {
    const mjtNum* hand = view().LeftHandPos(d);
    const double dx = hand[0] - goal_[0], dy = hand[1] - goal_[1], dz = hand[2] - goal_[2];
    const double dist = std::sqrt(dx * dx + dy * dy + dz * dz);
    const double healthy = view().PelvisUpright(d) * 5.0;
    double motion = 0;
    for (int i = 0; i < view().robot_nv(); ++i) motion += d.qvel[i] * d.qvel[i];
    const double close = dist < 1 ? 5 : 0;
    const double success = dist < 0.05 ? 10 : 0;
    t[0] = dist, t[1] = healthy, t[2] = motion, t[3] = close, t[4] = success;
    return healthy - 0.0001 * motion + close + success;
  }

  bool Terminated(const mjModel& m, const mjData& d) const override { return false; }

 private:
  double goal_[3] = {0, 0, 0};
};

}  // namespace

std::unique_ptr<Task> MakeLocomotionTask(std::string_view name) {
  if (name == "stand" || name == "walk" || name == "run") return std::make_unique<WalkTask>(name);
  if (name == "reach") return std::make_unique<ReachTask>();
  if (name == "hurdle") return std::make_unique<HurdleTask>();
  if (name == "crawl") return std::make_unique<CrawlTask>();
  if (name == "maze") return std::make_unique<MazeTask>();
  if (name == "sit_simple") return std::make_unique<SitTask>(false);
  if (name == "sit_hard") return std::make_unique<SitTask>(true);
  if (name == "balance_simple" || name == "balance_hard")
    return std::make_unique<BalanceTask>(name);
  if (name == "stair" || name == "slide") return std::make_unique<ClimbTask>(name);
  if (name == "pole") return std::make_unique<PoleTask>();
  throw std::invalid_argument("unknown locomotion task '" + std::string(name) + "'");
}

}  // namespace flam::sim
