// The built-in H1 with hands (actors/models/h1hand.xml, h1strong.xml) against Humanoid-Bench's
// robots/h1hand_pos.xml and h1strong_pos.xml: the same kinematic tree, joints, tendons, inertias,
// actuators in the reference's order, the reference's hand collision primitives, fitted capsules
// for the distal phalanges, and the built-in H1's own collision primitives for the body.
#include <gtest/gtest.h>

#include <cmath>
#include <compare>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "actors/sim/registry.h"
#include "actors/tools/collision_fit.h"
#include "common/data_path.h"
#include "tests/actors/test_support.h"

namespace flam::sim {
namespace {

using testing::HumanoidBenchAssets;
using testing::NoAssetsMessage;
using testing::ReferenceEnv;

std::string Name(const mjModel& m, mjtObj type, int id) {
  const char* name = mj_id2name(&m, type, id);
  return name ? name : "";
}

bool IsHandBody(const mjModel& m, int body) {
  const std::string name = Name(m, mjOBJ_BODY, body);
  return name.rfind("lh_", 0) == 0 || name.rfind("rh_", 0) == 0;
}

bool Collides(const mjModel& m, int g) { return m.geom_contype[g] || m.geom_conaffinity[g]; }

class H1HandModelTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!HumanoidBenchAssets()) GTEST_SKIP() << NoAssetsMessage();
    builtin_ = MakeEnv("h1hand-walk-v0");
    ref_ = &ReferenceEnv("h1hand-walk-v0");
  }
  const mjModel& b() const { return builtin_->model(); }
  const mjModel& r() const { return ref_->model(); }
  std::unique_ptr<Env> builtin_;
  Env* ref_ = nullptr;
};

TEST_F(H1HandModelTest, HasTheReferenceTreeJointsAndTendonsInOrder) {
  EXPECT_EQ(b().nq, 76);  // docs/humanoid_bench.md §1
  EXPECT_EQ(b().nv, 75);
  EXPECT_EQ(b().nu, 61);
  ASSERT_EQ(b().nbody, r().nbody);
  ASSERT_EQ(b().njnt, r().njnt);
  ASSERT_EQ(b().ntendon, r().ntendon);
  EXPECT_EQ(b().nsite, r().nsite);
  EXPECT_EQ(b().nsensordata, r().nsensordata);  // 14, docs/humanoid_bench.md §2
  for (int i = 0; i < b().nbody; ++i) {
    EXPECT_EQ(Name(b(), mjOBJ_BODY, i), Name(r(), mjOBJ_BODY, i)) << "body " << i;
    EXPECT_EQ(b().body_parentid[i], r().body_parentid[i]) << Name(b(), mjOBJ_BODY, i);
  }
  for (int j = 0; j < b().njnt; ++j) {
    const std::string name = Name(b(), mjOBJ_JOINT, j);
    EXPECT_EQ(name, Name(r(), mjOBJ_JOINT, j)) << "joint " << j;
    EXPECT_EQ(b().jnt_type[j], r().jnt_type[j]) << name;
    EXPECT_EQ(b().jnt_qposadr[j], r().jnt_qposadr[j]) << name;
    EXPECT_EQ(b().jnt_limited[j], r().jnt_limited[j]) << name;
    for (int k = 0; k < 3; ++k) EXPECT_EQ(b().jnt_axis[3 * j + k], r().jnt_axis[3 * j + k]) << name;
    for (int k = 0; k < 3; ++k) EXPECT_EQ(b().jnt_pos[3 * j + k], r().jnt_pos[3 * j + k]) << name;
    for (int k = 0; k < 2; ++k)
      EXPECT_EQ(b().jnt_range[2 * j + k], r().jnt_range[2 * j + k]) << name;
  }
  // docs/humanoid_bench.md §2: qpos runs left arm, left wrist yaw, left hand, then the right side.
  EXPECT_EQ(b().jnt_qposadr[mj_name2id(&b(), mjOBJ_JOINT, "left_wrist_yaw")], 22);
  EXPECT_EQ(b().jnt_qposadr[mj_name2id(&b(), mjOBJ_JOINT, "right_shoulder_pitch")], 47);
  EXPECT_EQ(b().jnt_qposadr[mj_name2id(&b(), mjOBJ_JOINT, "rh_THJ1")], 75);
  for (int d = 0; d < b().nv; ++d) {
    EXPECT_EQ(b().dof_damping[d], r().dof_damping[d]) << "dof " << d;
    EXPECT_EQ(b().dof_armature[d], r().dof_armature[d]) << "dof " << d;
    EXPECT_EQ(b().dof_frictionloss[d], r().dof_frictionloss[d]) << "dof " << d;
  }
  for (int t = 0; t < b().ntendon; ++t) {
    EXPECT_EQ(Name(b(), mjOBJ_TENDON, t), Name(r(), mjOBJ_TENDON, t));
    ASSERT_EQ(b().tendon_num[t], r().tendon_num[t]);
    for (int w = 0; w < b().tendon_num[t]; ++w) {
      const int bw = b().tendon_adr[t] + w, rw = r().tendon_adr[t] + w;
      EXPECT_EQ(b().wrap_type[bw], r().wrap_type[rw]);
      EXPECT_EQ(b().wrap_objid[bw], r().wrap_objid[rw]);
      EXPECT_EQ(b().wrap_prm[bw], r().wrap_prm[rw]);
    }
  }
}

