#include "keyscope/render/window_context.hpp"

#include "keyscope/render/gl.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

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

}  // namespace keyscope::render
