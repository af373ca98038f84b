// The joint weights of Eq. 1: the presets, one slider per joint in tree order.
#include "panels.hpp"

#include <imgui.h>

#include <algorithm>
#include <vector>

#include "panel_common.hpp"

namespace keyscope::viewer {

namespace {

// The presets' buttons (a row, wrapped where the panel is narrow), then one slider per joint in
// a list that scrolls, down to `bottom_margin` above the panel's bottom.
void draw_weights(ViewerState& state, float bottom_margin) {
  const WeightPreset preset = state.weight_preset();
  auto preset_button = [&](const char* label, WeightPreset which) {
    const bool active = preset == which;
    if (active) ImGui::PushStyleColor(ImGuiCol_Button, ImGui::GetStyleColorVec4(ImGuiCol_ButtonActive));
    if (ImGui::SmallButton(label)) state.apply_weight_preset(which);
    if (active) ImGui::PopStyleColor();
  };
  // The presets in a row, wrapped where the panel is narrow. The place of "custom" (once a
  // slider moved) is kept either way, so that the list below never moves under the mouse.
  const float custom_width = ImGui::CalcTextSize("custom").x;
  preset_button("Hierarchy", WeightPreset::Hierarchy);
  same_line_if_fits(small_button_width("Equal"));
  preset_button("Equal", WeightPreset::Equal);
  same_line_if_fits(small_button_width("No fingers") + ImGui::GetStyle().ItemSpacing.x + custom_width);
  preset_button("No fingers", WeightPreset::NoFingersAndThumbs);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("no fingers or thumbs: their joints weigh 0");
  same_line_if_fits(custom_width);
  if (preset == WeightPreset::Custom) {
    ImGui::TextDisabled("custom");
  } else {
    ImGui::Dummy(ImVec2(custom_width, ImGui::GetTextLineHeight()));
  }
  const LoadedClip* clip = state.clip();
  ImGui::BeginChild("##weights", ImVec2(0, std::max(ImGui::GetContentRegionAvail().y - bottom_margin, 40.0f)), false);
  if (clip) {
    const auto& joints = clip->motion.joints;
    std::vector<int> depth(joints.size(), 0);
    for (std::size_t j = 0; j < joints.size(); ++j)
      if (joints[j].parent >= 0) depth[j] = depth[joints[j].parent] + 1;
    const auto indent = [&](std::size_t j) { return 7.0f * static_cast<float>(std::min(depth[j], 12)); };
    // The sliders start half-way, or after the longest name where names reach further (a
    // slider drawn over a name would hide it).
    float names_end = 0.0f;
    for (std::size_t j = 0; j < joints.size(); ++j)
      names_end = std::max(names_end, ImGui::GetCursorPosX() + indent(j) + ImGui::CalcTextSize(joints[j].name.c_str()).x);
    const float slider_x = std::max(ImGui::GetContentRegionAvail().x * 0.52f, names_end + ImGui::GetStyle().ItemSpacing.x);
    for (std::size_t j = 0; j < joints.size(); ++j) {
      ImGui::PushID(static_cast<int>(j));
      ImGui::SetCursorPosX(ImGui::GetCursorPosX() + indent(j));
      ImGui::AlignTextToFramePadding();
      ImGui::TextUnformatted(joints[j].name.c_str());
      ImGui::SameLine(slider_x);
      float weight = j < state.request().joint_weights.size()
                         ? static_cast<float>(state.request().joint_weights[j])
                         : 0.0f;
      ImGui::SetNextItemWidth(-1);
      // One drag of the slider is one undo step (ViewerState::set_joint_weight).
      if (ImGui::SliderFloat("##w", &weight, 0.0f, 1.0f, "%.2f"))
        state.set_joint_weight(static_cast<int>(j), weight, ImGui::IsItemActive());
      if (ImGui::IsItemDeactivated()) state.end_weight_drag();
      ImGui::PopID();
    }
  }
  ImGui::EndChild();
}

}  // namespace

void draw_weights_panel(ViewerState& state, const PixelRect& r) {
  begin_panel("Joint weights (Eq. 1)", r);
  // The list ends as far above the bottom as a frame's padding (the presets' row, 17 high, and
  // this margin make a framed row's 23).
  draw_weights(state, 2.0f * ImGui::GetStyle().FramePadding.y);
  ImGui::End();
}

}  // namespace keyscope::viewer
