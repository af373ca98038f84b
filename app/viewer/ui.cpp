#include "ui.hpp"

#include <imgui.h>
#include <imgui_internal.h>  // the hovered window at the start of a frame, before any panel

#include <algorithm>
#include <cstring>
#include <string>

#include "panel_common.hpp"
#include "panels.hpp"

namespace keyscope::viewer {

namespace {

void handle_keys(ViewerState& state) {
  const ImGuiIO& io = ImGui::GetIO();
  if (io.WantTextInput) return;
  Playback& p = state.playback();
  if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Space), false)) p.toggle_playing();
  if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_LeftArrow))) p.step(-1);
  if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_RightArrow))) p.step(1);
  if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Home), false)) p.first();
  if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_End), false)) p.last();
  if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_PageUp))) state.jump_to_adjacent_key(-1);
  if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_PageDown))) state.jump_to_adjacent_key(1);
  // Key edits and their undo: before any panel draws, so that the whole frame shows the edit.
  // 'K' is GLFW_KEY_K: the GLFW backend indexes KeysDown by GLFW's key codes, which are ASCII.
  if (ImGui::IsKeyPressed('K', false) && !io.KeyCtrl) state.add_key_at_playhead();
  if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Delete), false)) state.remove_key_at_playhead();
  if (io.KeyCtrl && ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Z))) {
    if (io.KeyShift) state.redo();
    else state.undo();
  }
}

// A click on a key marker pins or unpins that key. It is found here, from the timeline the last
// frame drew, rather than in the timeline panel (drawn after the others), so that every panel of
// this frame shows the edited run.
void handle_key_marker_click(ViewerState& state, UiState& ui) {
  ui.requests.timeline_pinned_frame = -1;
  const ImGuiContext& g = *ImGui::GetCurrentContext();
  if (!ImGui::IsMouseClicked(ImGuiMouseButton_Left) || g.HoveredWindow == nullptr ||
      std::strcmp(g.HoveredWindow->Name, "Timeline") != 0 || ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId))
    return;
  const TimelineGeometry& tl = ui.caches.timeline;
  const ImVec2 mouse(ImGui::GetIO().MousePos.x + 0.5f, ImGui::GetIO().MousePos.y + 0.5f);  // as the panel reads it
  if (tl.frames == 0 || mouse.y < tl.y_keys || mouse.y >= tl.y_diff || mouse.x < tl.x0 ||
      mouse.x >= tl.x0 + tl.width)
    return;
  const int key = key_marker_at(tl, state.extraction().keys, mouse.x);
  if (key < 0) return;
  state.toggle_pin(key);
  ui.requests.timeline_pinned_frame = key;
}

}  // namespace

void apply_theme() {
  ImGui::StyleColorsDark();
  ImGuiStyle& s = ImGui::GetStyle();
  s.WindowRounding = 0.0f;
  s.FrameRounding = 3.0f;
  s.GrabRounding = 3.0f;
  s.WindowBorderSize = 1.0f;
  s.FramePadding = ImVec2(6, 3);
  s.ItemSpacing = ImVec2(6, 4);
  s.WindowPadding = ImVec2(8, 6);
  ImVec4* c = s.Colors;
  c[ImGuiCol_WindowBg] = ImVec4(0.105f, 0.11f, 0.125f, 1.0f);
  c[ImGuiCol_ChildBg] = ImVec4(0.09f, 0.095f, 0.11f, 1.0f);
  c[ImGuiCol_TitleBg] = ImVec4(0.14f, 0.15f, 0.17f, 1.0f);
  c[ImGuiCol_TitleBgActive] = ImVec4(0.16f, 0.18f, 0.21f, 1.0f);
  c[ImGuiCol_Border] = ImVec4(0.04f, 0.04f, 0.05f, 1.0f);
  c[ImGuiCol_FrameBg] = ImVec4(0.17f, 0.18f, 0.21f, 1.0f);
  c[ImGuiCol_FrameBgHovered] = ImVec4(0.22f, 0.24f, 0.28f, 1.0f);
  c[ImGuiCol_Header] = ImVec4(0.26f, 0.59f, 0.98f, 0.35f);
  c[ImGuiCol_TableRowBgAlt] = ImVec4(1, 1, 1, 0.03f);
}

bool open_clip(ViewerState& state, UiState& ui, std::string path) {
  ui.prefs.path_field = path;
  ui.requests.path_field_replaced = true;
  if (!state.open(path)) return false;
  ui.requests.frame_camera = true;
  return true;
}

PixelRect draw_ui(ViewerState& state, UiState& ui) {
  const ImGuiIO& io = ImGui::GetIO();
  const Layout layout = compute_layout(io.DisplaySize.x, io.DisplaySize.y);
  handle_keys(state);
  handle_key_marker_click(state, ui);
  draw_toolbar(state, ui, layout.toolbar, layout.toolbar_rows);
  draw_weights_panel(state, layout.weights);
  draw_method_panel(state, ui, layout.method);
  draw_threshold_panel(state, ui, layout.threshold);
  draw_analysis_panel(state, ui, layout.clusters);
  draw_reconstruction_panel(state, ui, layout.reconstruction);
  draw_timeline(state, ui, layout.timeline);
  // A run that ends in the background rasterizes its result's pictures for these layouts.
  ui.caches.picture_layouts.selected_cluster = state.selected_cluster();
  state.set_picture_layouts(ui.caches.picture_layouts);
  draw_status(state, ui, layout.status);
  handle_viewport_input(state, ui, layout.viewport);
  update_camera(state, ui, layout.viewport);
  return layout.viewport;
}

}  // namespace keyscope::viewer
