#pragma once
// A GLFW window with an OpenGL 3.3 core context, current on the creating thread, with
// keyscope::render's GL table loaded through glfwGetProcAddress. The window loop, input and
// ImGui's GLFW backend are the app's; this only makes the window and its context right.
#include <memory>
#include <span>
#include <string>

struct GLFWwindow;

namespace keyscope::render {

// A box of the framebuffer in pixels, top-left origin, [x0, x1) x [y0, y1).
struct FramebufferBox {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool empty() const { return x1 <= x0 || y1 <= y0; }
  bool operator==(const FramebufferBox&) const = default;
};

// The one box PresentMode::Regions copies for `changed`: their bounding box, clipped to the
// framebuffer (empty when nothing is left). One copy, not one per box: each copy is a round
// trip to the X server (~40 us under Xvfb, measured) while its pixels cost ~0.15 ns each, so
// one copy of the whole window (0.15 ms) beats even four small ones.
FramebufferBox present_box(std::span<const FramebufferBox> changed, int width, int height);

// How a frame reaches the screen.
enum class PresentMode {
  Swap,     // swap the buffers: the back buffer's content is undefined afterwards
  Regions,  // copy boxes of the back buffer to the window (GLX_MESA_copy_sub_buffer); the back
            // buffer is never swapped, so it keeps its content from one frame to the next
};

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

  // Whether present_regions() works here: the context's GLX has GLX_MESA_copy_sub_buffer
  // (Mesa's GLX: every Mesa driver, software or not).
  bool can_present_regions() const { return copy_sub_buffer_ != nullptr; }
  // Whether the context draws in software (llvmpipe, softpipe, swrast): there a full swap and a
  // redraw of what did not change cost real time, so regions are worth presenting.
  bool software_renderer() const;
  // Shows a frame: PresentMode::Swap swaps the buffers (vsync as the options said);
  // PresentMode::Regions copies present_box(changed) - at least every changed pixel - to the
  // window, and needs can_present_regions(). Regions give no vsync: the caller paces its frames.
  void present(PresentMode mode, std::span<const FramebufferBox> changed = {});

 private:
  GLFWwindow* window_ = nullptr;
  using CopySubBuffer = void (*)(void* display, unsigned long drawable, int x, int y, int width, int height);
  CopySubBuffer copy_sub_buffer_ = nullptr;
  void* (*current_display_)() = nullptr;
  unsigned long (*current_drawable_)() = nullptr;
};

}  // namespace keyscope::render
