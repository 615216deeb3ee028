#include "render/scene_renderer.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "actors/sim/registry.h"
#include "render/gl_context.h"
#include "tests/actors/test_support.h"

namespace flam::render {
namespace {

class SceneRendererTest : public ::testing::Test {
 protected:
  // One context for the whole binary, on the thread gtest runs every test on.
  void SetUp() override { static const GlContext context; }

  // Steps `env` from Reset(seed) for `steps` steps of a fixed action pattern (no RNG of its own).
  static void Play(sim::Env& env, uint64_t seed, int steps) {
    env.Reset(seed);
    std::vector<float> action(env.spec().action_dim);
    for (int t = 0; t < steps; ++t) {
      for (size_t i = 0; i < action.size(); ++i) action[i] = 0.3f * ((t + i) % 3 == 0 ? 1 : -1);
      if (env.Step(action).terminated) break;
    }
  }
};

TEST_F(SceneRendererTest, TheKeyframeRendersAPictureNotABlankFrame) {
  auto env = sim::MakeEnv("h1-walk-v0");
  env->Reset(1);
  SceneRenderer renderer(env->model(), {});
  Image frame;
  const std::vector<OverlayLine> overlay = {{"step", "0"}, {"reward", "0.00"}};
  renderer.Render(env->data(), overlay, {}, frame);
  if (const char* dir = std::getenv("FLAM_TEST_IMAGES"))
    WritePng(frame, std::string(dir) + "/keyframe.png");
  ASSERT_EQ(frame.width, 640);
  ASSERT_EQ(frame.height, 480);
  // A blank or single-colour frame has variance 0; the floor's checker, the sky and the robot give
  // far more (about 1,400 at this view).
  EXPECT_GT(PixelVariance(frame), 200.0);
}

// The robot's bodies fill the middle of the frame, at the start and after it has moved: the camera
// follows the pelvis.
TEST_F(SceneRendererTest, TheTrackingCameraKeepsTheRobotInTheCentre) {
  auto env = sim::MakeEnv("h1-walk-v0");
  RenderSettings settings;
  settings.width = 320;
  settings.height = 240;
  settings.segmentation = true;
  SceneRenderer renderer(env->model(), settings);
  Image frame;
  auto robot_share_of_centre = [&]() {
    int robot = 0, total = 0;
    for (int y = 100; y < 140; ++y) {
      for (int x = 150; x < 170; ++x, ++total) robot += renderer.BodyAt(frame, x, y) > 0;
    }
    return double(robot) / total;
  };
  env->Reset(1);
  renderer.Render(env->data(), {}, {}, frame);
  EXPECT_GT(robot_share_of_centre(), 0.8);

  // The same robot moved 6 m along x and 4 m along y: still in the centre.
  std::vector<double> qpos(env->qpos().begin(), env->qpos().end());
  qpos[0] += 6.0;
  qpos[1] += 4.0;
  std::vector<double> qvel(env->model().nv, 0.0);
  env->SetStateAndEvaluate(qpos, qvel);
  renderer.Render(env->data(), {}, {}, frame);
  EXPECT_GT(robot_share_of_centre(), 0.8);

  // A fixed camera looking at the origin no longer sees it there.
  RenderSettings fixed = settings;
  fixed.camera.track_body = "";
  fixed.camera.lookat = {0, 0, 1};
  SceneRenderer fixed_renderer(env->model(), fixed);
  fixed_renderer.Render(env->data(), {}, {}, frame);
  int robot = 0;
  for (int y = 100; y < 140; ++y) {
    for (int x = 150; x < 170; ++x) robot += fixed_renderer.BodyAt(frame, x, y) > 0;
  }
  EXPECT_EQ(robot, 0);
}

TEST_F(SceneRendererTest, DifferentStepsGiveDifferentFramesAndASeedRendersBitIdenticallyTwice) {
  RenderSettings settings;
  settings.width = 160;
  settings.height = 120;
  auto render_after = [&](int steps) {
    auto env = sim::MakeEnv("h1-walk-v0");
    Play(*env, 7, steps);
    SceneRenderer renderer(env->model(), settings);
    Image frame;
    renderer.Render(env->data(), std::vector<OverlayLine>{{"step", std::to_string(steps)}}, {},
                    frame);
    return frame;
  };
  const Image a = render_after(20), b = render_after(20), c = render_after(40);
  EXPECT_EQ(a.rgb, b.rgb);
  EXPECT_NE(a.rgb, c.rgb);
}

TEST_F(SceneRendererTest, MarkersAreDrawnWhereTheyAre) {
  auto env = sim::MakeEnv("h1-walk-v0");
  env->Reset(1);
  RenderSettings settings;
  settings.width = 160;
  settings.height = 120;
  settings.camera.azimuth = 90;  // looking along +y: the marker below sits between camera and robot
  SceneRenderer renderer(env->model(), settings);
  Image plain, marked;
  renderer.Render(env->data(), {}, {}, plain);
  // A large red sphere between the camera and the robot covers the middle of the frame.
  const std::vector<Marker> markers = {
      {Marker::Kind::kSphere,
       {env->data().xpos[3], env->data().xpos[4] - 1.5, env->data().xpos[5]},
       {},
       0.4,
       {1, 0, 0, 1}}};
  renderer.Render(env->data(), {}, markers, marked);
  const uint8_t* p = marked.Pixel(80, 60);
  EXPECT_GT(p[0], 120);
  EXPECT_LT(p[1], 60);
  EXPECT_NE(plain.rgb, marked.rgb);
}

TEST_F(SceneRendererTest, ChooseViewTurnsTheCameraOnlyWhenTheRobotIsHidden) {
  RenderSettings settings;
  settings.width = 96;
  settings.height = 72;
  auto walk = sim::MakeEnv("h1-walk-v0");
  walk->Reset(1);
  EXPECT_EQ(SceneRenderer(walk->model(), settings).ChooseView(walk->data()), 90.0);
  // The high bar's frame stands between the hanging robot and the side view: turned by 45 deg.
  auto bar = sim::MakeEnv("h1strong-highbar_hard-v0");
  bar->Reset(1);
  EXPECT_EQ(SceneRenderer(bar->model(), settings).ChooseView(bar->data()), 135.0);
  settings.camera.avoid_occlusion = false;
  EXPECT_EQ(SceneRenderer(bar->model(), settings).ChooseView(bar->data()), 90.0);
}

TEST_F(SceneRendererTest, AnOddSizeOrAnUnknownTrackedBodyIsRefusedWithTheReason) {
  auto env = sim::MakeEnv("h1-walk-v0");
  RenderSettings odd;
  odd.width = 641;
  EXPECT_THROW(SceneRenderer(env->model(), odd), RenderError);
  RenderSettings unknown;
  unknown.camera.track_body = "no_such_body";
  try {
    SceneRenderer renderer(env->model(), unknown);
    FAIL();
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_body"), std::string::npos);
  }
}

// Every task's scene, built-in and (with ../shared) Humanoid-Bench's own files, renders a picture
// with the robot in the middle of it, once ChooseView has found a view that scenery does not block
// (from the default azimuth it does in highbar_hard).
class EverySceneTest : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override { static const GlContext context; }

