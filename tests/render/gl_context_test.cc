#include "render/gl_context.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <stdlib.h>

namespace flam::render {
namespace {

TEST(GlContextTest, MakesAHeadlessContextWithoutADisplay) {
  unsetenv("DISPLAY");
  GlContext context;
  EXPECT_THAT(context.description(), ::testing::StartsWith("EGL "));
}

TEST(GlContextTest, AMissingEglLibraryNamesTheDebianPackagesToInstall) {
  setenv("FLAM_EGL_LIBRARY", "/nonexistent/libEGL.so.1", 1);
  try {
    GlContext context;
    unsetenv("FLAM_EGL_LIBRARY");
    FAIL() << "a context was made without libEGL";
  } catch (const RenderError& e) {
    unsetenv("FLAM_EGL_LIBRARY");
    EXPECT_THAT(e.what(), ::testing::HasSubstr("/nonexistent/libEGL.so.1"));
    EXPECT_THAT(e.what(), ::testing::HasSubstr("libegl1 libegl-mesa0 libgl1-mesa-dri"));
  }
}

}  // namespace
}  // namespace flam::render
