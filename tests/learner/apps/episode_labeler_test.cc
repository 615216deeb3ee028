#include "learner/apps/episode_labeler.h"

#include <gtest/gtest.h>

#include "actors/sim/registry.h"
#include "common/seed.h"
#include "learner/apps/sim_env_adapter.h"

namespace flam::learner {
namespace {

struct Episode {
  std::vector<float> poses, task_reward;
};

// Zero-action steps of h1-stand-v0 until the robot falls (at most 300): poses s_0..s_T and task
// rewards.
Episode ZeroActionEpisode() {
  SimEnvAdapter env(sim::MakeEnv("h1-stand-v0"));
  std::vector<float> obs(env.obs_dim()), action(env.action_dim(), 0.0f), pose(env.pose_dim());
  Episode e;
  env.Reset(5, obs);
  env.WritePose(pose);
  e.poses.insert(e.poses.end(), pose.begin(), pose.end());
  for (int t = 0; t < 300; ++t) {
    const StepResult r = env.Step(action, obs);
    env.WritePose(pose);
    e.poses.insert(e.poses.end(), pose.begin(), pose.end());
    e.task_reward.push_back(static_cast<float>(r.reward));
    if (r.terminated) break;
  }
  return e;
}

TEST(FlamEpisodeLabelerTest, LabelsSegmentsAsTheRewardServiceWouldWithEquationSeven) {
  const Episode e = ZeroActionEpisode();
  const int steps = static_cast<int>(e.task_reward.size());
  // Short segments, so that the episode (the robot falls after about 60 steps) spans several.
  constexpr int kSeg = 25;
  ASSERT_GT(steps, 2 * kSeg) << "the episode must span three segments";
  FlamRewardSettings settings;
  settings.lambda = -1;  // the task's: 1 for stand (paper Table I)
  FlamEpisodeLabeler labeler(settings, "h1-stand-v0", kSeg, /*run_seed=*/9);
  EXPECT_EQ(labeler.params().lambda, 1.0);
  std::vector<float> reward(static_cast<size_t>(steps));
  const double stab_return = labeler.Label(4, e.poses, e.task_reward, reward);
  EXPECT_GE(stab_return, 0.0);

  // The second segment (steps kSeg..) labelled directly by the reward library, with the reward
  // service's seed for actor 0, episode 4, segment 1.
  auto prior = reward_service::MotionPrior::Load(settings.reward.prior);
  reward_service::SegmentLabeler direct(*prior, settings.reward.equations);
  const int n = std::min(kSeg, steps - kSeg);
  reward_service::SegmentRequest req;
  req.pose = std::span<const float>(e.poses).subspan(
      kSeg * msg::kRobotPoseDim, static_cast<size_t>(n + 1) * msg::kRobotPoseDim);
  req.task_reward = std::span<const float>(e.task_reward).subspan(kSeg, static_cast<size_t>(n));
  req.n_steps = n;
  req.params = labeler.params();
  req.seed = common::DeriveSeed(9, {0, 4, 1});
  std::vector<reward_service::SegmentLabels> out;
  direct.Label({&req, 1}, out);
  for (int t = 0; t < n; ++t) {
    ASSERT_FLOAT_EQ(reward[static_cast<size_t>(kSeg + t)], out[0].reward[static_cast<size_t>(t)])
        << t;
    // Eq. 7: R = R_T + lambda * q / l_e * R_S.
    const double q = labeler.params().q;
    ASSERT_NEAR(reward[static_cast<size_t>(kSeg + t)],
                e.task_reward[static_cast<size_t>(kSeg + t)] +
                    q / 1000.0 * out[0].stab_reward[static_cast<size_t>(t)],
                1e-5);
  }
}

TEST(FlamEpisodeLabelerTest, LambdaZeroKeepsTheTaskRewardExactlyAndStillMeasuresRS) {
  const Episode e = ZeroActionEpisode();
  FlamRewardSettings settings;
  settings.lambda = 0;
  FlamEpisodeLabeler labeler(settings, "h1-stand-v0", 145, 9);
  std::vector<float> reward(e.task_reward.size());
  const double stab_return = labeler.Label(0, e.poses, e.task_reward, reward);
  EXPECT_EQ(reward, e.task_reward);
  FlamRewardSettings flam = settings;
  flam.lambda = 1;
  FlamEpisodeLabeler with_lambda(flam, "h1-stand-v0", 145, 9);
  std::vector<float> flam_reward(e.task_reward.size());
  EXPECT_DOUBLE_EQ(with_lambda.Label(0, e.poses, e.task_reward, flam_reward), stab_return);
}

TEST(FlamEpisodeLabelerTest, ATaskWithoutEquationSevenConstantsIsAConfigError) {
  FlamRewardSettings settings;
  settings.lambda = -1;
  EXPECT_THROW(FlamEpisodeLabeler(settings, "dmc-cartpole-swingup-v0", 145, 1),
               common::ConfigError);
  // The default lambda (the task's) is 0 there: flam-train-local trains it on R_T alone.
  EXPECT_EQ(EffectiveLambda(settings.lambda, "dmc-cartpole-swingup-v0"), 0.0);
  EXPECT_EQ(EffectiveLambda(settings.lambda, "h1hand-crawl-v0"), 0.5);
  EXPECT_EQ(EffectiveLambda(0.25, "h1hand-crawl-v0"), 0.25);
}

TEST(FlamEpisodeLabelerTest, LeIsAThousandForEveryTaskAsInTheRewardService) {
  // Paper Table I and the official code: l_e = 1000 also for the 500-step push and basketball,
  // so R_S weighs the same here as in the distributed run.
  FlamRewardSettings settings;
  settings.lambda = -1;
  for (const char* task : {"h1hand-push-v0", "h1hand-basketball-v0", "h1-walk-v0"}) {
    FlamEpisodeLabeler labeler(settings, task, 145, 1);
    EXPECT_EQ(labeler.params().max_episode_length, common::kEq7EpisodeLength) << task;
    EXPECT_EQ(common::kEq7EpisodeLength, 1000);
  }
}

}  // namespace
}  // namespace flam::learner
