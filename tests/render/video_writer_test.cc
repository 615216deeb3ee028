#include "render/video_writer.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "render/render_error.h"

namespace flam::render {
namespace {

std::filesystem::path TempPath(const std::string& name) {
  return std::filesystem::temp_directory_path() / (std::to_string(::getpid()) + "_" + name);
}

Image Gradient(int w, int h, int t) {
  Image img(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      uint8_t* p = img.Pixel(x, y);
      p[0] = static_cast<uint8_t>(x * 4 + t * 8), p[1] = static_cast<uint8_t>(y * 4), p[2] = 128;
    }
  }
  return img;
}

TEST(VideoWriterTest, AnMp4DecodesToTheFramesWrittenAtTheirSize) {
  const auto path = TempPath("video_test.mp4");
  {
    VideoWriter writer(path, 64, 48, VideoSettings{.fps = 50});
    for (int t = 0; t < 37; ++t) writer.Write(Gradient(64, 48, t));
    writer.Close();
    EXPECT_EQ(writer.frames_written(), 37);
  }
  EXPECT_FALSE(std::filesystem::exists(path.string() + ".part"));
  const VideoInfo info = ProbeVideo(path);
  EXPECT_EQ(info.frames, 37);
  EXPECT_EQ(info.width, 64);
  EXPECT_EQ(info.height, 48);
  EXPECT_EQ(info.codec, "h264");
  EXPECT_NEAR(info.fps, 50.0, 1e-6);
  std::filesystem::remove(path);
}

TEST(VideoWriterTest, AnUnfinishedVideoIsNotLeftUnderItsName) {
  const auto path = TempPath("unfinished.mp4");
  {
    VideoWriter writer(path, 32, 32);
    writer.Write(Gradient(32, 32, 0));
    EXPECT_FALSE(std::filesystem::exists(path));
  }  // the destructor finishes it
  EXPECT_EQ(ProbeVideo(path).frames, 1);
  std::filesystem::remove(path);
}

TEST(VideoWriterTest, AnAbandonedVideoLeavesNoFileAtAll) {
  const auto path = TempPath("abandoned.mp4");
  {
    VideoWriter writer(path, 32, 32);
    writer.Write(Gradient(32, 32, 0));
    writer.Abandon();
    writer.Close();  // does nothing now
  }
  EXPECT_FALSE(std::filesystem::exists(path));
  EXPECT_FALSE(std::filesystem::exists(path.string() + ".part"));
}

TEST(VideoWriterTest, AMissingEncoderNamesTheDebianPackage) {
  try {
    VideoWriter writer(TempPath("x.mp4"), 32, 32, VideoSettings{.codec = "no-such-encoder"});
    FAIL();
  } catch (const RenderError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("no-such-encoder"));
    EXPECT_THAT(e.what(), ::testing::HasSubstr("libavcodec59"));
  }
}

TEST(VideoWriterTest, AFrameOfAnotherSizeOrAnOddSizeIsRefused) {
  EXPECT_THROW(VideoWriter(TempPath("odd.mp4"), 33, 32), RenderError);
  const auto path = TempPath("size.mp4");
  VideoWriter writer(path, 32, 32);
  EXPECT_THROW(writer.Write(Gradient(64, 32, 0)), RenderError);
  writer.Write(Gradient(32, 32, 0));
  writer.Close();
  std::filesystem::remove(path);
}

TEST(VideoWriterTest, AFileThatIsNotAVideoCannotBeProbed) {
  const auto path = TempPath("not_a_video.mp4");
  { std::ofstream(path) << "hello"; }
  EXPECT_THROW(ProbeVideo(path), RenderError);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace flam::render
