// The reconstruction's controls: its view (off, side by side, overlaid), the interpolation, the
// error colours' scale, and this frame's error.
#include "panels.hpp"

#include <imgui.h>

#include <span>
#include <string>
#include <string_view>

#include "panel_common.hpp"

namespace keyscope::viewer {

namespace {

void draw_reconstruction(ViewerState& state, UiState& ui) {
  int view = static_cast<int>(ui.prefs.scene.reconstruction_view);
  ImGui::RadioButton("off", &view, static_cast<int>(ReconstructionView::Off));
  ImGui::SameLine();
  ImGui::RadioButton("side by side", &view, static_cast<int>(ReconstructionView::SideBySide));
  ImGui::SameLine();
  ImGui::RadioButton("overlaid", &view, static_cast<int>(ReconstructionView::Overlay));
  ui.prefs.scene.reconstruction_view = static_cast<ReconstructionView>(view);
  // One button per word of extract's interpolations (words.hpp), in their order.
  int interp = static_cast<int>(state.request().interpolation);
  bool changed = false;
  const std::span<const std::string_view> names = extract::words<extract::Interpolation>();
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) ImGui::SameLine();
    changed |= ImGui::RadioButton(std::string(names[i]).c_str(), &interp, static_cast<int>(i));
  }
  if (changed) state.set_interpolation(static_cast<extract::Interpolation>(interp));
  ImGui::SetNextItemWidth(120);
  ImGui::SliderFloat("red at (cm)", &ui.prefs.scene.error_full_scale_cm, 1.0f, 50.0f, "%.0f");
  // The colour ramp of the bones.
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const ImVec2 p = ImGui::GetCursorScreenPos();
  const float w = ImGui::GetContentRegionAvail().x;
  for (int i = 0; i < 32; ++i) {
    const float a = w * static_cast<float>(i) / 32.0f, b = w * static_cast<float>(i + 1) / 32.0f;
    dl->AddRectFilled(ImVec2(p.x + a, p.y), ImVec2(p.x + b, p.y + 8),
                      to_u32(error_colour(ui.prefs.scene.error_full_scale_cm * static_cast<float>(i) / 31.0f, ui.prefs.scene.error_full_scale_cm)));
  }
  ImGui::Dummy(ImVec2(w, 10));
  const auto& errors = state.extraction().frame_error_cm;
  const int f = state.frame();
  if (f >= 0 && f < static_cast<int>(errors.size()))
    ImGui::Text("this frame: %.2f cm mean joint error", errors[f]);
}

}  // namespace

void draw_reconstruction_panel(ViewerState& state, UiState& ui, const PixelRect& r) {
  begin_panel("Reconstruction", r, ImGuiWindowFlags_NoScrollbar);
  draw_reconstruction(state, ui);
  ImGui::End();
}

}  // namespace keyscope::viewer
