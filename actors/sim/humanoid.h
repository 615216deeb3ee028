// What the Humanoid-Bench rewards read from an H1 (humanoid_bench/robots.py), resolved by name once
// per model so it works for the built-in H1, Humanoid-Bench's h1 and h1hand alike, and the shared
// reward building blocks of docs/humanoid_bench.md §9.
#pragma once

#include <mujoco/mujoco.h>

#include "actors/sim/tolerance.h"

namespace flam::sim {

class HumanoidView {
 public:
  // Throws std::runtime_error naming the first missing site, body or sensor.
  explicit HumanoidView(const mjModel& m);

  // Head site height (m, world z); ~1.68 standing.
  double HeadHeight(const mjData& d) const { return d.site_xpos[3 * head_ + 2]; }
  // z-z entry of the torso_link rotation: 1 upright, -1 upside down.
  double TorsoUpright(const mjData& d) const { return d.xmat[9 * torso_ + 8]; }
  // z-z entry of the pelvis rotation.
  double PelvisUpright(const mjData& d) const { return d.xmat[9 * pelvis_ + 8]; }
  // Whole-robot centre-of-mass velocity (m/s, world frame; sensor pelvis_subtreelinvel).
  const mjtNum* ComVelocity(const mjData& d) const { return d.sensordata + com_vel_adr_; }
  const mjtNum* ImuPos(const mjData& d) const { return d.site_xpos + 3 * imu_; }
  // The left_hand / right_hand sites: fixed on the elbow links, 0.31 m along them, even on h1hand
  // (they do not follow the Shadow palm; docs/humanoid_bench.md §2).
  const mjtNum* LeftHandPos(const mjData& d) const { return d.site_xpos + 3 * left_hand_; }
  const mjtNum* RightHandPos(const mjData& d) const { return d.site_xpos + 3 * right_hand_; }
  double LeftFootHeight(const mjData& d) const { return d.site_xpos[3 * left_foot_ + 2]; }
  double RightFootHeight(const mjData& d) const { return d.site_xpos[3 * right_foot_ + 2]; }
  const mjtNum* PelvisPos(const mjData& d) const { return d.xpos + 3 * pelvis_; }
  const mjtNum* PelvisQuat(const mjData& d) const { return d.xquat + 4 * pelvis_; }

  // Robot's share of qpos/qvel (joints of the pelvis subtree, which come first): HB's robot.dof and
  // dof - 1 (26/25 for h1, 76/75 for h1hand).
  int robot_nq() const { return robot_nq_; }
  int robot_nv() const { return robot_nv_; }

 private:
  int head_, imu_, left_foot_, right_foot_, left_hand_, right_hand_;
  int torso_, pelvis_;
  int com_vel_adr_;
  int robot_nq_ = 0, robot_nv_ = 0;
};

// docs/humanoid_bench.md §9 building blocks, each a tolerance with the reference's parameters.
namespace hb {

inline constexpr double kStandHeight = 1.65;  // head height above which standing = 1

// standing = tol(h, [1.65 + offset, inf), margin 1.65/4). Balance raises the bound by 0.37.
ToleranceParams Standing(double bound_offset = 0);
// upright = tol(zz, [bound, inf), margin, linear, 0). Default bound 0.9, margin 1.9.
ToleranceParams Upright(double bound = 0.9, double margin = 1.9);
// move: tol(v_x, [speed, inf), margin speed, linear, 0), then (5 x + 1) / 6 (MoveBonus).
ToleranceParams Move(double speed);
inline double MoveBonus(double move) { return (5 * move + 1) / 6; }

// small_control = (4 + mean_i tol(F_i, [0, 0], 10, quadratic, 0)) / 5 over all nu actuators.
class SmallControl {
 public:
  double operator()(const mjModel& m, const mjData& d) const;

 private:
  Tolerance tol_{{0, 0, 10, Sigmoid::kQuadratic, 0}};
};

// dont_move = mean over x, y of tol(v_k, [0, 0], margin 2) (gaussian, 0.1).
class DontMove {
 public:
  double operator()(const mjtNum* com_vel) const {
    return (tol_(com_vel[0]) + tol_(com_vel[1])) / 2;
  }

 private:
  Tolerance tol_{{0, 0, 2}};
};

}  // namespace hb
}  // namespace flam::sim
