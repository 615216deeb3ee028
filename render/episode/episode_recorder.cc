#include "render/episode/episode_recorder.h"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>

#include "render/gl_context.h"

namespace flam::render {

std::vector<OverlayLine> FrameCaption(const std::vector<OverlayLine>& header, int step,
                                      double reward, double episode_return,
                                      std::optional<double> r_s,
                                      std::optional<std::pair<int, int>> similar) {
  std::vector<OverlayLine> lines = header;
  const bool first = std::isnan(reward);
  lines.emplace_back("step", std::to_string(step));
  lines.emplace_back("reward", first ? "-" : fmt::format("{:.3f}", reward));
  lines.emplace_back("return", fmt::format("{:.1f}", episode_return));
  if (r_s) lines.emplace_back("R_S", first ? "-" : fmt::format("{:.3f}", *r_s));
  if (similar) {
    lines.emplace_back("similar joints",
                       first ? "-" : fmt::format("{} / {}", similar->first, similar->second));
  }
  return lines;
}

EpisodeRecorder::EpisodeRecorder(RenderSettings render, VideoSettings video)
    : render_(std::move(render)), video_settings_(std::move(video)) {}

EpisodeRecorder::~EpisodeRecorder() {
  if (video_) End();
}

void EpisodeRecorder::Disable(const std::string& why) {
  spdlog::warn("evaluation videos are off for the rest of this run: {}", why);
  enabled_ = false;
  if (video_) {
    video_->Abandon();  // no truncated video under the final name
    video_.reset();
  }
  renderer_.reset();
}

bool EpisodeRecorder::Begin(const mjModel& model, const std::filesystem::path& mp4,
                            std::vector<OverlayLine> header) {
  if (!enabled_) return false;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    if (video_) End();
    if (!gl_) gl_ = std::make_unique<GlContext>();
    if (!renderer_ || model_ != &model) {
      renderer_ = std::make_unique<SceneRenderer>(model, render_);
      model_ = &model;
    }
    if (mp4.has_parent_path()) std::filesystem::create_directories(mp4.parent_path());
    video_ = std::make_unique<VideoWriter>(mp4, render_.width, render_.height, video_settings_);
  } catch (const std::exception& e) {
    Disable(e.what());
    return false;
  }
  header_ = std::move(header);
  view_chosen_ = false;
  seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return true;
}

void EpisodeRecorder::Frame(const mjData& data, int step, double reward, double episode_return) {
  if (!video_) return;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    if (!view_chosen_) {
      renderer_->ChooseView(data);
      view_chosen_ = true;
    }
    renderer_->Render(data, FrameCaption(header_, step, reward, episode_return), {}, frame_);
    video_->Write(frame_);
  } catch (const std::exception& e) {
    Disable(e.what());
    return;
  }
  seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::optional<std::filesystem::path> EpisodeRecorder::End() {
  if (!video_) return std::nullopt;
  const auto t0 = std::chrono::steady_clock::now();
  std::filesystem::path written = video_->path();
  try {
    video_->Close();
  } catch (const std::exception& e) {
    Disable(e.what());
    return std::nullopt;
  }
  video_.reset();
  seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return written;
}

}  // namespace flam::render