TEST_F(H1HandModelTest, MassesAndInertiasAreEqual) {
  for (int i = 0; i < b().nbody; ++i) {
    const std::string name = Name(b(), mjOBJ_BODY, i);
    EXPECT_EQ(b().body_mass[i], r().body_mass[i]) << name;
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(b().body_inertia[3 * i + k], r().body_inertia[3 * i + k]) << name;
      EXPECT_EQ(b().body_ipos[3 * i + k], r().body_ipos[3 * i + k]) << name;
    }
    for (int k = 0; k < 4; ++k) EXPECT_EQ(b().body_iquat[4 * i + k], r().body_iquat[4 * i + k]);
  }
  EXPECT_NEAR(b().body_subtreemass[1], 53.24, 1e-3);  // docs/humanoid_bench.md §1
}

TEST_F(H1HandModelTest, ActuatorsAreTheReferenceServosInTheReferenceOrder) {
  for (int a = 0; a < b().nu; ++a) {
    const std::string name = Name(b(), mjOBJ_ACTUATOR, a);
    EXPECT_EQ(name, Name(r(), mjOBJ_ACTUATOR, a)) << "actuator " << a;
    EXPECT_EQ(b().actuator_trntype[a], r().actuator_trntype[a]) << name;
    EXPECT_EQ(b().actuator_trnid[2 * a], r().actuator_trnid[2 * a]) << name;
    EXPECT_EQ(b().actuator_gear[6 * a], r().actuator_gear[6 * a]) << name;
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(b().actuator_gainprm[10 * a + k], r().actuator_gainprm[10 * a + k]) << name;
      EXPECT_EQ(b().actuator_biasprm[10 * a + k], r().actuator_biasprm[10 * a + k]) << name;
    }
    for (int k = 0; k < 2; ++k) {
      EXPECT_EQ(b().actuator_ctrlrange[2 * a + k], r().actuator_ctrlrange[2 * a + k]) << name;
      EXPECT_EQ(b().actuator_forcerange[2 * a + k], r().actuator_forcerange[2 * a + k]) << name;
    }
    EXPECT_EQ(b().actuator_ctrllimited[a], r().actuator_ctrllimited[a]) << name;
    EXPECT_EQ(b().actuator_forcelimited[a], r().actuator_forcelimited[a]) << name;
  }
  // docs/humanoid_bench.md §2: wrist yaws at 15 and 20, the left hand from 21, the right from 41.
  const auto& names = builtin_->spec().action_names;
  EXPECT_EQ(names[15], "left_wrist_yaw");
  EXPECT_EQ(names[20], "right_wrist_yaw");
  EXPECT_EQ(names[21], "lh_A_WRJ2");
  EXPECT_EQ(names[41], "rh_A_WRJ2");
  EXPECT_EQ(b().actuator_trntype[mj_name2id(&b(), mjOBJ_ACTUATOR, "lh_A_FFJ0")], mjTRN_TENDON);
}

