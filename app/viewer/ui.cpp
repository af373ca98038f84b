#include "ui.hpp"

#include <imgui.h>

#include <algorithm>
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
  draw_toolbar(state, ui, layout.toolbar, layout.toolbar_rows);
  draw_weights_panel(state, layout.weights);
  draw_method_panel(state, ui, layout.method);
  draw_threshold_panel(state, ui, layout.threshold);
  draw_analysis_panel(state, ui, layout.clusters);
  draw_reconstruction_panel(state, ui, layout.reconstruction);
  draw_timeline(state, ui, layout.timeline);
  draw_status(state, ui, layout.status);
  handle_viewport_input(state, ui, layout.viewport);
  update_camera(state, ui, layout.viewport);
  return layout.viewport;
}

}  // namespace keyscope::viewer
