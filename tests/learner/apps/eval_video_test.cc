#include "learner/apps/eval_video.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <vector>

#include "actors/sim/registry.h"
#include "learner/apps/sim_env_adapter.h"
#include "render/video_writer.h"

namespace flam::learner {
namespace {

TEST(EvalVideoTest, EveryNthRoundsFirstEpisodeBecomesAVideoNamedAfterItsStep) {
  SimEnvAdapter env(sim::MakeEnv("h1-stand-v0"));
  const auto dir =
      std::filesystem::temp_directory_path() / ("flam_eval_video_" + std::to_string(::getpid()));
  EvalVideoSettings settings;
  settings.video_every = 2;
  settings.video_width = 96;
  settings.video_height = 64;
  EvalVideo video(env.env(), dir, settings);
  std::vector<float> obs(env.obs_dim()), action(env.action_dim(), 0.0f);
  for (int64_t round = 0; round < 3; ++round) {
    env.Reset(7, obs);
    const bool watched = video.BeginEpisode(round, 1000 * round);
    EXPECT_EQ(watched, round % 2 == 0) << round;
    if (!watched) continue;
    double ret = 0;
    for (int t = 1; t <= 10; ++t) {
      const StepResult r = env.Step(action, obs);
      ret += r.reward;
      video.Frame(t, r.reward, ret);
    }
    video.EndEpisode();
  }
  for (const char* name : {"step-000000.mp4", "step-002000.mp4"}) {
    const render::VideoInfo info = render::ProbeVideo(dir / "videos" / name);
    EXPECT_EQ(info.frames, 11) << name;  // the reset state and 10 steps
    EXPECT_EQ(info.width, 96);
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "videos" / "step-001000.mp4"));
  std::filesystem::remove_all(dir);
}

TEST(EvalVideoTest, OddSizesAreRefused) {
  SimEnvAdapter env(sim::MakeEnv("h1-stand-v0"));
  EvalVideoSettings settings;
  settings.video_width = 97;
  EXPECT_THROW(EvalVideo(env.env(), "/tmp", settings), std::invalid_argument);
}

}  // namespace
}  // namespace flam::learner
