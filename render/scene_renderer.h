// MuJoCo's own renderer (mjv_* scene, mjr_* OpenGL) drawing a model's state into an Image off
// screen: a camera that tracks a body (the pelvis by default, so a walking robot stays in frame),
// text overlaid at the top left, and extra markers (spheres, capsules) for pictures the model does
// not contain, such as the reward view's stick figures (docs/render.md).
//
// Needs a GlContext current on the calling thread; one renderer per thread. Rendering the same
// state twice gives the same pixels.
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <memory>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "render/image.h"
#include "render/render_error.h"

namespace flam::render {

struct CameraSettings {
  std::string track_body = "pelvis";      // followed body; "" or absent: a fixed look-at point
  std::array<double, 3> lookat{0, 0, 1};  // the point looked at without a tracked body (m)
  double distance = 3.5;                  // m from the look-at point
  double azimuth = 90;                    // deg; 90: the robot's left side (every task's object
                                          // sits beside it, not between robot and camera)
  double elevation = -15;                 // deg; negative looks down
  // With a tracked body: ChooseView may turn the camera when scenery hides the robot.
  bool avoid_occlusion = true;
};

struct RenderSettings {
  int width = 640;
  int height = 480;
  CameraSettings camera;
  // Colour every geom by its id instead of its material (MuJoCo's segmentation rendering), so that
  // BodyAt can say which body a pixel shows; geoms one sees through (alpha < 1) are left out. For
  // tests and masks; no overlay is drawn then.
  bool segmentation = false;
};

// One line of the overlay: a label and its value ("step", "120").
using OverlayLine = std::pair<std::string, std::string>;

// Extra geometry drawn into the scene, in world coordinates (m).
struct Marker {
  enum class Kind { kSphere, kCapsule };
  Kind kind = Kind::kSphere;
  std::array<double, 3> from{};  // the sphere's centre, or the capsule's first end
  std::array<double, 3> to{};    // the capsule's second end
  double radius = 0.03;
  std::array<float, 4> rgba{1, 1, 1, 1};
};

class SceneRenderer {
 public:
  // Copies `model` (its offscreen buffer is sized to the frame) and builds the GL resources. Throws
  // RenderError for a size below 16 or above 8192 pixels, or one that is not even (H.264's 4:2:0
  // needs even sizes), and for a tracked body the model lacks.
  SceneRenderer(const mjModel& model, const RenderSettings& settings);
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  // Draws `data` (positions current: after mj_forward or mj_step of the model it was built with),
  // then the markers and the overlay, into `out` (resized to the frame).
  void Render(const mjData& data, std::span<const OverlayLine> overlay,
              std::span<const Marker> markers, Image& out);

  // With `segmentation`: the model body that pixel (x, y) of the last frame shows, or -1 for the
  // background and for markers.
  int BodyAt(const Image& frame, int x, int y) const;

  // Picks the camera azimuth for an episode from its first state: the configured one when the
  // tracked body's subtree (the robot) fills at least 30% of the frame's central square from it,
  // else the first of azimuth + 45, + 90, ... deg that does (the high bar's frame stands
  // between the side view and the robot; see-through geoms do not count), else the
  // configured one. Returns the azimuth used from now on. Without a tracked body or with
  // avoid_occlusion off it keeps the configured azimuth.
  double ChooseView(const mjData& data);

  const RenderSettings& settings() const { return settings_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  RenderSettings settings_;
};

}  // namespace flam::render
