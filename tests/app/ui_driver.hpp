#pragma once
// Drives the viewer's real panels (viewer/ui.hpp's draw_ui) through ImGui's input, as a user
// would: the mouse's position and buttons, the wheel, keys through the GLFW backend's key map,
// typed characters. No GL and no window: ImGui runs with its font atlas built and its draw data
// left undrawn, so a test sees exactly what the panels do with the input, frame by frame.
// No clock either: playback only moves when a test moves it.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_internal.h>

#include <algorithm>
#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

#include "viewer/ui.hpp"
#include "viewer/viewer_state.hpp"

namespace keyscope::test {

class UiDriver {
 public:
  UiDriver(viewer::ViewerState& state, viewer::UiState& ui, int width = 1280, int height = 720)
      : state_(state), ui_(ui) {
    IMGUI_CHECKVERSION();
    context_ = ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;
    io.LogFilename = nullptr;
    io.DisplaySize = ImVec2(static_cast<float>(width), static_cast<float>(height));
    io.DeltaTime = 1.0f / 60.0f;
    unsigned char* pixels = nullptr;
    int atlas_w = 0, atlas_h = 0;
    io.Fonts->GetTexDataAsRGBA32(&pixels, &atlas_w, &atlas_h);  // what a renderer backend does
    install_glfw_key_map(io);
    viewer::apply_theme();
    frame();  // the first frame lays the windows out; input starts on the second
  }
  ~UiDriver() { ImGui::DestroyContext(context_); }
  UiDriver(const UiDriver&) = delete;
  UiDriver& operator=(const UiDriver&) = delete;

  // The key map imgui_impl_glfw.cpp (1.86) installs: KeysDown[] is indexed by GLFW key codes
  // (test_viewer_window_input.cpp checks it against the backend's own under Xvfb).
  static void install_glfw_key_map(ImGuiIO& io) {
    io.KeyMap[ImGuiKey_Tab] = GLFW_KEY_TAB;
    io.KeyMap[ImGuiKey_LeftArrow] = GLFW_KEY_LEFT;
    io.KeyMap[ImGuiKey_RightArrow] = GLFW_KEY_RIGHT;
    io.KeyMap[ImGuiKey_UpArrow] = GLFW_KEY_UP;
    io.KeyMap[ImGuiKey_DownArrow] = GLFW_KEY_DOWN;
    io.KeyMap[ImGuiKey_PageUp] = GLFW_KEY_PAGE_UP;
    io.KeyMap[ImGuiKey_PageDown] = GLFW_KEY_PAGE_DOWN;
    io.KeyMap[ImGuiKey_Home] = GLFW_KEY_HOME;
    io.KeyMap[ImGuiKey_End] = GLFW_KEY_END;
    io.KeyMap[ImGuiKey_Insert] = GLFW_KEY_INSERT;
    io.KeyMap[ImGuiKey_Delete] = GLFW_KEY_DELETE;
    io.KeyMap[ImGuiKey_Backspace] = GLFW_KEY_BACKSPACE;
    io.KeyMap[ImGuiKey_Space] = GLFW_KEY_SPACE;
    io.KeyMap[ImGuiKey_Enter] = GLFW_KEY_ENTER;
    io.KeyMap[ImGuiKey_Escape] = GLFW_KEY_ESCAPE;
    io.KeyMap[ImGuiKey_KeyPadEnter] = GLFW_KEY_KP_ENTER;
    io.KeyMap[ImGuiKey_A] = GLFW_KEY_A;
    io.KeyMap[ImGuiKey_C] = GLFW_KEY_C;
    io.KeyMap[ImGuiKey_V] = GLFW_KEY_V;
    io.KeyMap[ImGuiKey_X] = GLFW_KEY_X;
    io.KeyMap[ImGuiKey_Y] = GLFW_KEY_Y;
    io.KeyMap[ImGuiKey_Z] = GLFW_KEY_Z;
  }

  // One UI frame as the host runs it (viewer_host.cpp), without playback's clock and GL.
  viewer::PixelRect frame() {
    ImGui::SetCurrentContext(context_);
    ImGui::NewFrame();
    viewport_ = viewer::draw_ui(state_, ui_);
    ImGui::Render();
    return viewport_;
  }
  const viewer::PixelRect& viewport() const { return viewport_; }

  // --- mouse (button: 0 left, 1 right, 2 middle) ---------------------------------------------
  void move_to(ImVec2 p) {
    ImGui::GetIO().MousePos = p;
    frame();
  }
  void press(int button = 0) {
    ImGui::GetIO().MouseDown[button] = true;
    frame();
  }
  void release(int button = 0) {
    ImGui::GetIO().MouseDown[button] = false;
    frame();
  }
  void click(ImVec2 p, int button = 0) {
    move_to(p);
    press(button);
    release(button);
  }
  // Press at `from`, move to `to` in `steps` equal moves (one frame each), release there.
  // `during` runs after each move with the mouse still down.
  template <class During>
  void drag(ImVec2 from, ImVec2 to, int steps, int button, During during) {
    move_to(from);
    press(button);
    for (int i = 1; i <= steps; ++i) {
      const float t = static_cast<float>(i) / static_cast<float>(steps);
      move_to(ImVec2(from.x + (to.x - from.x) * t, from.y + (to.y - from.y) * t));
      during();
    }
    release(button);
  }
  void drag(ImVec2 from, ImVec2 to, int steps = 1, int button = 0) {
    drag(from, to, steps, button, [] {});
  }
  void scroll(ImVec2 p, float steps) {
    move_to(p);
    ImGui::GetIO().MouseWheel = steps;
    frame();
    ImGui::GetIO().MouseWheel = 0.0f;  // ImGui clears it itself; keep the intent explicit
  }

