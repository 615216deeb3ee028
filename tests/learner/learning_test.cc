// TD-MPC2 learns, and this test can tell it from a TD-MPC2 that does not: the tiny configuration of
// bench/learning/cartpole_tiny.yaml trains on DeepMind Control's cart-pole swing-up
// (dmc-cartpole-swingup-v0: the pole starts hanging down, the reward is dense but swinging up and
// balancing takes hundreds of steps of credit assignment) for 20,000 env steps, and must reach an
// evaluation return far above both the untrained agent and the same configuration with its value
// learning broken. The bar comes from flam-bench-learning runs of those ablations (the README's
// learning section has the command and the numbers).
#include <gtest/gtest.h>

#include <filesystem>

#include "actors/sim/registry.h"
#include "common/config.h"
#include "common/log.h"
#include "learner/apps/sim_env_adapter.h"
#include "learner/apps/train_local_config.h"
#include "learner/tdmpc2/runtime.h"
#include "learner/train/trainer.h"

namespace flam::learner {
namespace {

TEST(LearningTest, TinyTdMpc2LearnsCartPoleSwingUp) {
  common::InitLogging("learning_test", "info");
  ConfigureRuntime(1, 1);  // one thread: the run is bit-for-bit reproducible
  const auto dir =
      std::filesystem::temp_directory_path() /
      ("flam_learning_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
  std::filesystem::remove_all(dir);
  TrainLocalConfig c = LoadTrainLocalFile((std::filesystem::path(FLAM_TEST_SOURCE_DIR) /
                                           "bench/learning/cartpole_tiny.yaml")
                                              .string())
                           .train;
  c.run.task = "dmc-cartpole-swingup-v0";
  c.steps = 20000;
  c.eval_freq = 5000;  // evaluations at 0, 5k, 10k, 15k and 20k, as the runs the bar comes from
  c.run.seed = 1;
  c.work_dir = dir.string();
  SimEnvAdapter env(sim::MakeEnv(c.run.task));
  Trainer trainer(c, env);
  EXPECT_EQ(trainer.seed_steps(), 2500);  // the reference's max(1000, 5 * 500)
  const TrainResult r = trainer.Run();
  ASSERT_EQ(r.evals.size(), 5u);
  const double initial = r.evals.front().mean_return;
  const double final_return = r.evals.back().mean_return;
  // Measured on this machine with flam-bench-learning (the README's learning section): at 20k
  // steps this configuration reaches 804 / 575 / 498 (seeds 1 / 2 / 3; seed 1 is this test, and it
  // is bit-for-bit reproducible with one thread); with value learning disabled (value_coef 0)
  // 271 / 76 (seeds 1 / 2), with frozen target Q-functions (tau 0) 312 (seed 1); untrained, 30-39.
  // The bar sits between the two groups with a margin of about 100 on each side.
  EXPECT_LT(initial, 60.0) << "the untrained agent should not swing the pole up";
  EXPECT_GT(final_return, 400.0) << "after " << r.env_steps << " steps";
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace flam::learner
