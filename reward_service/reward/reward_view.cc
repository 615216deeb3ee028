#include "reward_service/reward/reward_view.h"

#include <fmt/format.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "render/canvas.h"
#include "render/video_writer.h"
#include "reward_service/skeleton/skeleton.h"

namespace flam::reward_service {
namespace {

using render::Rgb;

constexpr int kTitleHeight = 28;    // px above the figures
constexpr int kCaptionHeight = 44;  // px below them
constexpr Rgb kBackground = {246, 246, 246};
constexpr Rgb kFloor = {190, 190, 190};
constexpr Rgb kText = {30, 30, 30};
constexpr Rgb kMappedBone = {70, 95, 150};
constexpr Rgb kReconBone = {160, 100, 50};
constexpr Rgb kSimilar = {30, 160, 60};
constexpr Rgb kNotSimilar = {215, 45, 35};
constexpr Rgb kNotCompared = {150, 150, 150};

// One stick figure in a panel whose top-left corner is (ox, oy): an orthographic view from
// `azimuth` (rad), the pelvis at the panel's horizontal centre, z = 0 on the floor line.
void DrawFigure(render::Image& img, int ox, int oy, const RewardViewOptions& o,
                const std::array<Vec3, kNumJoints>& p, const JointMarks& marks, Rgb bone) {
  const double az = o.azimuth_deg * std::numbers::pi / 180;
  const double scale = 0.85 * o.panel_height / 2.0;  // px per m: 2 m fill 85% of the height
  const double floor_y = oy + 0.93 * o.panel_height;
  auto project = [&](const Vec3& v) {
    const double u = -std::sin(az) * v.x() + std::cos(az) * v.y();  // screen right
    return std::pair<double, double>(ox + o.panel_width / 2.0 + u * scale, floor_y - v.z() * scale);
  };
  render::DrawLine(img, ox + 10, floor_y, ox + o.panel_width - 10, floor_y, 2, kFloor);
  const double width = std::max(3.0, o.panel_height / 90.0);
  for (int j = 1; j < kNumJoints; ++j) {
    const auto [x0, y0] = project(p[static_cast<size_t>(kParents[static_cast<size_t>(j)])]);
    const auto [x1, y1] = project(p[static_cast<size_t>(j)]);
    render::DrawLine(img, x0, y0, x1, y1, width, bone);
  }
  for (int j = 0; j < kNumJoints; ++j) {
    const auto [x, y] = project(p[static_cast<size_t>(j)]);
    const int8_t m = marks[static_cast<size_t>(j)];
    render::DrawDisc(img, x, y, m < 0 ? width * 0.8 : width * 1.6,
                     m < 0 ? kNotCompared : (m > 0 ? kSimilar : kNotSimilar));
  }
}

}  // namespace

render::Image DrawRewardFrame(const FrameView& view, const FrameScore& score, int joints_compared,
                              const std::string& caption, const RewardViewOptions& o) {
  render::Image img(2 * o.panel_width, kTitleHeight + o.panel_height + kCaptionHeight);
  render::FillRect(img, 0, 0, img.width, img.height, kBackground);
  const char* titles[2] = {"mapped human pose", "prior's reconstruction"};
  for (int k = 0; k < 2; ++k) {
    const int x = k * o.panel_width + (o.panel_width - render::TextWidth(titles[k], 2)) / 2;
    render::DrawText(img, x, 4, titles[k], kText, 2);
  }
  render::DrawLine(img, o.panel_width, kTitleHeight, o.panel_width, kTitleHeight + o.panel_height,
                   1, kFloor);
  DrawFigure(img, 0, kTitleHeight, o, view.mapped, view.marks, kMappedBone);
  DrawFigure(img, o.panel_width, kTitleHeight, o, view.reconstructed, view.marks, kReconBone);
  const std::string line = fmt::format("{}  R_S {:.3f}  F_S {:.2f}  similar {}/{}", caption,
                                       score.r_s, score.f_s, score.similar_joints, joints_compared);
  const int y = kTitleHeight + o.panel_height + 2;
  render::DrawText(img, 8, y, line, kText, 2);
  render::DrawText(img, 8, y + 24, "joints: green similar, red not similar, grey not compared",
                   kText, 1);
  return img;
}

RewardViewFiles WriteRewardView(const ScoreOutput& scored, int joints_compared,
                                const std::filesystem::path& prefix, const RewardViewOptions& o) {
  if (scored.views.size() != scored.scores.size() || scored.scores.empty()) {
    throw std::invalid_argument("the reward view needs a score of every frame with its view");
  }
  RewardViewFiles files{prefix.string() + "_view.mp4", prefix.string() + "_view.png"};
  const size_t n = scored.scores.size();
  const std::vector<size_t> strip_at = render::EvenlySpaced(o.strip_frames, n);
  std::vector<render::Image> strip_frames;
  render::VideoSettings vs;
  vs.fps = o.fps;
  std::unique_ptr<render::VideoWriter> video;
  for (size_t f = 0; f < n; ++f) {
    const std::string caption = fmt::format("ep {} step {}", scored.episode[f], scored.step[f]);
    render::Image img =
        DrawRewardFrame(scored.views[f], scored.scores[f], joints_compared, caption, o);
    if (!video) video = std::make_unique<render::VideoWriter>(files.mp4, img.width, img.height, vs);
    video->Write(img);
    if (std::find(strip_at.begin(), strip_at.end(), f) != strip_at.end()) {
      strip_frames.push_back(std::move(img));
    }
  }
  video->Close();
  // Rows of four frames, each at half size.
  render::WritePng(render::ContactSheet(strip_frames, 4, o.panel_width), files.png);
  return files;
}

}  // namespace flam::reward_service
