// The OSMesa context: a 3.3+ core context, functions from OSMesa's own libraries (not libGL's),
// pixels read back the right way up, resizes and bad sizes.
#include <gtest/gtest.h>

#include <string>

#include "keyscope/render/gl.hpp"
#include "keyscope/render/offscreen_context.hpp"

namespace keyscope::render {
namespace {

TEST(OffscreenContext, GivesACoreContextOfAtLeast33) {
  OffscreenContext context(64, 32);
  ASSERT_TRUE(gl_loaded());
  GLint major = 0;
  GLint minor = 0;
  glGetIntegerv(GL_MAJOR_VERSION, &major);
  glGetIntegerv(GL_MINOR_VERSION, &minor);
  EXPECT_GE(major * 10 + minor, 33) << gl_version_string();
  GLint profile = 0;
  glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
  EXPECT_TRUE(profile & GL_CONTEXT_CORE_PROFILE_BIT) << gl_version_string();
  EXPECT_NE(gl_renderer_string().find("llvmpipe"), std::string::npos) << gl_renderer_string();
}

TEST(OffscreenContext, FunctionsComeFromOSMesaNotLibGL) {
  OffscreenContext context(16, 16);
  const std::string origin = gl_function_origin();
  // OSMesaGetProcAddress hands out Mesa's shared dispatch (libglapi) or its own entry points;
  // never glvnd's libGL/libGLX, which would serve a GLX context.
  EXPECT_TRUE(origin.find("libglapi") != std::string::npos || origin.find("libOSMesa") != std::string::npos)
      << origin;
  EXPECT_EQ(origin.find("libGL.so"), std::string::npos) << origin;
  EXPECT_EQ(origin.find("libGLX"), std::string::npos) << origin;
}

TEST(OffscreenContext, ReadsPixelsTopRowFirst) {
  OffscreenContext context(40, 30);
  glClearColor(0, 0, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  // GL's origin is the bottom left: paint GL's top 10 rows red and the left 5 columns green.
  glEnable(GL_SCISSOR_TEST);
  glScissor(0, 20, 40, 10);
  glClearColor(1, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glScissor(0, 0, 5, 30);
  glClearColor(0, 1, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glDisable(GL_SCISSOR_TEST);
  const Image image = context.read_pixels();
  ASSERT_EQ(image.width, 40);
  ASSERT_EQ(image.height, 30);
  EXPECT_EQ(image.pixel(20, 0)[0], 255);   // picture's top row: red
  EXPECT_EQ(image.pixel(20, 9)[0], 255);
  EXPECT_EQ(image.pixel(20, 10)[2], 255);  // below: blue
  EXPECT_EQ(image.pixel(20, 29)[2], 255);
  EXPECT_EQ(image.pixel(2, 15)[1], 255);   // left columns: green
  EXPECT_EQ(image.pixel(2, 15)[0], 0);
  EXPECT_EQ(image.pixel(20, 15)[3], 255);
}

TEST(OffscreenContext, ResizeGivesTheNewSize) {
  OffscreenContext context(8, 8);
  context.resize(100, 50);
  glClearColor(1, 1, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  const Image image = context.read_pixels();
  EXPECT_EQ(image.width, 100);
  EXPECT_EQ(image.height, 50);
  EXPECT_EQ(image.pixel(99, 49)[1], 255);
}

TEST(OffscreenContext, RejectsBadSizes) {
  EXPECT_THROW(OffscreenContext(0, 10), std::runtime_error);
  EXPECT_THROW(OffscreenContext(10, -1), std::runtime_error);
  EXPECT_THROW(OffscreenContext(100000, 10), std::runtime_error);
}

}  // namespace
}  // namespace keyscope::render
