// The 3D viewport's input and camera: its own controls (follow root, frame skeleton), orbit,
// pan and zoom on the scene, and the camera kept on the clip.
#include "panels.hpp"

#include <imgui.h>

#include <glm/glm.hpp>

#include "panel_common.hpp"

namespace keyscope::viewer {

void handle_viewport_input(const ViewerState& state, UiState& ui, const PixelRect& r) {
  ImGui::SetNextWindowPos(ImVec2(r.x, r.y));
  ImGui::SetNextWindowSize(ImVec2(r.width, r.height));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
  ImGui::Begin("##viewport", nullptr,
               kPanelFlags | ImGuiWindowFlags_NoBackground | ImGuiWindowFlags_NoTitleBar |
                   ImGuiWindowFlags_NoScrollbar);
  ImGui::PopStyleVar();
  // The viewport's own controls first: ImGui gives the mouse to the first item submitted under
  // it, so a click on them is theirs (submitted after the scene's button, they never got one).
  ImGui::SetCursorPos(ImVec2(8, 8));
  ImGui::Checkbox("follow root", &ui.prefs.follow_root);
  ImGui::SameLine();
  if (ImGui::SmallButton("frame skeleton")) ui.requests.frame_camera = true;
  if (const LoadedClip* clip = state.clip()) {
    ImGui::SetCursorPos(ImVec2(8, r.height - 24));
    ImGui::TextDisabled("%s%s", clip->name.c_str(),
                        ui.prefs.scene.reconstruction_view == ReconstructionView::SideBySide
                            ? "   left: original   right: reconstruction"
                            : (ui.prefs.scene.reconstruction_view == ReconstructionView::Overlay ? "   overlaid: reconstruction in colour" : ""));
  }
  // The scene under them: drags orbit and pan, the wheel zooms.
  ImGui::SetCursorPos(ImVec2(0, 0));
  ImGui::InvisibleButton("##scene", ImVec2(r.width, r.height),
                         ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight |
                             ImGuiButtonFlags_MouseButtonMiddle);
  const ImGuiIO& io = ImGui::GetIO();
  if (ImGui::IsItemActive()) {
    if (ImGui::IsMouseDragging(ImGuiMouseButton_Left, 0.0f)) ui.prefs.camera.orbit(io.MouseDelta.x, io.MouseDelta.y);
    if (ImGui::IsMouseDragging(ImGuiMouseButton_Right, 0.0f) || ImGui::IsMouseDragging(ImGuiMouseButton_Middle, 0.0f)) {
      ui.prefs.camera.pan(io.MouseDelta.x, io.MouseDelta.y, static_cast<int>(r.height));
      ui.prefs.follow_root = false;
    }
  }
  if (ImGui::IsItemHovered() && io.MouseWheel != 0.0f) ui.prefs.camera.zoom(io.MouseWheel);
  ImGui::End();
}

void update_camera(const ViewerState& state, UiState& ui, const PixelRect& viewport) {
  const LoadedClip* clip = state.clip();
  if (!clip || clip->frame_count() == 0 || clip->positions.cols() < 3) return;
  // The engine's camera works in metres.
  const float metres = static_cast<float>(clip->units_to_cm / 100.0);
  const int f = state.frame();
  const auto point = [&](Eigen::Index c) {
    return glm::vec3(static_cast<float>(clip->positions(f, c)), static_cast<float>(clip->positions(f, c + 1)),
                     static_cast<float>(clip->positions(f, c + 2))) * metres;
  };
  if (ui.requests.frame_camera) {
    // Frame this frame's skeleton (the whole clip's box would be a walk's length), and in the
    // side-by-side view the reconstruction beside it as well.
    render::Bounds box;
    for (Eigen::Index c = 0; c + 2 < clip->positions.cols(); c += 3) box.add(point(c));
    if (ui.prefs.scene.reconstruction_view == ReconstructionView::SideBySide && !box.empty()) {
      const float half = 0.5f * side_by_side_spacing(*clip) * metres;
      box.min.x -= half;
      box.max.x += half;
    }
    ui.prefs.camera.frame(box, viewport.height > 0 ? viewport.width / viewport.height : 16.0f / 9.0f);
    ui.requests.frame_camera = false;
  }
  // Follow the root across the floor; the camera keeps its height so the ground does not bob.
  if (ui.prefs.follow_root) ui.prefs.camera.follow(point(0));
}

}  // namespace keyscope::viewer
