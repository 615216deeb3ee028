#include "learner/apps/eval_video.h"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <cmath>
#include <stdexcept>

#include "render/episode/episode_recorder.h"
#include "render/episode/episode_video.h"

namespace flam::learner {

EvalVideo::EvalVideo(const sim::Env& env, const std::filesystem::path& work_dir,
                     const EvalVideoSettings& settings)
    : env_(env), dir_(work_dir / "videos"), settings_(settings) {
  if (settings.video_width % 2 != 0 || settings.video_height % 2 != 0) {
    throw std::invalid_argument("video_width and video_height must be even");
  }
  recorder_ = std::make_unique<render::EpisodeRecorder>(
      render::EpisodeRenderSettings(env.spec(), settings.video_width, settings.video_height),
      render::EpisodeVideoSettings(env.spec()));
}

EvalVideo::~EvalVideo() = default;

bool EvalVideo::BeginEpisode(int64_t round, int64_t step) {
  if (settings_.video_every <= 0 || round % settings_.video_every != 0) return false;
  const std::vector<render::OverlayLine> header = {
      {"task", env_.spec().id}, {"evaluation", fmt::format("at {} env steps", step)}};
  if (!recorder_->Begin(env_.model(), dir_ / fmt::format("step-{:06d}.mp4", step), header)) {
    return false;
  }
  recorder_->Frame(env_.data(), 0, std::nan(""), 0);
  return true;
}

void EvalVideo::Frame(int t, double reward, double episode_return) {
  recorder_->Frame(env_.data(), t, reward, episode_return);
}

void EvalVideo::EndEpisode() {
  if (const auto path = recorder_->End()) {
    spdlog::info("evaluation video {} ({:.1f} s of rendering so far)", path->string(),
                 recorder_->seconds());
  }
}

}  // namespace flam::learner
