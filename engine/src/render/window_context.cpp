#include "keyscope/render/window_context.hpp"

#include "keyscope/render/gl.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>
#include <mutex>
#include <stdexcept>
#include <string>

namespace keyscope::render {

namespace {
std::mutex glfw_mutex;
int glfw_users = 0;
std::string last_glfw_error;

void remember_glfw_error(int code, const char* description) {
  last_glfw_error = "GLFW error " + std::to_string(code) + ": " + (description ? description : "");
}

void acquire_glfw() {
  std::scoped_lock lock(glfw_mutex);
  if (glfw_users == 0) {
    glfwSetErrorCallback(remember_glfw_error);
    if (glfwInit() == GLFW_FALSE) {
      throw std::runtime_error("cannot initialise GLFW (is there a display?): " + last_glfw_error);
    }
  }
  ++glfw_users;
}

void release_glfw() {
  std::scoped_lock lock(glfw_mutex);
  if (--glfw_users == 0) glfwTerminate();
}
}  // namespace

WindowContext::WindowContext(const WindowOptions& options) {
  acquire_glfw();
  glfwDefaultWindowHints();
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_VISIBLE, options.visible ? GLFW_TRUE : GLFW_FALSE);
  glfwWindowHint(GLFW_DEPTH_BITS, 24);
  glfwWindowHint(GLFW_STENCIL_BITS, 8);
  window_ = glfwCreateWindow(options.width, options.height, options.title.c_str(), nullptr, nullptr);
  if (window_ == nullptr) {
    const std::string reason = last_glfw_error;
    release_glfw();
    throw std::runtime_error("cannot open an OpenGL 3.3 core window: " + reason);
  }
  try {
    make_current();
  } catch (...) {
    glfwDestroyWindow(window_);
    release_glfw();
    throw;
  }
  glfwSwapInterval(options.vsync ? 1 : 0);
  // GLX's own functions come through the same get-proc-address as GL's (no GLX header, whose
  // gl.h would clash with the GL table). glfwExtensionSupported also asks GLX's extension string.
  if (glfwExtensionSupported("GLX_MESA_copy_sub_buffer") == GLFW_TRUE) {
    copy_sub_buffer_ = reinterpret_cast<CopySubBuffer>(glfwGetProcAddress("glXCopySubBufferMESA"));
    current_display_ = reinterpret_cast<void* (*)()>(glfwGetProcAddress("glXGetCurrentDisplay"));
    current_drawable_ = reinterpret_cast<unsigned long (*)()>(glfwGetProcAddress("glXGetCurrentDrawable"));
    if (current_display_ == nullptr || current_drawable_ == nullptr) copy_sub_buffer_ = nullptr;
  }
}

WindowContext::~WindowContext() {
  if (window_ != nullptr) glfwDestroyWindow(window_);
  release_glfw();
}

void WindowContext::make_current() {
  glfwMakeContextCurrent(window_);
  load_gl(&glfwGetProcAddress);
}

int WindowContext::framebuffer_width() const {
  int width = 0;
  int height = 0;
  glfwGetFramebufferSize(window_, &width, &height);
  return width;
}

int WindowContext::framebuffer_height() const {
  int width = 0;
  int height = 0;
  glfwGetFramebufferSize(window_, &width, &height);
  return height;
}

bool WindowContext::software_renderer() const {
  const std::string renderer = gl_renderer_string();
  for (const char* name : {"llvmpipe", "softpipe", "swrast", "Software Rasterizer"})
    if (renderer.find(name) != std::string::npos) return true;
  return false;
}

void WindowContext::present(PresentMode mode, std::span<const FramebufferBox> changed) {
  if (mode == PresentMode::Swap || copy_sub_buffer_ == nullptr) {
    if (mode != PresentMode::Swap) throw std::logic_error("WindowContext::present: no GLX_MESA_copy_sub_buffer here");
    glfwSwapBuffers(window_);
    return;
  }
  const int height = framebuffer_height();
  const FramebufferBox box = present_box(changed, framebuffer_width(), height);
  if (box.empty()) return;
  // GLX counts rows from the bottom. The copy flushes the context first (the extension says so).
  copy_sub_buffer_(current_display_(), current_drawable_(), box.x0, height - box.y1, box.x1 - box.x0,
                   box.y1 - box.y0);
}

FramebufferBox present_box(std::span<const FramebufferBox> changed, int width, int height) {
  FramebufferBox bound;
  for (const FramebufferBox& box : changed) {
    const FramebufferBox clipped{std::clamp(box.x0, 0, width), std::clamp(box.y0, 0, height),
                                 std::clamp(box.x1, 0, width), std::clamp(box.y1, 0, height)};
    if (clipped.empty()) continue;
    bound = bound.empty() ? clipped
                          : FramebufferBox{std::min(bound.x0, clipped.x0), std::min(bound.y0, clipped.y0),
                                           std::max(bound.x1, clipped.x1), std::max(bound.y1, clipped.y1)};
  }
  return bound;
}

}  // namespace keyscope::render
