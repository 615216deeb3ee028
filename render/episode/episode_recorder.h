// Records an episode while it is being played, one frame per state, into an MP4: the evaluation
// videos of flam-actor --eval and flam-train-local (docs/render.md). Rendering is an extra: when
// it fails (no EGL, no encoder, a full disk) the recorder logs why once, turns itself off and the
// caller's episode, evaluation or training goes on as if it had never been asked for.
//
// Single-threaded: the GL context is made on the thread of the first Begin, and every call must
// come from that thread.
#pragma once

#include <mujoco/mujoco.h>

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "render/scene_renderer.h"
#include "render/video_writer.h"

namespace flam::render {

class GlContext;

// The caption of one frame: the header lines, then step, the reward of the transition into the
// state, the return so far and, when known, R_S and the similar joints. Row 0 (the reset state)
// has no reward: pass NaN.
std::vector<OverlayLine> FrameCaption(const std::vector<OverlayLine>& header, int step,
                                      double reward, double episode_return,
                                      std::optional<double> r_s = std::nullopt,
                                      std::optional<std::pair<int, int>> similar = std::nullopt);

class EpisodeRecorder {
 public:
  EpisodeRecorder(RenderSettings render, VideoSettings video);
  ~EpisodeRecorder();
  EpisodeRecorder(const EpisodeRecorder&) = delete;
  EpisodeRecorder& operator=(const EpisodeRecorder&) = delete;

  // Starts a video of `model`'s episode at `mp4` (its directory is created). False when the
  // recorder is off, or turned off now because rendering failed.
  bool Begin(const mjModel& model, const std::filesystem::path& mp4,
             std::vector<OverlayLine> header);
  // One frame of the current state (positions current). No-op when no video is open.
  void Frame(const mjData& data, int step, double reward, double episode_return);
  // Finishes the video; its path, or nullopt when none was open or it failed.
  std::optional<std::filesystem::path> End();

  bool enabled() const { return enabled_; }
  bool recording() const { return video_ != nullptr; }
  // Seconds spent rendering and encoding, over every episode recorded.
  double seconds() const { return seconds_; }

 private:
  void Disable(const std::string& why);

  RenderSettings render_;
  VideoSettings video_settings_;
  std::unique_ptr<GlContext> gl_;
  std::unique_ptr<SceneRenderer> renderer_;
  const mjModel* model_ = nullptr;  // the renderer's model
  std::unique_ptr<VideoWriter> video_;
  std::vector<OverlayLine> header_;
  Image frame_;
  bool enabled_ = true;
  bool view_chosen_ = false;  // ChooseView ran on this episode's first frame
  double seconds_ = 0;
};

}  // namespace flam::render
