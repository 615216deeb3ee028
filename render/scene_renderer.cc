#include "render/scene_renderer.h"

#include <fmt/format.h>

#include <cstring>

#include "actors/sim/mujoco_util.h"
#include "render/gl_context.h"

namespace flam::render {

namespace {

// The model body of scene geom `segment` (mjRND_IDCOLOR's segid), or -1.
int SegmentBody(const mjvScene& scene, const mjModel& model, int segment) {
  for (int i = 0; segment >= 0 && i < scene.ngeom; ++i) {
    const mjvGeom& g = scene.geoms[i];
    if (g.segid != segment) continue;
    if (g.objtype != mjOBJ_GEOM || g.objid < 0 || g.objid >= model.ngeom) return -1;
    return model.geom_bodyid[g.objid];
  }
  return -1;
}

// Segmentation shows what a viewer sees, so geoms one sees through (alpha below 1: glass walls,
// the door's frame panels) are left out of the scene before it is drawn.
void DropSeeThroughGeoms(mjvScene& scene) {
  int kept = 0;
  for (int i = 0; i < scene.ngeom; ++i) {
    if (scene.geoms[i].rgba[3] >= 0.99f) scene.geoms[kept++] = scene.geoms[i];
  }
  scene.ngeom = kept;
}

// The segid a pixel of a segmentation frame shows: mjRND_IDCOLOR paints a scene geom in the colour
// segid + 1 as a 24-bit number, red lowest.
int PixelSegment(const uint8_t* p) { return (p[0] | (p[1] << 8) | (p[2] << 16)) - 1; }

}  // namespace

struct SceneRenderer::Impl {
  mjModel* model = nullptr;  // the renderer's own copy
  mjvScene scene;
  mjvCamera camera;
  mjvOption option;
  mjrContext context;
  std::vector<uint8_t> bottom_up;  // mjr_readPixels' row order
  int tracked_body = -1;           // the look-at point follows this body's subtree centre of mass

  // The scene of `data`: the look-at point on the tracked body, MuJoCo's geoms, and (segmenting)
  // without the see-through ones.
  void Update(const mjData& data) {
    if (tracked_body >= 0) {
      for (int i = 0; i < 3; ++i) camera.lookat[i] = data.subtree_com[3 * tracked_body + i];
    }
    // mjv_updateScene reads the state only; its signature predates const correctness.
    mjv_updateScene(model, const_cast<mjData*>(&data), &option, nullptr, &camera, mjCAT_ALL,
                    &scene);
    if (scene.flags[mjRND_SEGMENT]) DropSeeThroughGeoms(scene);
  }

