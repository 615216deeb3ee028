// A headless OpenGL context for MuJoCo's renderer (mjr_*): EGL without a display or window (Mesa's
// surfaceless platform, which renders on the CPU with llvmpipe; a GPU's EGL device where there is
// one). libEGL is opened at run time, so a machine without it builds, trains and evaluates as
// before and only rendering reports what to install (docs/render.md).
//
// A context is current on the thread that made it; MuJoCo's render calls must run on that thread.
#pragma once

#include <memory>
#include <string>

#include "render/render_error.h"

namespace flam::render {

class GlContext {
 public:
  // Opens libEGL ($FLAM_EGL_LIBRARY, default libEGL.so.1), picks a headless display, creates an
  // OpenGL context and makes it current on this thread. Throws RenderError naming the missing
  // package (libegl1, libegl-mesa0, libgl1-mesa-dri) or the EGL call that failed.
  GlContext();
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  // "EGL 1.5, Mesa Project, surfaceless" or the like, for logs.
  const std::string& description() const { return description_; }

 private:
  struct Egl;
  std::unique_ptr<Egl> egl_;
  std::string description_;
};

}  // namespace flam::render
