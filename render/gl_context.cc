#include "render/gl_context.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <dlfcn.h>
#include <fmt/format.h>

#include <cstdlib>

namespace flam::render {
namespace {

constexpr const char* kEglPackages = "libegl1 libegl-mesa0 libgl1-mesa-dri";

}  // namespace

// The EGL entry points, looked up in the library opened at run time.
struct GlContext::Egl {
  void* library = nullptr;
  PFNEGLGETPROCADDRESSPROC get_proc_address = nullptr;
  PFNEGLGETERRORPROC get_error = nullptr;
  PFNEGLINITIALIZEPROC initialize = nullptr;
  PFNEGLQUERYSTRINGPROC query_string = nullptr;
  PFNEGLCHOOSECONFIGPROC choose_config = nullptr;
  PFNEGLBINDAPIPROC bind_api = nullptr;
  PFNEGLCREATECONTEXTPROC create_context = nullptr;
  PFNEGLDESTROYCONTEXTPROC destroy_context = nullptr;
  PFNEGLMAKECURRENTPROC make_current = nullptr;
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext context = EGL_NO_CONTEXT;

  // The display stays initialised (Mesa hands every caller the same one; terminating it would
  // pull it from under another context) and the library loaded (MuJoCo's loader keeps the GL entry
  // points it resolved from it).
  ~Egl() {
    if (context != EGL_NO_CONTEXT) {
      make_current(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
      destroy_context(display, context);
    }
  }

  template <class F>
  void Resolve(F& fn, const char* name) {
    fn = reinterpret_cast<F>(dlsym(library, name));
    if (fn == nullptr) {
      throw RenderError(fmt::format("{} has no {}; install the Debian packages {}", "libEGL", name,
                                    kEglPackages));
    }
  }

  [[noreturn]] void Fail(const char* call) const {
    throw RenderError(
        fmt::format("off-screen rendering: {} failed (EGL error 0x{:x}); install the Debian "
                    "packages {} (Mesa's "
                    "software renderer needs no GPU or display)",
                    call, get_error ? static_cast<unsigned>(get_error()) : 0u, kEglPackages));
  }

  // A headless display: Mesa's surfaceless platform, else the first EGL device, else the default.
  std::string OpenDisplay() {
    auto platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
        get_proc_address("eglGetPlatformDisplayEXT"));
    const std::pair<EGLenum, const char*> platforms[] = {
        {EGL_PLATFORM_SURFACELESS_MESA, "surfaceless"}, {EGL_PLATFORM_DEVICE_EXT, "device"}};
    auto query_devices =
        reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(get_proc_address("eglQueryDevicesEXT"));
    for (const auto& [platform, name] : platforms) {
      if (platform_display == nullptr) break;
      void* native = EGL_DEFAULT_DISPLAY;
      EGLDeviceEXT device = nullptr;
      if (platform == EGL_PLATFORM_DEVICE_EXT) {
        EGLint n = 0;
        if (query_devices == nullptr || !query_devices(1, &device, &n) || n < 1) continue;
        native = device;
      }
      EGLDisplay d = platform_display(platform, native, nullptr);
      EGLint major = 0, minor = 0;
      if (d != EGL_NO_DISPLAY && initialize(d, &major, &minor)) {
        display = d;
        return name;
      }
    }
    auto get_display = reinterpret_cast<PFNEGLGETDISPLAYPROC>(dlsym(library, "eglGetDisplay"));
    EGLDisplay d = get_display ? get_display(EGL_DEFAULT_DISPLAY) : EGL_NO_DISPLAY;
    EGLint major = 0, minor = 0;
    if (d == EGL_NO_DISPLAY || !initialize(d, &major, &minor)) Fail("eglInitialize");
    display = d;
    return "default display";
  }
};

GlContext::GlContext() : egl_(std::make_unique<Egl>()) {
  const char* configured = std::getenv("FLAM_EGL_LIBRARY");
  const std::string library = configured && *configured ? configured : "libEGL.so.1";
  // RTLD_GLOBAL: MuJoCo's GL loader finds eglGetProcAddress among the loaded libraries.
  egl_->library = dlopen(library.c_str(), RTLD_NOW | RTLD_GLOBAL);
  if (egl_->library == nullptr) {
    throw RenderError(
        fmt::format("off-screen rendering needs {} ({}): install the Debian packages {} "
                    "(deploy/install-deps.sh "
                    "does)",
                    library, dlerror(), kEglPackages));
  }
  Egl& e = *egl_;
  e.Resolve(e.get_proc_address, "eglGetProcAddress");
  e.Resolve(e.get_error, "eglGetError");
  e.Resolve(e.initialize, "eglInitialize");
  e.Resolve(e.query_string, "eglQueryString");
  e.Resolve(e.choose_config, "eglChooseConfig");
  e.Resolve(e.bind_api, "eglBindAPI");
  e.Resolve(e.create_context, "eglCreateContext");
  e.Resolve(e.destroy_context, "eglDestroyContext");
  e.Resolve(e.make_current, "eglMakeCurrent");

  const std::string platform = e.OpenDisplay();
  // Any OpenGL config: MuJoCo draws into its own framebuffer object with its own depth and
  // stencil, so the context's default framebuffer (none, surfaceless) does not matter. The surface
  // type must still be one a headless display has: EGL's default, a window, is not.
  const EGLint config_attributes[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE,
                                      EGL_OPENGL_BIT, EGL_NONE};
  EGLConfig config = nullptr;
  EGLint configs = 0;
  if (!e.choose_config(e.display, config_attributes, &config, 1, &configs) || configs < 1) {
    e.Fail("eglChooseConfig (an OpenGL config)");
  }
  if (!e.bind_api(EGL_OPENGL_API)) e.Fail("eglBindAPI(EGL_OPENGL_API)");
  e.context = e.create_context(e.display, config, EGL_NO_CONTEXT, nullptr);
  if (e.context == EGL_NO_CONTEXT) e.Fail("eglCreateContext");
  // No surface: MuJoCo renders into its own offscreen framebuffer (mjFB_OFFSCREEN).
  if (!e.make_current(e.display, EGL_NO_SURFACE, EGL_NO_SURFACE, e.context)) {
    e.Fail("eglMakeCurrent without a surface (EGL_KHR_surfaceless_context)");
  }
  const char* vendor = e.query_string(e.display, EGL_VENDOR);
  const char* version = e.query_string(e.display, EGL_VERSION);
  description_ =
      fmt::format("EGL {}, {}, {}", version ? version : "?", vendor ? vendor : "?", platform);
}

GlContext::~GlContext() = default;

}  // namespace flam::render
