// What the reward sees (flam-reward --score FILE --render): per scored frame, the mapped human pose
// beside the prior's reconstruction of it, as stick figures, each joint coloured by Eq. 4's verdict
// (green similar, red not similar, grey not compared), captioned with R_S, F_S and the similar
// joints; written as an MP4 and a PNG strip of evenly spaced frames (docs/render.md).
#pragma once

#include <filesystem>
#include <string>

#include "render/image.h"
#include "reward_service/reward/score_file.h"

namespace flam::reward_service {

struct RewardViewOptions {
  int panel_width = 320;    // each figure's panel (px, even)
  int panel_height = 360;   // the figure's area, captions excluded (px, even)
  double azimuth_deg = 35;  // view direction about z, from the front (+x) towards the left (+y)
  int strip_frames = 8;     // frames on the PNG strip (rows of four, at half size)
  double fps = 50;          // the control rate: the video plays in real time
};

// One frame: mapped pose (left) and reconstruction (right), `caption` under them.
render::Image DrawRewardFrame(const FrameView& view, const FrameScore& score, int joints_compared,
                              const std::string& caption, const RewardViewOptions& options);

struct RewardViewFiles {
  std::filesystem::path mp4, png;
};

// Writes `<prefix>_view.mp4` (every scored frame) and `<prefix>_view.png` (a strip). `scored` must
// carry views (SegmentLabeler::set_keep_views). Throws render::RenderError or std::runtime_error.
RewardViewFiles WriteRewardView(const ScoreOutput& scored, int joints_compared,
                                const std::filesystem::path& prefix,
                                const RewardViewOptions& options = {});

}  // namespace flam::reward_service
