#pragma once
// Runs whole UI frames of the viewer into the current GL context: ImGui's panels (ui.hpp), the 3D
// viewport through keyscope::render's SkeletonRenderer, and ImGui's OpenGL3 backend built on
// keyscope::render's GL table. The window (GLFW) and `keyscope render` (OSMesa) both use it, so
// a state looks the same in both.

#include <filesystem>
#include <memory>
#include <string>

#include "keyscope/render/image.hpp"
#include "ui.hpp"
#include "viewer_state.hpp"

struct ImGuiContext;

namespace keyscope::render {
class SkeletonRenderer;
}

namespace keyscope::viewer {

class ViewerHost {
 public:
  // Needs a current GL 3.3 core context with keyscope::render's table loaded. Creates the ImGui
  // context (no .ini file: the layout is fixed), the theme, the GL backend and the renderer.
  ViewerHost(ViewerState& state, UiState& ui);
  ~ViewerHost();
  ViewerHost(const ViewerHost&) = delete;
  ViewerHost& operator=(const ViewerHost&) = delete;

  // Set when a platform backend (GLFW) fills ImGui's display size, time and input itself.
  void set_platform_backend(bool has_platform) { platform_ = has_platform; }

  // One whole UI frame into the default framebuffer: advances playback by dt, draws the panels
  // and the viewport. width/height: the framebuffer in pixels.
  void frame(int width, int height, double dt_seconds);
  // The viewport alone, filling the framebuffer, for the current state (no panels).
  void viewport_only(int width, int height);

  // Handles what the panels asked for in the last frame (export, screenshot of that frame).
  // Call after frame(), before swapping buffers.
  void handle_requests(int width, int height);

  // Where the last frame's time went (CPU side; the GL work of llvmpipe is counted where the
  // host waits for it): panels (ImGui code), 3D viewport, ImGui's draw data.
  struct FrameTimes {
    double panels_ms = 0.0;
    double viewport_ms = 0.0;
    double imgui_draw_ms = 0.0;
  };
  const FrameTimes& last_frame_times() const { return times_; }
  // Waits for the GL work of each part before timing the next (benchmarks only: it stalls).
  void set_profile_gl(bool profile) { profile_gl_ = profile; }

 private:
  void draw_scene(const PixelRect& rect, int framebuffer_height, float pixel_scale);
  // Draws this frame's ImGui draw data: panels through the cached layer, the viewport's overlay
  // directly (see UiLayer in viewer_host.cpp).
  void draw_imgui(int width, int height, const PixelRect& viewport, float pixel_scale);

  ViewerState& state_;
  UiState& ui_;
  ImGuiContext* imgui_ = nullptr;
  std::unique_ptr<render::SkeletonRenderer> renderer_;
  bool platform_ = false;
  bool profile_gl_ = false;
  FrameTimes times_;
  struct UiLayer;
  std::unique_ptr<UiLayer> layer_;

 public:
  // How many pixels of the cached panel layer the last frame redrew (0: none changed; the whole
  // framebuffer on the first frame). For tests and the benchmark's report.
  long long last_redrawn_pixels() const;
};

// The default framebuffer of the current context, top row first.
render::Image read_framebuffer(int width, int height);

}  // namespace keyscope::viewer
