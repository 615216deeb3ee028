#include "actors/sim/registry.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace flam::sim {
namespace {

TEST(RegistryTest, ListsTheLocomotionTasksForBothRobotsTheManipulationTasksAndTheCartpole) {
  const auto ids = EnvIds();
  EXPECT_EQ(ids.size(), 2u * 14u + 7u + 1u);
  EXPECT_TRUE(std::is_sorted(ids.begin(), ids.end()));
  for (const char* id :
       {"h1-walk-v0", "h1hand-walk-v0", "h1-balance_hard-v0", "h1hand-pole-v0", "h1hand-door-v0",
        "h1hand-push-v0", "h1hand-cabinet-v0", "h1hand-truck-v0", "h1hand-package-v0",
        "h1hand-basketball-v0", "h1strong-highbar_hard-v0", "dmc-cartpole-swingup-v0"}) {
    EXPECT_TRUE(IsEnvId(id)) << id;
  }
  // Humanoid-Bench runs manipulation on the hand robot only, and highbar_hard on h1strong only.
  EXPECT_FALSE(IsEnvId("h1-push-v0"));
  EXPECT_FALSE(IsEnvId("h1hand-highbar_hard-v0"));
}

TEST(RegistryTest, AnUnknownIdIsAnErrorListingTheKnownOnes) {
  try {
    MakeEnv("h1-fly-v0");
    FAIL();
  } catch (const EnvError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("unknown task id 'h1-fly-v0'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("h1-walk-v0"), std::string::npos) << msg;
  }
}

TEST(RegistryTest, HandRobotsRunOnTheBuiltInModelsWithoutAssets) {
  for (const char* id : {"h1hand-walk-v0", "h1strong-highbar_hard-v0"}) {
    const auto env = MakeEnv(id);
    EXPECT_EQ(env->spec().action_dim, 61) << id;  // docs/humanoid_bench.md §1
    EXPECT_TRUE(env->spec().patches.empty()) << id;
    EXPECT_NE(env->spec().model_source.find("actors/scenes/"), std::string::npos);
  }
  EXPECT_EQ(MakeEnv("h1strong-highbar_hard-v0")->spec().robot, "h1strong");
}

TEST(RegistryTest, OnlyHumanoidTasksHaveARobotPoseForTheStabilizingReward) {
  EXPECT_TRUE(MakeEnv("h1-stand-v0")->spec().has_robot_pose());
  EXPECT_TRUE(MakeEnv("h1hand-walk-v0")->spec().has_robot_pose());
  EXPECT_FALSE(MakeEnv("dmc-cartpole-swingup-v0")->spec().has_robot_pose());
}

TEST(RegistryTest, AMissingAssetDirectoryIsAnErrorNotACrash) {
  EXPECT_THROW(MakeEnv("h1-walk-v0", {.assets_dir = "/nonexistent/assets"}), EnvError);
}

}  // namespace
}  // namespace flam::sim