  Impl() {
    mjv_defaultScene(&scene);
    mjv_defaultCamera(&camera);
    mjv_defaultOption(&option);
    mjr_defaultContext(&context);
  }
  ~Impl() {
    mjr_freeContext(&context);
    mjv_freeScene(&scene);
    if (model != nullptr) mj_deleteModel(model);
  }
};

SceneRenderer::SceneRenderer(const mjModel& model, const RenderSettings& settings)
    : impl_(std::make_unique<Impl>()), settings_(settings) {
  const int w = settings.width, h = settings.height;
  if (w < 16 || h < 16 || w > 8192 || h > 8192 || w % 2 != 0 || h % 2 != 0) {
    throw RenderError(fmt::format(
        "frame size {}x{}: width and height must be even numbers from 16 to 8192", w, h));
  }
  Impl& r = *impl_;
  r.model = mj_copyModel(nullptr, &model);
  r.model->vis.global.offwidth = w;
  r.model->vis.global.offheight = h;
  constexpr int kMaxGeoms = 10000;  // the model's geoms, contacts drawn and the markers
  mjv_makeScene(r.model, &r.scene, kMaxGeoms);
  sim::InstallMujocoHandlers();  // mjr_makeContext's errors (no GL, too old a GL) would exit()
  try {
    // Overlay text about 1/30 of the frame's height: MuJoCo's font scales 50, 100 or 150.
    const int font = h <= 240 ? mjFONTSCALE_50 : (h < 480 ? mjFONTSCALE_100 : mjFONTSCALE_150);
    mjr_makeContext(r.model, &r.context, font);
  } catch (const sim::MujocoError& e) {
    throw RenderError(std::string("MuJoCo could not use the OpenGL context (is a GlContext current "
                                  "on this thread?): ") +
                      e.what());
  }
  mjr_setBuffer(mjFB_OFFSCREEN, &r.context);
  if (r.context.currentBuffer != mjFB_OFFSCREEN || r.context.offWidth < w ||
      r.context.offHeight < h) {
    throw RenderError(fmt::format("the OpenGL context has no {}x{} offscreen buffer", w, h));
  }
  const CameraSettings& c = settings.camera;
  const int body =
      c.track_body.empty() ? -1 : mj_name2id(r.model, mjOBJ_BODY, c.track_body.c_str());
  if (!c.track_body.empty() && body < 0) {
    throw RenderError("the camera should track body '" + c.track_body + "', which the model lacks");
  }
  // A free camera whose look-at point Render sets: MuJoCo's own tracking camera eases towards the
  // body frame by frame, so a single frame (or the first ones) would not show it.
  r.camera.type = mjCAMERA_FREE;
  r.tracked_body = body;
  for (int i = 0; i < 3; ++i) r.camera.lookat[i] = c.lookat[i];
  if (settings.segmentation) {
    r.scene.flags[mjRND_SEGMENT] = 1;
    r.scene.flags[mjRND_IDCOLOR] = 1;
  }
  r.camera.distance = c.distance;
  r.camera.azimuth = c.azimuth;
  r.camera.elevation = c.elevation;
  r.bottom_up.resize(size_t(w) * h * 3);
}

SceneRenderer::~SceneRenderer() = default;

void SceneRenderer::Render(const mjData& data, std::span<const OverlayLine> overlay,
                           std::span<const Marker> markers, Image& out) {
  Impl& r = *impl_;
  const int w = settings_.width, h = settings_.height;
  r.Update(data);
  for (const Marker& m : markers) {
    if (r.scene.ngeom >= r.scene.maxgeom) break;
    mjvGeom* g = &r.scene.geoms[r.scene.ngeom++];
    const mjtNum size[3] = {m.radius, m.radius, m.radius};
    const mjtNum pos[3] = {m.from[0], m.from[1], m.from[2]};
    mjv_initGeom(g, mjGEOM_SPHERE, size, pos, nullptr, m.rgba.data());
    if (m.kind == Marker::Kind::kCapsule) {
      mjv_makeConnector(g, mjGEOM_CAPSULE, m.radius, m.from[0], m.from[1], m.from[2], m.to[0],
                        m.to[1], m.to[2]);
    }
    g->category = mjCAT_DECOR;
  }
  const mjrRect viewport = {0, 0, w, h};
  mjr_render(viewport, &r.scene, &r.context);
  if (!overlay.empty() && !settings_.segmentation) {
    std::string labels, values;
    for (const auto& [label, value] : overlay) {
      labels += label + "\n";
      values += value + "\n";
    }
    mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport, labels.c_str(), values.c_str(),
                &r.context);
  }
  mjr_readPixels(r.bottom_up.data(), nullptr, viewport, &r.context);
  out.width = w;
  out.height = h;
  out.rgb.resize(size_t(w) * h * 3);
  const size_t row = size_t(w) * 3;
  for (int y = 0; y < h; ++y) {
    std::memcpy(&out.rgb[y * row], &r.bottom_up[(h - 1 - y) * row], row);
  }
}

double SceneRenderer::ChooseView(const mjData& data) {
  Impl& r = *impl_;
  const CameraSettings& c = settings_.camera;
  r.camera.azimuth = c.azimuth;
  if (r.tracked_body < 0 || !c.avoid_occlusion) return r.camera.azimuth;
  const int w = settings_.width, h = settings_.height;
  const bool segmenting = r.scene.flags[mjRND_SEGMENT] != 0;
  r.scene.flags[mjRND_SEGMENT] = 1;
  r.scene.flags[mjRND_IDCOLOR] = 1;
  // Robot bodies: the tracked body and its descendants (parents precede children in MuJoCo).
  std::vector<char> robot(static_cast<size_t>(r.model->nbody), 0);
  for (int b = 0; b < r.model->nbody; ++b) {
    robot[static_cast<size_t>(b)] =
        b == r.tracked_body || (b > 0 && robot[static_cast<size_t>(r.model->body_parentid[b])]);
  }
  const mjrRect viewport = {0, 0, w, h};
  double chosen = c.azimuth;
  for (int k = 0; k < 8; ++k) {
    r.camera.azimuth = c.azimuth + 45.0 * k;
    r.Update(data);
    mjr_render(viewport, &r.scene, &r.context);
    mjr_readPixels(r.bottom_up.data(), nullptr, viewport, &r.context);
    int hits = 0, total = 0;
    for (int y = h * 7 / 16; y < h * 9 / 16; ++y) {
      for (int x = w * 7 / 16; x < w * 9 / 16; ++x, ++total) {
        const int body =
            SegmentBody(r.scene, *r.model, PixelSegment(&r.bottom_up[(size_t(y) * w + x) * 3]));
        hits += body >= 0 && robot[static_cast<size_t>(body)];
      }
    }
    if (total > 0 && hits >= 0.3 * total) {
      chosen = r.camera.azimuth;
      break;
    }
  }
  r.camera.azimuth = chosen;
  r.scene.flags[mjRND_SEGMENT] = segmenting;
  r.scene.flags[mjRND_IDCOLOR] = segmenting;
  return chosen;
}

int SceneRenderer::BodyAt(const Image& frame, int x, int y) const {
  if (!settings_.segmentation || x < 0 || y < 0 || x >= frame.width || y >= frame.height) return -1;
  const uint8_t* p = frame.Pixel(x, y);
  return SegmentBody(impl_->scene, *impl_->model, PixelSegment(p));
}

}  // namespace flam::render
