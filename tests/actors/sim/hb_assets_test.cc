// Loading Humanoid-Bench's own files on MuJoCo 2.2.2: the patches and the compiled gains of
// docs/humanoid_bench.md §5 and §3, and clear errors for a missing or malformed asset directory.
#include "actors/sim/hb_assets.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "actors/sim/env.h"
#include "tests/actors/test_support.h"

namespace flam::sim {
namespace {

namespace fs = std::filesystem;
using testing::HumanoidBenchAssets;
using testing::NoAssetsMessage;
using testing::ReferenceEnv;

bool AnyContains(const std::vector<std::string>& lines, const std::string& what) {
  for (const auto& l : lines) {
    if (l.find(what) != std::string::npos) return true;
  }
  return false;
}

std::string ErrorOf(const fs::path& dir, const char* robot, const char* task) {
  try {
    LoadHumanoidBenchEnv(dir, robot, task);
  } catch (const EnvError& e) {
    return e.what();
  }
  return "";
}

class ScratchDir : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("flam_hb_assets_test_" +
            std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "envs");
    fs::create_directories(dir_ / "robots");
  }
  void TearDown() override { fs::remove_all(dir_); }
  void Write(const std::string& rel, const std::string& text) { std::ofstream(dir_ / rel) << text; }
  fs::path dir_;
};

TEST(HbAssetsTest, AMissingDirectoryIsNamed) {
  const std::string e = ErrorOf("/nonexistent/hb/assets", "h1", "walk");
  EXPECT_NE(e.find("/nonexistent/hb/assets does not exist"), std::string::npos) << e;
}

TEST_F(ScratchDir, ADirectoryThatIsNotHumanoidBenchsIsRejected) {
  fs::remove_all(dir_ / "robots");
  const std::string e = ErrorOf(dir_, "h1", "walk");
  EXPECT_NE(e.find("is not Humanoid-Bench's asset directory"), std::string::npos) << e;
}

TEST_F(ScratchDir, AMissingEnvFileIsNamed) {
  const std::string e = ErrorOf(dir_, "h1hand", "walk");
  EXPECT_NE(e.find("has no envs/h1hand_pos_walk.xml"), std::string::npos) << e;
}

TEST_F(ScratchDir, ABrokenEnvFileIsAClearError) {
  const struct {
    const char* text;
    const char* error;
  } cases[] = {
      {"<mujoco>\n  <worldbody>\n    <geom size=\"1\">\n</mujoco>\n", "h1_pos_walk.xml (line"},
      {"<mujoco><include file=\"../robots/h1_pos.xml\"/></mujoco>",
       "includes ../robots/h1_pos.xml, which is missing"},
      {"<mujoco><worldbody><geom type=\"sphere\"/></worldbody></mujoco>", "does not compile"},
  };
  for (const auto& c : cases) {
    Write("envs/h1_pos_walk.xml", c.text);
    const std::string e = ErrorOf(dir_, "h1", "walk");
    EXPECT_NE(e.find(c.error), std::string::npos) << e;
  }
}

TEST_F(ScratchDir, PatchesApplyToEveryIncludedFile) {
  // A miniature of Humanoid-Bench's layout with each construct 2.2.2 rejects.
  Write("envs/h1_pos_walk.xml",
        "<mujoco><option timestep=\"0.002\" ls_iterations=\"50\"><flag "
        "eulerdamp=\"enable\"/></option>"
        "<include file=\"../robots/r.xml\"/>"
        "<keyframe><key qpos=\"\n  0 0 1 1 0 0 0\n  0.1\n  \"/></keyframe></mujoco>");
  Write("robots/r.xml",
        "<mujoco><compiler autolimits=\"true\"/><default><default class=\"j\"><position kp=\"20\" "
        "kv=\"3\"/></default></default>"
        "<asset><texture name=\"t\" type=\"2d\" file=\"../tasks/assets/absent.png\"/></asset>"
        "<worldbody><body name=\"b\" gravcomp=\"1\"><freejoint/><geom size=\"0.1\"/>"
        "<body name=\"c\"><joint name=\"h\" axis=\"0 1 0\"/><geom size=\"0.1\"/></body></body>"
        "</worldbody><actuator><position joint=\"h\" class=\"j\" ctrlrange=\"-1 1\"/></actuator>"
        "</mujoco>");
  const LoadedModel lm = LoadHumanoidBenchEnv(dir_, "h1", "walk");
  const mjModel& m = *lm.model;
  EXPECT_TRUE(AnyContains(lm.patches, "kv servos: 1 default class(es) (j) and 1 actuator(s)"));
  EXPECT_TRUE(AnyContains(lm.patches, "ls_iterations"));
  EXPECT_TRUE(AnyContains(lm.patches, "eulerdamp"));
  EXPECT_TRUE(AnyContains(lm.patches, "whitespace"));
  EXPECT_TRUE(AnyContains(lm.patches, "gravcomp of body 'b'"));
  EXPECT_TRUE(AnyContains(lm.patches, "texture 't': missing file"));
  EXPECT_EQ(m.actuator_gainprm[0], 20);
  EXPECT_EQ(m.actuator_biasprm[1], -20);
  EXPECT_EQ(m.actuator_biasprm[2], -3);
  EXPECT_EQ(m.key_qpos[7], 0.1);  // not 0.1 0.1: the trailing whitespace is gone
  ASSERT_EQ(lm.gravcomp.size(), 1u);
  EXPECT_EQ(lm.gravcomp[0].body, mj_name2id(&m, mjOBJ_BODY, "b"));
}

