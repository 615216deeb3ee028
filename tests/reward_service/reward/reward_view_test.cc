#include "reward_service/reward/reward_view.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "render/video_writer.h"

namespace flam::reward_service {
namespace {

// A T-pose-like figure: the joints stacked above the pelvis, spread in y.
FrameView Figure() {
  FrameView v;
  for (int j = 0; j < kNumJoints; ++j) {
    v.mapped[static_cast<size_t>(j)] = {0, 0.05 * (j % 5) - 0.1, 0.2 + 0.07 * j};
  }
  v.reconstructed = v.mapped;
  v.marks.fill(-1);
  return v;
}

bool Near(const uint8_t* p, std::array<int, 3> rgb) {
  for (int c = 0; c < 3; ++c) {
    if (std::abs(p[c] - rgb[static_cast<size_t>(c)]) > 10) return false;
  }
  return true;
}

// The pixel a joint is drawn at, in the left (mapped) panel: the same projection as the view.
std::pair<int, int> LeftPanelPixel(const Vec3& p, const RewardViewOptions& o) {
  const double az = o.azimuth_deg * 3.14159265358979 / 180;
  const double scale = 0.85 * o.panel_height / 2.0;
  const double u = -std::sin(az) * p.x() + std::cos(az) * p.y();
  return {static_cast<int>(o.panel_width / 2.0 + u * scale),
          static_cast<int>(28 + 0.93 * o.panel_height - p.z() * scale)};
}

TEST(RewardViewTest, JointsAreColouredByWhatEquationFourFound) {
  FrameView v = Figure();
  v.marks[kPelvis] = 1;    // similar: green
  v.marks[kLeftKnee] = 0;  // not similar: red
  const RewardViewOptions o;
  const render::Image img = DrawRewardFrame(v, FrameScore{1, 0.16f, 0.0f}, 12, "ep 0 step 1", o);
  EXPECT_EQ(img.width, 2 * o.panel_width);
  EXPECT_EQ(img.height, 28 + o.panel_height + 44);
  const auto [px, py] = LeftPanelPixel(v.mapped[kPelvis], o);
  EXPECT_TRUE(Near(img.Pixel(px, py), {30, 160, 60}));
  const auto [kx, ky] = LeftPanelPixel(v.mapped[kLeftKnee], o);
  EXPECT_TRUE(Near(img.Pixel(kx, ky), {215, 45, 35}));
  // The same joint in the reconstruction's panel, one panel to the right.
  EXPECT_TRUE(Near(img.Pixel(kx + o.panel_width, ky), {215, 45, 35}));
}

TEST(RewardViewTest, AScoredFileBecomesAVideoOfEveryFrameAndAStrip) {
  ScoreOutput scored;
  for (int f = 0; f < 30; ++f) {
    scored.scores.push_back({12, 1.9f, 1.9f});
    scored.episode.push_back(0);
    scored.step.push_back(static_cast<size_t>(f + 1));
    FrameView v = Figure();
    v.mapped[kLeftWrist].z() += 0.01 * f;  // something moves
    scored.views.push_back(v);
  }
  const auto prefix =
      std::filesystem::temp_directory_path() / ("flam_reward_view_" + std::to_string(::getpid()));
  const RewardViewFiles files = WriteRewardView(scored, 12, prefix);
  const render::VideoInfo info = render::ProbeVideo(files.mp4);
  EXPECT_EQ(info.frames, 30);
  EXPECT_EQ(info.width, 640);
  EXPECT_TRUE(std::filesystem::exists(files.png));
  std::filesystem::remove(files.mp4);
  std::filesystem::remove(files.png);
  scored.views.pop_back();  // a score without its view
  EXPECT_THROW(WriteRewardView(scored, 12, prefix), std::invalid_argument);
}

}  // namespace
}  // namespace flam::reward_service