  static void ExpectRobotInPicture(const sim::Env& env) {
    RenderSettings settings;
    settings.width = 96;
    settings.height = 72;
    const bool robot = env.spec().has_robot_pose();
    if (!robot) settings.camera.track_body = "";
    Image frame;
    SceneRenderer renderer(env.model(), settings);
    renderer.ChooseView(env.data());
    renderer.Render(env.data(), {}, {}, frame);
    EXPECT_GT(PixelVariance(frame), 100.0) << env.spec().id;
    if (!robot) return;
    settings.segmentation = true;
    SceneRenderer segmenting(env.model(), settings);
    segmenting.ChooseView(env.data());
    segmenting.Render(env.data(), {}, {}, frame);
    // The centre pixel shows one of the robot's bodies (descendants of the pelvis).
    const int body = segmenting.BodyAt(frame, 48, 36);
    const int pelvis = mj_name2id(&env.model(), mjOBJ_BODY, "pelvis");
    ASSERT_GE(pelvis, 0);
    int b = body;
    while (b > 0 && b != pelvis) b = env.model().body_parentid[b];
    EXPECT_EQ(b, pelvis) << env.spec().id << ": the centre shows body " << body;
  }
};

TEST_P(EverySceneTest, TheBuiltInSceneRenders) {
  auto env = sim::MakeEnv(GetParam());
  env->Reset(1);
  ExpectRobotInPicture(*env);
}

// Humanoid-Bench's mesh models take seconds each to compile: one locomotion scene per robot and the
// manipulation scenes with large objects.
class MeshSceneTest : public EverySceneTest {};

TEST_P(MeshSceneTest, HumanoidBenchsOwnSceneRenders) {
  const auto assets = sim::testing::HumanoidBenchAssets();
  if (!assets) GTEST_SKIP() << sim::testing::NoAssetsMessage();
  sim::EnvOptions options;
  options.assets_dir = *assets;
  auto env = sim::MakeEnv(GetParam(), options);
  env->Reset(1);
  ExpectRobotInPicture(*env);
}

INSTANTIATE_TEST_SUITE_P(MeshScenes, MeshSceneTest,
                         ::testing::Values("h1-walk-v0", "h1hand-door-v0", "h1hand-cabinet-v0",
                                           "h1hand-truck-v0", "h1strong-highbar_hard-v0"),
                         sim::testing::IdParamName);

INSTANTIATE_TEST_SUITE_P(Tasks, EverySceneTest, ::testing::ValuesIn(sim::EnvIds()),
                         sim::testing::IdParamName);

}  // namespace
}  // namespace flam::render
