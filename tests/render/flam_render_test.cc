// flam-render as a user runs it: the binary, a headless machine, files it writes.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>

#include "actors/sim/registry.h"
#include "learner/tdmpc2/agent.h"
#include "render/video_writer.h"
#include "tests/learner/service/process_test_support.h"

namespace flam::render {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

struct Result {
  int exit_code = -1;
  std::string output;  // stdout and stderr
};

// Runs a command line through the shell (no DDS threads exist in this binary, so popen's fork is
// safe) and collects what it prints.
Result Shell(const std::string& command) {
  Result r;
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen((command + " 2>&1").c_str(), "r"), &pclose);
  if (!pipe) return r;
  std::array<char, 4096> buf{};
  while (fgets(buf.data(), buf.size(), pipe.get()) != nullptr) r.output += buf.data();
  const int status = pclose(pipe.release());
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

class FlamRenderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const char* bin = std::getenv("FLAM_BIN_DIR");
    ASSERT_NE(bin, nullptr) << "FLAM_BIN_DIR is not set (ctest sets it to <build>/bin)";
    bin_ = bin;
    dir_ = fs::temp_directory_path() /
           ("flam-render-" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "-" +
            std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string Render(const std::string& args) const {
    return (bin_ / "flam-render").string() + " --width 160 --height 120 " + args;
  }

  fs::path bin_, dir_;
};

TEST_F(FlamRenderTest, ARandomEpisodeOfTheH1BecomesAnMp4AndAContactSheet) {
  const fs::path mp4 = dir_ / "videos" / "walk.mp4";  // the directory does not exist yet
  const Result r =
      Shell(Render("--task h1-walk-v0 --policy random --steps 20 --out " + mp4.string()));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // The reset state and one frame per step (the random H1 falls after ~40 steps, not within 20).
  const VideoInfo info = ProbeVideo(mp4);
  EXPECT_EQ(info.frames, 21);
  EXPECT_EQ(info.width, 160);
  EXPECT_EQ(info.height, 120);
  EXPECT_NEAR(info.fps, 1.0 / sim::MakeEnv("h1-walk-v0")->spec().control_dt, 1e-6);
  EXPECT_TRUE(fs::exists(dir_ / "videos" / "walk.png"));
  EXPECT_THAT(r.output, HasSubstr("wrote " + mp4.string() + " (21 frames 160x120"));
}

TEST_F(FlamRenderTest, ALearnerCheckpointActsInTheVideo) {
  fs::create_directories(dir_ / "checkpoint-000001");
  learner::Agent agent(flam::testing::TinyAgentConfig(), {5, 1, 500}, 3);
  agent.SaveCheckpoint(dir_ / "checkpoint-000001" / "agent.pt");
  const fs::path mp4 = dir_ / "cartpole.mp4";
  const Result r =
      Shell(Render("--task dmc-cartpole-swingup-v0 --steps 30 --acting prior --policy " +
                   (dir_ / "checkpoint-000001").string() + " --out " + mp4.string()));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(ProbeVideo(mp4).frames, 31);
  EXPECT_THAT(r.output, HasSubstr("checkpoint-000001 (prior)"));
  // A checkpoint of other dims is refused with both sizes named.
  const Result wrong =
      Shell(Render("--task h1-walk-v0 --policy " + (dir_ / "checkpoint-000001").string() +
                   " --out " + (dir_ / "x.mp4").string()));
  EXPECT_EQ(wrong.exit_code, 1);
  EXPECT_THAT(wrong.output, HasSubstr("acts on obs_dim 5, action_dim 1"));
}

TEST_F(FlamRenderTest, ARecordedSegmentFileIsReplayed) {
  const fs::path csv = dir_ / "zero.csv";
  const Result env =
      Shell((bin_ / "flam-env").string() +
            " --task h1-stand-v0 --policy zero --episodes 2 --write-segments " + csv.string());
  ASSERT_EQ(env.exit_code, 0) << env.output;
  const fs::path mp4 = dir_ / "replay.mp4";
  const Result r = Shell(Render("--task h1-stand-v0 --segments " + csv.string() +
                                " --episode 1 --steps 12 --no-reward --out " + mp4.string()));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(ProbeVideo(mp4).frames, 13);
  const Result missing = Shell(Render("--task h1-stand-v0 --segments " + csv.string() +
                                      " --episode 5 --out " + mp4.string()));
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_THAT(missing.output, HasSubstr("has 2 episode(s); --episode 5 is not one of them"));
}

TEST_F(FlamRenderTest, WithoutEglItSaysWhichPackagesToInstallAndWritesNothing) {
  const fs::path mp4 = dir_ / "none.mp4";
  const Result r = Shell("FLAM_EGL_LIBRARY=/nonexistent/libEGL.so.1 " +
                         Render("--task h1-walk-v0 --policy zero --steps 5 --out " + mp4.string()));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.output,
              HasSubstr("install the Debian packages libegl1 libegl-mesa0 libgl1-mesa-dri"));
  EXPECT_FALSE(fs::exists(mp4));
}

TEST_F(FlamRenderTest, AnOddFrameSizeIsRefused) {
  const Result r =
      Shell((bin_ / "flam-render").string() + " --task h1-walk-v0 --width 161 --height 120 --out " +
            (dir_ / "a.mp4").string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.output, HasSubstr("must be even"));
}

}  // namespace
}  // namespace flam::render
