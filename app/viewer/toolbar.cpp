// The toolbar: the path field and Open, the transport, speed and loop, the frame counter, the
// key-frame export and the screenshot.
#include "panels.hpp"

#include <imgui.h>
#include <imgui_internal.h>  // GetActiveID, ClearActiveID: no public way to end an edit
#include <imgui_stdlib.h>

#include <algorithm>

#include "key_export.hpp"
#include "panel_common.hpp"

namespace keyscope::viewer {

void draw_toolbar(ViewerState& state, UiState& ui, const PixelRect& r, int rows) {
  begin_panel("##toolbar", r, ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoScrollbar);
  ImGui::TextColored(ImVec4(0.26f, 0.59f, 0.98f, 1.0f), "KeyScope");
  ImGui::SameLine();
  // A path set from outside the field (a file dropped while typing) replaces the typing: an
  // active ImGui text field keeps its own copy of the text and would write that back.
  if (ui.requests.path_field_replaced) {
    if (ImGui::GetActiveID() == ImGui::GetID("##path")) ImGui::ClearActiveID();
    ui.requests.path_field_replaced = false;
  }
  ImGui::SetNextItemWidth(230.0f);
  const bool enter = ImGui::InputTextWithHint("##path", "path to a .bvh file", &ui.prefs.path_field,
                                              ImGuiInputTextFlags_EnterReturnsTrue);
  ImGui::SameLine();
  if ((ImGui::Button("Open") || enter) && !ui.prefs.path_field.empty()) open_clip(state, ui, ui.prefs.path_field);
  ImGui::SameLine(0, 18.0f);

  Playback& playback = state.playback();
  if (ImGui::Button("|<")) playback.first();
  ImGui::SameLine();
  if (ImGui::ArrowButton("##back", ImGuiDir_Left)) playback.step(-1);
  ImGui::SameLine();
  if (ImGui::Button(playback.playing() ? "Pause" : "Play", ImVec2(52, 0))) playback.toggle_playing();
  ImGui::SameLine();
  if (ImGui::ArrowButton("##fwd", ImGuiDir_Right)) playback.step(1);
  ImGui::SameLine();
  if (ImGui::Button(">|")) playback.last();
  ImGui::SameLine();
  float speed = static_cast<float>(playback.speed());
  ImGui::SetNextItemWidth(110.0f);
  if (ImGui::SliderFloat("##speed", &speed, static_cast<float>(Playback::kMinSpeed),
                         static_cast<float>(Playback::kMaxSpeed), "speed %.1fx",
                         ImGuiSliderFlags_Logarithmic))
    playback.set_speed(speed);
  ImGui::SameLine();
  bool loop = playback.loop();
  if (ImGui::Checkbox("Loop", &loop)) playback.set_loop(loop);
  ImGui::SameLine();
  ImGui::Text("frame %d / %d  %.3f s", playback.frame(), std::max(playback.frame_count() - 1, 0),
              playback.time());

  // On two rows (a narrow display) the export and the screenshot start the second.
  if (rows < 2) ImGui::SameLine(0, 18.0f);
  const bool has = state.has_clip();
  if (!has) ImGui::BeginDisabled();
  if (ImGui::Button("Export keys")) ui.requests.want_export = true;
  ImGui::SameLine();
  ImGui::SetNextItemWidth(130.0f);
  ImGui::InputText("##export", &ui.prefs.export_path);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("The extension picks the format: .json the key list, .gltf/.glb a glTF animation with the "
                      "keys as keys, .bvh a BVH (key-frames only, or every frame resampled)");
  ImGui::SameLine();
  // BVH has no curves: it holds the key-frames alone or the reconstruction at every frame.
  if (export_format(ui.prefs.export_path) == ExportFormat::Bvh) {
    ImGui::Checkbox("resample", &ui.prefs.export_resample);
    ImGui::SameLine();
  }
  if (ImGui::Button("Screenshot")) ui.requests.want_screenshot = true;
  if (!has) ImGui::EndDisabled();
  ImGui::End();
}

}  // namespace keyscope::viewer
