// The joint weights of Eq. 1: the presets, one slider per joint in tree order.
#include "panels.hpp"

#include <imgui.h>

#include <algorithm>
#include <vector>

#include "panel_common.hpp"

namespace keyscope::viewer {

namespace {

void draw_weights(ViewerState& state, float height) {
  const WeightPreset preset = state.weight_preset();
  auto preset_button = [&](const char* label, WeightPreset which) {
    const bool active = preset == which;
    if (active) ImGui::PushStyleColor(ImGuiCol_Button, ImGui::GetStyleColorVec4(ImGuiCol_ButtonActive));
    if (ImGui::SmallButton(label)) state.apply_weight_preset(which);
    if (active) ImGui::PopStyleColor();
  };
  preset_button("Hierarchy", WeightPreset::Hierarchy);
  ImGui::SameLine();
  preset_button("Equal", WeightPreset::Equal);
  ImGui::SameLine();
  preset_button("No fingers/thumbs", WeightPreset::NoFingersAndThumbs);
  if (preset == WeightPreset::Custom) {
    ImGui::SameLine();
    ImGui::TextDisabled("custom");
  }
  const LoadedClip* clip = state.clip();
  ImGui::BeginChild("##weights", ImVec2(0, height), false);
  if (clip) {
    const auto& joints = clip->motion.joints;
    std::vector<int> depth(joints.size(), 0);
    for (std::size_t j = 0; j < joints.size(); ++j)
      if (joints[j].parent >= 0) depth[j] = depth[joints[j].parent] + 1;
    const float slider_x = ImGui::GetContentRegionAvail().x * 0.52f;
    for (std::size_t j = 0; j < joints.size(); ++j) {
      ImGui::PushID(static_cast<int>(j));
      ImGui::SetCursorPosX(ImGui::GetCursorPosX() + 7.0f * static_cast<float>(std::min(depth[j], 12)));
      ImGui::AlignTextToFramePadding();
      ImGui::TextUnformatted(joints[j].name.c_str());
      ImGui::SameLine(slider_x);
      float weight = j < state.request().joint_weights.size()
                         ? static_cast<float>(state.request().joint_weights[j])
                         : 0.0f;
      ImGui::SetNextItemWidth(-1);
      if (ImGui::SliderFloat("##w", &weight, 0.0f, 1.0f, "%.2f"))
        state.set_joint_weight(static_cast<int>(j), weight);
      ImGui::PopID();
    }
  }
  ImGui::EndChild();
}

}  // namespace

void draw_weights_panel(ViewerState& state, const PixelRect& r) {
  begin_panel("Joint weights (Eq. 1)", r);
  draw_weights(state, std::max(ImGui::GetContentRegionAvail().y - ImGui::GetFrameHeightWithSpacing(), 40.0f));
  ImGui::End();
}

}  // namespace keyscope::viewer