TEST_F(H1HandModelTest, BodyAndSitePositionsMatchInAHundredRandomConfigurations) {
  EXPECT_LT(testing::MaxBodyAndSiteGap(b(), r(), 100, 2025),
            1e-6);  // the reference model's geometry within 1e-6 m
}

TEST_F(H1HandModelTest, KeepsTheReferenceContactExcludes) {
  std::set<int> ours(b().exclude_signature, b().exclude_signature + b().nexclude);
  for (int e = 0; e < r().nexclude; ++e) {
    // Body ids are equal (checked above), so signatures (body1 << 16 + body2) are comparable.
    EXPECT_TRUE(ours.count(r().exclude_signature[e])) << "exclude " << e;
  }
}

// One colliding geom's shape and contact parameters.
struct GeomShape {
  int type;
  std::vector<double> values;  // size, pos, quat, friction, solref, solimp
  auto operator<=>(const GeomShape&) const = default;
};

std::vector<std::multiset<GeomShape>> ShapesByBody(const mjModel& m, bool meshes) {
  std::vector<std::multiset<GeomShape>> out(m.nbody);
  for (int g = 0; g < m.ngeom; ++g) {
    if (!Collides(m, g) || (m.geom_type[g] == mjGEOM_MESH) != meshes) continue;
    GeomShape s{m.geom_type[g], {}};
    const int n = m.geom_type[g] == mjGEOM_SPHERE ? 1 : m.geom_type[g] == mjGEOM_BOX ? 3 : 2;
    s.values.insert(s.values.end(), m.geom_size + 3 * g, m.geom_size + 3 * g + n);
    s.values.insert(s.values.end(), m.geom_pos + 3 * g, m.geom_pos + 3 * g + 3);
    s.values.insert(s.values.end(), m.geom_quat + 4 * g, m.geom_quat + 4 * g + 4);
    s.values.insert(s.values.end(), m.geom_friction + 3 * g, m.geom_friction + 3 * g + 3);
    s.values.insert(s.values.end(), m.geom_solref + 2 * g, m.geom_solref + 2 * g + 2);
    s.values.insert(s.values.end(), m.geom_solimp + 5 * g, m.geom_solimp + 5 * g + 3);
    out[m.geom_bodyid[g]].insert(s);
  }
  return out;
}

TEST_F(H1HandModelTest, HandsCollideWithTheReferencePrimitivesAndFittedDistalCapsules) {
  EXPECT_EQ(b().nmesh, 0);
  const auto ours = ShapesByBody(b(), false), theirs = ShapesByBody(r(), false);
  const auto their_meshes = ShapesByBody(r(), true);
  int distal = 0;
  for (int i = 0; i < b().nbody; ++i) {
    if (!IsHandBody(b(), i)) continue;
    const std::string name = Name(b(), mjOBJ_BODY, i);
    if (their_meshes[i].empty()) {
      EXPECT_EQ(ours[i].size(), theirs[i].size()) << name;
      EXPECT_TRUE(ours[i] == theirs[i]) << name << ": primitives differ from the reference's";
      continue;
    }
    // A distal phalanx: the reference's mesh is one capsule here, with the hand's soft contact.
    ++distal;
    ASSERT_EQ(ours[i].size(), 1u) << name;
    EXPECT_EQ(ours[i].begin()->type, mjGEOM_CAPSULE) << name;
    const auto& v = ours[i].begin()->values;
    EXPECT_EQ(std::vector<double>(v.end() - 5, v.end()),
              std::vector<double>(their_meshes[i].begin()->values.end() - 5,
                                  their_meshes[i].begin()->values.end()))
        << name;
  }
  EXPECT_EQ(distal, 10);  // docs/humanoid_bench.md §4: 5 distal phalanges per hand
}

