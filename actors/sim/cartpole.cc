#include "actors/sim/cartpole.h"

#include <cmath>
#include <numbers>

#include "actors/sim/mujoco_util.h"
#include "actors/sim/tolerance.h"
#include "tasks/catalogue.h"

namespace flam::sim {
namespace {

class CartpoleSwingup : public Task {
 public:
  void Bind(const mjModel& m) override {
    slider_ = m.jnt_qposadr[RequireId(m, mjOBJ_JOINT, "slider", "joint")];
    hinge_ = m.jnt_qposadr[RequireId(m, mjOBJ_JOINT, "hinge_1", "joint")];
    pole_ = RequireId(m, mjOBJ_BODY, "pole_1", "body");
  }

  int ObsDim(const mjModel& m) const override { return 3 + m.nv; }
  const std::vector<std::string>& TermNames() const override { return terms_; }
  int FrameSkip() const override { return 2; }  // TD-MPC2's DMC action repeat
  int MaxEpisodeSteps() const override { return def_.episode_length; }
  double ResetNoise() const override { return 0; }
  Stepping stepping() const override { return Stepping::kDmControl; }
  double SuccessBar() const override { return def_.success_bar; }

  // Balance.initialize_episode with swing_up: cart near the middle, pole hanging down.
  void Reset(const mjModel& m, mjData& d, Rng& rng) override {
    d.qpos[slider_] = 0.01 * rng.Normal();
    d.qpos[hinge_] = std::numbers::pi + 0.01 * rng.Normal();
    for (int i = 0; i < m.nv; ++i) d.qvel[i] = 0.01 * rng.Normal();
  }

  // bounded_position (cart x, pole zz, pole xz) then velocity.
  void Observe(const mjModel& m, const mjData& d, std::span<float> obs) const override {
    obs[0] = static_cast<float>(d.qpos[slider_]);
    obs[1] = static_cast<float>(d.xmat[9 * pole_ + 8]);
    obs[2] = static_cast<float>(d.xmat[9 * pole_ + 2]);
    for (int i = 0; i < m.nv; ++i) obs[3 + i] = static_cast<float>(d.qvel[i]);
  }

  // Balance._get_reward, smooth:
  //   upright = (cos + 1) / 2, centered = (1 + tol(x, margin 2)) / 2,
  //   small_control = (4 + tol(u, margin 1, quadratic, 0)) / 5, small_velocity = (1 + tol(w, margin
  //   5)) / 2
  double Reward(const mjModel& m, const mjData& d, std::span<double> t) override {
    const double upright = (d.xmat[9 * pole_ + 8] + 1) / 2;
    const double centered = (1 + centered_(d.qpos[slider_])) / 2;
    const double small_control = (4 + small_control_(d.ctrl[0])) / 5;
    const double small_velocity = (1 + small_velocity_(d.qvel[1])) / 2;
    t[0] = upright, t[1] = centered, t[2] = small_control, t[3] = small_velocity;
    return upright * small_control * small_velocity * centered;
  }

  bool Terminated(const mjModel& m, const mjData& d) const override { return false; }

 private:
  int slider_ = -1, hinge_ = -1, pole_ = -1;
  std::vector<std::string> terms_ = {"upright", "centered", "small_control", "small_velocity"};
  const tasks::TaskDef& def_ = tasks::FindTaskDef("cartpole-swingup");
  Tolerance centered_{{0, 0, 2}};
  Tolerance small_control_{{0, 0, 1, Sigmoid::kQuadratic, 0}};
  Tolerance small_velocity_{{0, 0, 5}};
};

}  // namespace

std::unique_ptr<Task> MakeCartpoleSwingupTask() { return std::make_unique<CartpoleSwingup>(); }

}  // namespace flam::sim