TEST(HbAssetsTest, HandRobotLoadsWithTheReferenceServoGains) {
  if (!HumanoidBenchAssets()) GTEST_SKIP() << NoAssetsMessage();
  Env& env = ReferenceEnv("h1hand-walk-v0");
  const mjModel& m = env.model();
  EXPECT_EQ(m.nu, 61);  // docs/humanoid_bench.md §1
  EXPECT_EQ(env.spec().obs_dim, 151);
  EXPECT_TRUE(AnyContains(env.spec().patches, "kv servos: 8 default class(es)"));
  EXPECT_TRUE(AnyContains(env.spec().patches, "removed <option ls_iterations=\"50\">"));
  EXPECT_TRUE(AnyContains(env.spec().patches, "removed <flag eulerdamp=\"enable\">"));
  // docs/humanoid_bench.md §3: (actuator, kp, kv, force limit).
  struct Gain {
    const char* name;
    double kp, kv, force;
  } gains[] = {{"left_hip_pitch", 200, 5, 200},
               {"right_knee", 300, 6, 300},
               {"left_ankle", 40, 2, 40},
               {"torso", 300, 6, 200},
               {"left_shoulder_roll", 100, 2, 40},
               {"right_shoulder_yaw", 100, 2, 18},
               {"left_elbow", 100, 2, 18},
               {"right_wrist_yaw", 100, 2, 18},
               {"lh_A_WRJ2", 10, 0, 10},
               {"rh_A_WRJ1", 8, 0, 5},
               {"lh_A_THJ5", 0.4, 0, 3},
               {"rh_A_THJ4", 1, 0, 2},
               {"lh_A_THJ2", 1.5, 0, 1},
               {"rh_A_FFJ3", 1, 0, 1},
               {"lh_A_MFJ0", 0.5, 0, 1}};
  for (const auto& g : gains) {
    const int a = mj_name2id(&m, mjOBJ_ACTUATOR, g.name);
    ASSERT_GE(a, 0) << g.name;
    EXPECT_EQ(m.actuator_gainprm[10 * a], g.kp) << g.name;
    EXPECT_EQ(m.actuator_biasprm[10 * a + 1], -g.kp) << g.name;
    EXPECT_EQ(m.actuator_biasprm[10 * a + 2], -g.kv) << g.name;
    EXPECT_EQ(m.actuator_forcerange[2 * a + 1], g.force) << g.name;
  }
  // docs/humanoid_bench.md §3, §2: J0 tendon targets span [0, 3.1415], wrist yaws at 15 and 20.
  EXPECT_EQ(m.actuator_ctrlrange[2 * mj_name2id(&m, mjOBJ_ACTUATOR, "lh_A_FFJ0") + 1], 3.1415);
  EXPECT_EQ(env.spec().action_names[15], "left_wrist_yaw");
  EXPECT_EQ(env.spec().action_names[20], "right_wrist_yaw");
}

TEST(HbAssetsTest, HandRobotsGetTheBuiltInModelsContactCapacity) {
  if (!HumanoidBenchAssets()) GTEST_SKIP() << NoAssetsMessage();
  const Env& ref = ReferenceEnv("h1hand-walk-v0");
  EXPECT_TRUE(AnyContains(ref.spec().patches, "contact capacity raised"));
  const auto builtin = MakeEnv("h1hand-walk-v0");
  EXPECT_EQ(ref.model().nconmax, builtin->model().nconmax);
  EXPECT_EQ(ref.model().njmax, builtin->model().njmax);
  EXPECT_GT(ref.model().nconmax, 100);                         // 2.2.2's default
  EXPECT_EQ(ReferenceEnv("h1-walk-v0").model().nconmax, 100);  // h1 keeps the default
}

TEST(HbAssetsTest, MissingGeneratedCoursesAreReplacedByTheProjectsGeometry) {
  const auto assets = HumanoidBenchAssets();
  if (!assets) GTEST_SKIP() << NoAssetsMessage();
  if (fs::exists(*assets / "locomotion" / "generated_xml_hurdles.xml")) {
    GTEST_SKIP() << "this checkout has the generated hurdle file; nothing to substitute";
  }
  Env& env = ReferenceEnv("h1-hurdle-v0");
  EXPECT_TRUE(AnyContains(env.spec().patches, "generated_xml_hurdles.xml is missing"));
  EXPECT_GE(mj_name2id(&env.model(), mjOBJ_GEOM, "left_barrier_collision"), 0);
}

TEST(HbAssetsTest, KeyframesWithTrailingWhitespaceKeepTheirLength) {
  if (!HumanoidBenchAssets()) GTEST_SKIP() << NoAssetsMessage();
  Env& env = ReferenceEnv("h1hand-balance_hard-v0");
  EXPECT_TRUE(AnyContains(env.spec().patches, "whitespace"));
  EXPECT_EQ(env.model().nq, 76 + 14);
  EXPECT_EQ(env.spec().obs_dim, 177);  // docs/humanoid_bench.md §7
}

TEST(HbAssetsTest, DoorGravityCompensationIsEmulated) {
  const auto assets = HumanoidBenchAssets();
  if (!assets) GTEST_SKIP() << NoAssetsMessage();
  const LoadedModel lm = LoadHumanoidBenchEnv(*assets, "h1hand", "door");
  ASSERT_EQ(lm.gravcomp.size(), 1u);
  EXPECT_EQ(lm.gravcomp[0].body, mj_name2id(lm.model.get(), mjOBJ_BODY, "door_hatch"));
  EXPECT_EQ(lm.gravcomp[0].gravcomp, 1.0);
  // docs/humanoid_bench.md §5, patch 5: the hatch's mass.
  EXPECT_NEAR(lm.model->body_mass[lm.gravcomp[0].body], 2.1614, 1e-3);
}

}  // namespace
}  // namespace flam::sim
