// The built-in H1 (actors/models/h1.xml) against Humanoid-Bench's robots/h1_pos.xml: the same
// kinematics, inertias, joints, actuators and sensors, and primitive collision geometry that is
// what the fitting tool gives for the reference meshes.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>

#include "actors/sim/registry.h"
#include "actors/tools/collision_fit.h"
#include "common/data_path.h"
#include "tests/actors/test_support.h"

namespace flam::sim {
namespace {

using testing::HumanoidBenchAssets;
using testing::NoAssetsMessage;
using testing::ReferenceEnv;

class H1ModelTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!HumanoidBenchAssets()) GTEST_SKIP() << NoAssetsMessage();
    builtin_ = MakeEnv("h1-walk-v0");
    ref_ = &ReferenceEnv("h1-walk-v0");
  }
  const mjModel& b() const { return builtin_->model(); }
  const mjModel& r() const { return ref_->model(); }
  int RefId(mjtObj type, int builtin_id) const {
    const char* name = mj_id2name(&b(), type, builtin_id);
    return name ? mj_name2id(&r(), type, name) : -1;
  }
  std::unique_ptr<Env> builtin_;
  Env* ref_ = nullptr;
};

TEST_F(H1ModelTest, HasTheReferenceBodiesJointsSitesActuatorsAndSensorsInOrder) {
  EXPECT_EQ(b().nq, r().nq);
  EXPECT_EQ(b().nv, r().nv);
  EXPECT_EQ(b().nbody, r().nbody);
  EXPECT_EQ(b().nsensordata, r().nsensordata);  // 14, docs/humanoid_bench.md §2
  EXPECT_EQ(b().nsite, r().nsite);
  for (int i = 0; i < b().nbody; ++i) EXPECT_EQ(RefId(mjOBJ_BODY, i), i) << "body " << i;
  for (int i = 0; i < b().njnt; ++i) EXPECT_EQ(RefId(mjOBJ_JOINT, i), i) << "joint " << i;
  for (int i = 0; i < b().nu; ++i) EXPECT_EQ(RefId(mjOBJ_ACTUATOR, i), i) << "actuator " << i;
  for (int i = 0; i < b().nsensor; ++i) {
    const int j = RefId(mjOBJ_SENSOR, i);
    ASSERT_EQ(j, i);
    EXPECT_EQ(b().sensor_type[i], r().sensor_type[j]);
    EXPECT_EQ(b().sensor_adr[i], r().sensor_adr[j]);
  }
}

TEST_F(H1ModelTest, MassesInertiasAndJointParametersAreEqual) {
  for (int i = 0; i < b().nbody; ++i) {
    EXPECT_EQ(b().body_mass[i], r().body_mass[i]) << i;
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(b().body_inertia[3 * i + k], r().body_inertia[3 * i + k]) << i;
      EXPECT_EQ(b().body_ipos[3 * i + k], r().body_ipos[3 * i + k]) << i;
    }
    for (int k = 0; k < 4; ++k)
      EXPECT_EQ(b().body_iquat[4 * i + k], r().body_iquat[4 * i + k]) << i;
  }
  EXPECT_NEAR(b().body_subtreemass[1], 51.65, 1e-3);  // docs/humanoid_bench.md §1
  for (int j = 0; j < b().njnt; ++j) {
    for (int k = 0; k < 3; ++k) EXPECT_EQ(b().jnt_axis[3 * j + k], r().jnt_axis[3 * j + k]) << j;
    for (int k = 0; k < 2; ++k) EXPECT_EQ(b().jnt_range[2 * j + k], r().jnt_range[2 * j + k]) << j;
  }
  for (int d = 0; d < b().nv; ++d) {
    EXPECT_EQ(b().dof_damping[d], r().dof_damping[d]) << d;
    EXPECT_EQ(b().dof_armature[d], r().dof_armature[d]) << d;
  }
}

TEST_F(H1ModelTest, ActuatorsAreTheReferenceServos) {
  for (int a = 0; a < b().nu; ++a) {
    EXPECT_EQ(b().actuator_trnid[2 * a], r().actuator_trnid[2 * a]) << a;
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(b().actuator_gainprm[10 * a + k], r().actuator_gainprm[10 * a + k]) << a;
      EXPECT_EQ(b().actuator_biasprm[10 * a + k], r().actuator_biasprm[10 * a + k]) << a;
    }
    for (int k = 0; k < 2; ++k) {
      EXPECT_EQ(b().actuator_ctrlrange[2 * a + k], r().actuator_ctrlrange[2 * a + k]) << a;
      EXPECT_EQ(b().actuator_forcerange[2 * a + k], r().actuator_forcerange[2 * a + k]) << a;
    }
    EXPECT_EQ(b().actuator_forcelimited[a], r().actuator_forcelimited[a]) << a;
    EXPECT_EQ(b().actuator_ctrllimited[a], r().actuator_ctrllimited[a]) << a;
  }
  EXPECT_EQ(b().opt.timestep, r().opt.timestep);
  EXPECT_EQ(b().opt.iterations, r().opt.iterations);
  EXPECT_EQ(b().opt.solver, r().opt.solver);
  EXPECT_EQ(b().opt.integrator, r().opt.integrator);
  EXPECT_EQ(b().opt.cone, r().opt.cone);
}

TEST_F(H1ModelTest, BodyAndSitePositionsMatchInAHundredRandomConfigurations) {
  EXPECT_LT(testing::MaxBodyAndSiteGap(b(), r(), 100, 2024),
            1e-6);  // the reference model's geometry within 1e-6 m
}

TEST_F(H1ModelTest, CollisionGeometryIsPrimitiveAndIsWhatTheFitGives) {
  for (int g = 0; g < b().ngeom; ++g) EXPECT_NE(b().geom_type[g], mjGEOM_MESH) << "geom " << g;
  EXPECT_EQ(b().nmesh, 0);
  const auto model_path = common::FindDataFile("actors/models/h1.xml");
  std::ifstream in(model_path);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::ostringstream report;
  const std::string refit =
      tools::RefitModel(text, {*HumanoidBenchAssets() / "h1" / "assets"}, report);
  EXPECT_EQ(refit, text) << "actors/models/h1.xml is stale; rerun flam-fit-collision --write";
}

TEST(H1ModelObsTest, ObservationSizesMatchHumanoidBench) {
  // docs/humanoid_bench.md §7, h1 column.
  const std::pair<const char*, int> sizes[] = {
      {"h1-walk-v0", 51},           {"h1-stand-v0", 51},        {"h1-sit_hard-v0", 64},
      {"h1-balance_simple-v0", 64}, {"h1-balance_hard-v0", 77}, {"h1-reach-v0", 57},
      {"h1-pole-v0", 51},           {"h1-crawl-v0", 51}};
  for (const auto& [id, dim] : sizes) EXPECT_EQ(MakeEnv(id)->spec().obs_dim, dim) << id;
}

}  // namespace
}  // namespace flam::sim
