#pragma once
// A GLFW window with an OpenGL 3.3 core context, current on the creating thread, with
// keyscope::render's GL table loaded through glfwGetProcAddress. The window loop, input and
// ImGui's GLFW backend are the app's; this only makes the window and its context right.
#include <memory>
#include <string>

struct GLFWwindow;

namespace keyscope::render {

struct WindowOptions {
  int width = 1280;
  int height = 720;
  std::string title = "KeyScope";
  bool visible = true;
  bool vsync = true;  // false for benchmarks
};

class WindowContext {
 public:
  // Initialises GLFW (once per process, reference counted), opens the window, makes its context
  // current and loads the GL table. Throws std::runtime_error with GLFW's own message (e.g. no
  // display) when any step fails.
  explicit WindowContext(const WindowOptions& options = {});
  ~WindowContext();
  WindowContext(const WindowContext&) = delete;
  WindowContext& operator=(const WindowContext&) = delete;

  GLFWwindow* handle() const { return window_; }
  void make_current();
  // The framebuffer size in pixels (differs from the window size on high-DPI screens).
  int framebuffer_width() const;
  int framebuffer_height() const;

 private:
  GLFWwindow* window_ = nullptr;
};

}  // namespace keyscope::render
