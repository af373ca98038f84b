#pragma once
// Runs whole UI frames of the viewer into the current GL context: ImGui's panels (ui.hpp), the 3D
// viewport through keyscope::render's SkeletonRenderer, and ImGui's OpenGL3 backend built on
// keyscope::render's GL table. The window (GLFW) and `keyscope render` (OSMesa) both use it, so
// a state looks the same in both.

#include <cstddef>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "damage_boxes.hpp"
#include "draw_cut.hpp"
#include "draw_damage.hpp"
#include "ui.hpp"
#include "viewer_state.hpp"

struct ImGuiContext;
struct ImDrawData;

namespace keyscope::render {
class SkeletonRenderer;
}

namespace keyscope::viewer {

class PanelLayer;
class PictureTexture;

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
  // host waits for it): a background run's result swapped in, panels (ImGui code), 3D viewport,
  // ImGui's draw data.
  struct FrameTimes {
    double swap_ms = 0.0;
    double panels_ms = 0.0;
    double viewport_ms = 0.0;
    double imgui_draw_ms = 0.0;
  };
  const FrameTimes& last_frame_times() const { return times_; }
  // Waits for the GL work of each part before timing the next (benchmarks only: it stalls).
  void set_profile_gl(bool profile) { profile_gl_ = profile; }

  // Whether the default framebuffer keeps its pixels from one frame to the next (a window that
  // presents regions and never swaps, see render::PresentMode; an OSMesa buffer). Then the host
  // draws only what changed straight into it: the viewport, and the panels' damaged boxes
  // around it. Otherwise (a swap leaves the back buffer undefined) it keeps the panels in a
  // layer of its own and copies that around the viewport every frame. Off by default.
  void set_persistent_framebuffer(bool persistent);
  // Something else drew into the framebuffer: the next frame draws all of it again.
  void invalidate_framebuffer();
  // The boxes of the default framebuffer the last frame drew (top-left origin): with a persistent
  // framebuffer the viewport and the panels' damaged boxes, which are all a window needs to
  // present; otherwise the whole framebuffer.
  const std::vector<PixelBox>& changed_boxes() const { return changed_; }

 private:
  // Draws the viewport's every pixel; false when it is empty (nothing drawn).
  bool draw_scene(const PixelRect& rect, int framebuffer_height, float pixel_scale);
  // Draws this frame's ImGui draw data: panels through the cached layer, the viewport's overlay
  // directly (see panel_layer.hpp).
  void draw_imgui(int width, int height, const PixelRect& viewport, float pixel_scale);
  // draw_imgui with a persistent framebuffer: the damaged panel boxes in place, then the overlay.
  void draw_imgui_in_place(ImDrawData& data, int width, int height, const PixelBox& hole, float pixel_scale);
  // Clears `boxes` of the bound framebuffer, copies the panels' pictures there and draws the
  // lists cut to them (the triangles `known` found); returns how many pixels that redrew.
  long long redraw_boxes(ImDrawData& data, const std::vector<PixelBox>& boxes, int height, float pixel_scale,
                         const DrawDamageTracker& known, CutDrawer& cut);

  ViewerState& state_;
  UiState& ui_;
  ImGuiContext* imgui_ = nullptr;
  std::unique_ptr<render::SkeletonRenderer> renderer_;
  bool platform_ = false;
  bool profile_gl_ = false;
  FrameTimes times_;
  void lay_out_unseen_once();
  bool laid_out_ = false;
  const LoadedClip* laid_out_clip_ = nullptr;
  std::unique_ptr<PanelLayer> layer_;
  // The panels' pictures (panel_pictures.hpp): uploaded as they change, copied into the
  // framebuffer under ImGui's lists, their changed tiles part of the frame's damage.
  std::unique_ptr<PictureTexture> timeline_texture_, threshold_texture_;
  std::vector<PixelBox> picture_damage() const;
  void copy_pictures(const std::vector<PixelBox>& boxes, int height);
  bool persistent_ = false;
  DrawDamageTracker panel_damage_;  // persistent framebuffer: what changed since the last frame
  CutDrawer panel_cut_;             // persistent framebuffer: draws the lists cut to boxes
  PixelBox last_hole_;              // persistent framebuffer: the viewport last drawn
  long long persistent_redrawn_ = 0;
  std::vector<PixelBox> changed_;

 public:
  // How many pixels of panels the last frame redrew, in the cached layer or (persistent
  // framebuffer) in the framebuffer around the viewport (0: none changed; the whole framebuffer
  // on the first frame). For tests and the benchmark's report.
  long long last_redrawn_pixels() const;
};

}  // namespace keyscope::viewer
