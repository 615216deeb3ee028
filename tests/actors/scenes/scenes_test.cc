// The project's manipulation scenes (actors/scenes/h1hand_<task>.xml, h1strong_highbar_hard.xml)
// against Humanoid-Bench's envs/*.xml: the same keyframe, the same task bodies with the same
// masses, inertias and joints, and the same collision geometry where the keyframe puts it. (The
// reference's visual geoms, which collide with nothing, are not compared.)
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "actors/sim/registry.h"
#include "tests/actors/test_support.h"

namespace flam::sim {
namespace {

using testing::HumanoidBenchAssets;
using testing::NoAssetsMessage;
using testing::ReferenceEnv;

constexpr double kTol = 1e-9;

std::string Name(const mjModel& m, mjtObj type, int id) {
  const char* name = mj_id2name(&m, type, id);
  return name ? name : "";
}

// Bodies that are not the robot's, world included.
std::vector<int> SceneBodies(const mjModel& m) {
  const int pelvis = mj_name2id(&m, mjOBJ_BODY, "pelvis");
  std::vector<int> out;
  for (int b = 0; b < m.nbody; ++b) {
    if (m.body_rootid[b] != pelvis) out.push_back(b);
  }
  return out;
}

// Inertia tensor about the body's centre of mass, in the body frame.
Eigen::Matrix3d InertiaTensor(const mjModel& m, int b) {
  const Eigen::Quaterniond q(m.body_iquat[4 * b], m.body_iquat[4 * b + 1], m.body_iquat[4 * b + 2],
                             m.body_iquat[4 * b + 3]);
  const Eigen::Vector3d d(m.body_inertia + 3 * b);
  return q.toRotationMatrix() * d.asDiagonal() * q.toRotationMatrix().transpose();
}

// A colliding geom where the keyframe puts it: type, size, world position and orientation, contact
// parameters, rounded so that equal geometry compares equal.
std::vector<double> Placed(const mjModel& m, const mjData& d, int g) {
  std::vector<double> v = {
      static_cast<double>(m.geom_type[g]), static_cast<double>(m.geom_contype[g]),
      static_cast<double>(m.geom_conaffinity[g]), static_cast<double>(m.geom_condim[g])};
  const int n = m.geom_type[g] == mjGEOM_SPHERE ? 1 : m.geom_type[g] == mjGEOM_BOX ? 3 : 2;
  v.insert(v.end(), m.geom_size + 3 * g,
           m.geom_size + 3 * g + (m.geom_type[g] == mjGEOM_PLANE ? 0 : n));
  v.insert(v.end(), d.geom_xpos + 3 * g, d.geom_xpos + 3 * g + 3);
  // Axes up to sign (a box or a cylinder turned by 180 degrees is the same geom).
  for (int k = 0; k < 9; ++k) v.push_back(std::abs(d.geom_xmat[9 * g + k]));
  v.insert(v.end(), m.geom_friction + 3 * g, m.geom_friction + 3 * g + 3);
  v.insert(v.end(), m.geom_solref + 2 * g, m.geom_solref + 2 * g + 2);
  v.insert(v.end(), m.geom_solimp + 5 * g, m.geom_solimp + 5 * g + 3);
  for (double& x : v) x = std::round(x * 1e8) / 1e8;
  return v;
}

std::vector<std::vector<double>> SceneGeoms(const mjModel& m, const mjData& d, int body) {
  std::vector<std::vector<double>> out;
  for (int g = 0; g < m.ngeom; ++g) {
    if (m.geom_bodyid[g] == body && (m.geom_contype[g] || m.geom_conaffinity[g])) {
      out.push_back(Placed(m, d, g));
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

class ManipulationSceneTest : public ::testing::TestWithParam<std::string> {};

TEST_P(ManipulationSceneTest, IsTheReferenceSceneBodyForBodyAndGeomForGeom) {
  if (!HumanoidBenchAssets()) GTEST_SKIP() << NoAssetsMessage();
  const auto builtin = MakeEnv(GetParam());
  const mjModel& b = builtin->model();
  const mjModel& r = ReferenceEnv(GetParam()).model();
  ASSERT_EQ(b.nq, r.nq);
  ASSERT_EQ(b.nkey, 1);
  for (int i = 0; i < b.nq; ++i) EXPECT_EQ(b.key_qpos[i], r.key_qpos[i]) << "key qpos " << i;
  for (int i = 0; i < b.nu; ++i) EXPECT_EQ(b.key_ctrl[i], r.key_ctrl[i]) << "key ctrl " << i;

  const auto bb = SceneBodies(b), rb = SceneBodies(r);
  ASSERT_EQ(bb.size(), rb.size());
  DataPtr db = MakeData(b), dr = MakeData(r);
  mj_resetDataKeyframe(&b, db.get(), 0);
  mj_resetDataKeyframe(&r, dr.get(), 0);
  mj_kinematics(&b, db.get());
  mj_kinematics(&r, dr.get());
  for (size_t k = 0; k < bb.size(); ++k) {
    const int i = bb[k], j = rb[k];
    const std::string name = Name(b, mjOBJ_BODY, i);
    ASSERT_EQ(name, Name(r, mjOBJ_BODY, j)) << "scene body " << k;
    EXPECT_EQ(b.body_jntnum[i], r.body_jntnum[j]) << name;
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(db->xpos[3 * i + a], dr->xpos[3 * j + a], kTol) << name;
    EXPECT_EQ(SceneGeoms(b, *db, i), SceneGeoms(r, *dr, j)) << name << ": collision geometry";
    if (b.body_jntnum[i] == 0) continue;  // static: its mass moves nothing
    EXPECT_NEAR(b.body_mass[i], r.body_mass[j], kTol * r.body_mass[j]) << name;
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(b.body_ipos[3 * i + a], r.body_ipos[3 * j + a], kTol);
    EXPECT_TRUE(InertiaTensor(b, i).isApprox(InertiaTensor(r, j), 1e-9)) << name << ": inertia";
    for (int n = 0; n < b.body_jntnum[i]; ++n) {
      const int jb = b.body_jntadr[i] + n, jr = r.body_jntadr[j] + n;
      const std::string joint = Name(b, mjOBJ_JOINT, jb);
      EXPECT_EQ(joint, Name(r, mjOBJ_JOINT, jr));
      EXPECT_EQ(b.jnt_type[jb], r.jnt_type[jr]) << joint;
      EXPECT_EQ(b.jnt_qposadr[jb], r.jnt_qposadr[jr]) << joint;
      EXPECT_EQ(b.jnt_limited[jb], r.jnt_limited[jr]) << joint;
      EXPECT_EQ(b.jnt_stiffness[jb], r.jnt_stiffness[jr]) << joint;
      for (int a = 0; a < 3; ++a) {
        EXPECT_EQ(b.jnt_axis[3 * jb + a], r.jnt_axis[3 * jr + a]) << joint;
        EXPECT_EQ(b.jnt_pos[3 * jb + a], r.jnt_pos[3 * jr + a]) << joint;
      }
      for (int a = 0; a < 2; ++a) EXPECT_EQ(b.jnt_range[2 * jb + a], r.jnt_range[2 * jr + a]);
      const int vb = b.jnt_dofadr[jb], vr = r.jnt_dofadr[jr];
      EXPECT_EQ(b.dof_damping[vb], r.dof_damping[vr]) << joint;
      EXPECT_EQ(b.dof_armature[vb], r.dof_armature[vr]) << joint;
    }
  }
  // The sites the tasks read.
  for (int s = 0; s < b.nsite; ++s) {
    const int rs = mj_name2id(&r, mjOBJ_SITE, Name(b, mjOBJ_SITE, s).c_str());
    ASSERT_GE(rs, 0) << Name(b, mjOBJ_SITE, s);
    for (int a = 0; a < 3; ++a)
      EXPECT_NEAR(db->site_xpos[3 * s + a], dr->site_xpos[3 * rs + a], kTol);
  }
}

INSTANTIATE_TEST_SUITE_P(Manipulation, ManipulationSceneTest,
                         ::testing::Values("h1hand-door-v0", "h1hand-push-v0", "h1hand-cabinet-v0",
                                           "h1hand-truck-v0", "h1hand-package-v0",
                                           "h1hand-basketball-v0", "h1strong-highbar_hard-v0"),
                         testing::IdParamName);

TEST(DoorSceneTest, AsksForTheHatchsGravityCompensationAsTheReferenceHasIt) {
  if (!HumanoidBenchAssets()) GTEST_SKIP() << NoAssetsMessage();
  const auto env = MakeEnv("h1hand-door-v0");
  Env& ref = ReferenceEnv("h1hand-door-v0");
  const int hatch = mj_name2id(&env->model(), mjOBJ_BODY, "door_hatch");
  env->Reset(0);
  ref.Reset(0);
  // The same upward force m |g| at the hatch's centre of mass on both (docs/humanoid_bench.md §5,
  // patch 5).
  EXPECT_NEAR(env->data().xfrc_applied[6 * hatch + 2],
              ref.data().xfrc_applied[6 * mj_name2id(&ref.model(), mjOBJ_BODY, "door_hatch") + 2],
              1e-9);
}

}  // namespace
}  // namespace flam::sim