TEST_F(H1HandModelTest, FittedGeomsAreWhatTheFitGivesAndTheBodyIsTheBuiltInH1s) {
  const auto path = common::FindDataFile("actors/models/h1hand_body.xml");
  std::ifstream in(path);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::ostringstream report;
  const auto assets = *HumanoidBenchAssets();
  const std::string refit = tools::RefitModel(
      text, {assets / "h1" / "assets", assets / "shadow_hand_menagerie" / "assets"}, report);
  EXPECT_EQ(refit, text) << "actors/models/h1hand_body.xml is stale; rerun flam-fit-collision";
  // Every body the H1 has keeps the built-in H1's primitives (h1.xml and h1hand_body.xml agree).
  const auto h1 = MakeEnv("h1-walk-v0");
  const auto h1_shapes = ShapesByBody(h1->model(), false), ours = ShapesByBody(b(), false);
  for (int i = 1; i < h1->model().nbody; ++i) {
    const std::string name = Name(h1->model(), mjOBJ_BODY, i);
    const int j = mj_name2id(&b(), mjOBJ_BODY, name.c_str());
    ASSERT_GE(j, 0) << name;
    if (name == "left_hand" || name == "right_hand") continue;  // h1's is an empty marker body
    EXPECT_TRUE(h1_shapes[i] == ours[j]) << name << " differs between h1.xml and h1hand_body.xml";
  }
}

TEST(H1StrongModelTest, HandServosAreTheStrongerOnesOfTheReference) {
  if (!HumanoidBenchAssets()) GTEST_SKIP() << NoAssetsMessage();
  const auto env = MakeEnv("h1strong-highbar_hard-v0");
  const mjModel& b = env->model();
  const mjModel& r = ReferenceEnv("h1strong-highbar_hard-v0").model();
  ASSERT_EQ(b.nu, r.nu);
  for (int a = 0; a < b.nu; ++a) {
    const std::string name = Name(b, mjOBJ_ACTUATOR, a);
    EXPECT_EQ(name, Name(r, mjOBJ_ACTUATOR, a));
    EXPECT_EQ(b.actuator_gainprm[10 * a], r.actuator_gainprm[10 * a]) << name;
    EXPECT_EQ(b.actuator_biasprm[10 * a + 1], r.actuator_biasprm[10 * a + 1]) << name;
    EXPECT_EQ(b.actuator_biasprm[10 * a + 2], r.actuator_biasprm[10 * a + 2]) << name;
    EXPECT_EQ(b.actuator_forcerange[2 * a + 1], r.actuator_forcerange[2 * a + 1]) << name;
  }
  // docs/humanoid_bench.md §3: kp 50, force limit 50 on the hand servos but WRJ2.
  const int wrj1 = mj_name2id(&b, mjOBJ_ACTUATOR, "lh_A_WRJ1");
  const int wrj2 = mj_name2id(&b, mjOBJ_ACTUATOR, "rh_A_WRJ2");
  const int j0 = mj_name2id(&b, mjOBJ_ACTUATOR, "rh_A_LFJ0");
  EXPECT_EQ(b.actuator_gainprm[10 * wrj1], 50);
  EXPECT_EQ(b.actuator_forcerange[2 * j0 + 1], 50);
  EXPECT_EQ(b.actuator_gainprm[10 * wrj2], 10);
  EXPECT_EQ(b.actuator_forcerange[2 * wrj2 + 1], 10);
}

TEST(H1HandModelObsTest, ObservationSizesMatchHumanoidBenchOnBothModels) {
  // docs/humanoid_bench.md §7, h1hand column.
  const std::pair<const char*, int> sizes[] = {
      {"h1hand-walk-v0", 151},          {"h1hand-reach-v0", 157},
      {"h1hand-sit_hard-v0", 164},      {"h1hand-balance_hard-v0", 177},
      {"h1hand-door-v0", 155},          {"h1hand-push-v0", 163},
      {"h1hand-package-v0", 173},       {"h1hand-cabinet-v0", 213},
      {"h1hand-truck-v0", 216},         {"h1hand-basketball-v0", 164},
      {"h1strong-highbar_hard-v0", 151}};
  for (const auto& [id, dim] : sizes) {
    EXPECT_EQ(MakeEnv(id)->spec().obs_dim, dim) << id;
    if (HumanoidBenchAssets()) {
      EXPECT_EQ(ReferenceEnv(id).spec().obs_dim, dim) << id;
    }
  }
}

}  // namespace
}  // namespace flam::sim