  // --- keyboard -------------------------------------------------------------------------------
  // A key's press and release, one frame each (glfw_key: GLFW_KEY_*, as the window delivers it).
  void press_key(int glfw_key, bool ctrl = false, bool shift = false) {
    ImGuiIO& io = ImGui::GetIO();
    io.KeyCtrl = ctrl;
    io.KeyShift = shift;
    io.KeysDown[glfw_key] = true;
    frame();
    io.KeysDown[glfw_key] = false;
    io.KeyCtrl = false;
    io.KeyShift = false;
    frame();
  }
  // Characters as the GLFW backend's char callback adds them, in one frame.
  void type(const std::string& text) {
    ImGui::GetIO().AddInputCharactersUTF8(text.c_str());
    frame();
  }

  // --- finding the panels' widgets ------------------------------------------------------------
  // The id ImGui gives the widget `label` submitted directly in the window `window`, or inside
  // the labels of `path` there (a part of a compound widget: {"keys", "+"} for InputInt's +).
  static ImGuiID id_of(const char* window, std::initializer_list<const char*> path) {
    ImGuiWindow* w = ImGui::FindWindowByName(window);
    if (!w || path.size() == 0) return 0;
    ImGuiID id = w->IDStack.back();
    for (const char* label : path) id = ImHashStr(label, 0, id);  // as PushID(label) / GetID(label)
    return id;
  }
  static ImGuiID id_of(const char* window, const char* label) { return id_of(window, {label}); }

  // The widgets the mouse meets along a vertical line at x from y0 to y1, top down, each with
  // the span of y where it answers (rows of a table or a list, whose ids a test cannot name).
  struct Run {
    ImGuiID id;
    float first, last;
    float middle() const { return 0.5f * (first + last); }
  };
  std::vector<Run> runs_down(float x, float y0, float y1) {
    return runs_along(y0, y1, [&](float y) { return ImVec2(x, y); });
  }
  // The same along a horizontal line at y from x0 to x1, left to right.
  std::vector<Run> runs_across(float y, float x0, float x1) {
    return runs_along(x0, x1, [&](float x) { return ImVec2(x, y); });
  }
  // Pixel by pixel from `from` to `to`; `point_at` gives the mouse position of each step.
  template <typename PointAt>
  std::vector<Run> runs_along(float from, float to, PointAt point_at) {
    std::vector<Run> runs;
    for (float t = from; t < to; t += 1.0f) {
      const ImGuiID id = hovered_at(point_at(t));
      if (id == 0) continue;
      if (!runs.empty() && runs.back().id == id && runs.back().last >= t - 1.0f)
        runs.back().last = t;
      else
        runs.push_back({id, t, t});
    }
    return runs;
  }
  static viewer::PixelRect rect_of(const char* window) {
    ImGuiWindow* w = ImGui::FindWindowByName(window);
    if (!w) return {};
    return {w->Pos.x, w->Pos.y, w->Size.x, w->Size.y};
  }
  // The widget ImGui sees under the mouse at p (one frame, no button down).
  ImGuiID hovered_at(ImVec2 p) {
    move_to(p);
    return ImGui::GetCurrentContext()->HoveredId;
  }
  // Where the widget `id` answers the mouse inside `region`: found by hovering rows of it (the
  // middle row first), then measured along the row and the column of the first hit (to 1 px).
  std::optional<ImRect> find(ImGuiID id, const viewer::PixelRect& region) {
    if (id == 0) return std::nullopt;
    const float mid = region.y + region.height * 0.5f;
    for (float dy = 0; dy <= region.height * 0.5f; dy += 3.0f)
      for (float y : {mid - dy, mid + dy})
        for (float x = region.x + 1; x < region.x + region.width - 1; x += 3.0f)
          if (hovered_at(ImVec2(x, y)) == id) return measure(id, ImVec2(x, y));
    return std::nullopt;
  }

 private:
  ImRect measure(ImGuiID id, ImVec2 hit) {
    ImRect r(hit, hit);
    while (hovered_at(ImVec2(r.Min.x - 1, hit.y)) == id) r.Min.x -= 1;
    while (hovered_at(ImVec2(r.Max.x + 1, hit.y)) == id) r.Max.x += 1;
    while (hovered_at(ImVec2(hit.x, r.Min.y - 1)) == id) r.Min.y -= 1;
    while (hovered_at(ImVec2(hit.x, r.Max.y + 1)) == id) r.Max.y += 1;
    return r;
  }

  viewer::ViewerState& state_;
  viewer::UiState& ui_;
  ImGuiContext* context_ = nullptr;
  viewer::PixelRect viewport_;
};

}  // namespace keyscope::test
