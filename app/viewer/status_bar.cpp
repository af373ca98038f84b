// The status line: the clip, its glitches and warnings, a file that did not read, the last
// action's message.
#include "panels.hpp"

#include <imgui.h>

#include "panel_common.hpp"

namespace keyscope::viewer {

void draw_status(ViewerState& state, UiState& ui, const PixelRect& r) {
  begin_panel("##status", r, ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoScrollbar);
  const LoadedClip* clip = state.clip();
  if (clip) {
    ImGui::Text("%s   %d frames   %.0f fps   %d joints", clip->name.c_str(), clip->frame_count(),
                1.0 / clip->motion.frame_time, static_cast<int>(clip->motion.joints.size()));
  } else {
    ImGui::TextDisabled("no clip: type a path above or drop a .bvh file on the window");
  }
  if (state.run_pending()) {
    // A run in the background: the panels show the previous result until it lands. Its share
    // done once it has taken longer than a frame.
    ImGui::SameLine(0, 16);
    if (state.run_elapsed_ms() > 16.0)
      ImGui::TextColored(ImVec4(0.55f, 0.75f, 1.0f, 1), "extracting... %.0f%%", 100.0 * state.run_progress());
    else
      ImGui::TextColored(ImVec4(0.55f, 0.75f, 1.0f, 1), "extracting...");
  }
  if (clip && !clip->glitches.empty()) {
    // The orange bars on the timeline; the list on hover (frame, joint, size).
    ImGui::SameLine(0, 16);
    ImGui::TextColored(ImVec4(1.0f, 0.59f, 0.16f, 1), "%d glitch%s (orange on the timeline; bridged)",
                       static_cast<int>(clip->glitches.size()), clip->glitches.size() == 1 ? "" : "es");
    if (ImGui::IsItemHovered()) {
      ImGui::BeginTooltip();
      for (const extract::Glitch& g : clip->glitches)
        ImGui::Text("frame %d (%d frame%s)  %s  %.0f deg", g.first_frame, g.frames, g.frames == 1 ? "" : "s",
                    clip->motion.joints[static_cast<std::size_t>(g.joint)].name.c_str(), g.size_degrees);
      ImGui::EndTooltip();
    }
  }
  if (clip && !clip->warnings.empty()) {
    ImGui::SameLine(0, 16);
    ImGui::TextColored(ImVec4(0.95f, 0.75f, 0.3f, 1), "%d warning%s", static_cast<int>(clip->warnings.size()),
                       clip->warnings.size() == 1 ? "" : "s");
    if (ImGui::IsItemHovered()) {
      ImGui::BeginTooltip();
      for (const auto& w : clip->warnings) ImGui::TextUnformatted(w.to_string().c_str());
      ImGui::EndTooltip();
    }
  }
  if (!state.load_error().empty()) {
    ImGui::SameLine(0, 16);
    ImGui::TextColored(ImVec4(1.0f, 0.42f, 0.42f, 1), "%s", state.load_error().c_str());
    ImGui::SameLine();
    if (ImGui::SmallButton("dismiss")) state.dismiss_load_error();
  } else if (!ui.requests.message.empty()) {
    ImGui::SameLine(0, 16);
    ImGui::TextColored(ui.requests.message_is_error ? ImVec4(1, 0.42f, 0.42f, 1) : ImVec4(0.55f, 0.85f, 0.6f, 1), "%s",
                       ui.requests.message.c_str());
  }
  ImGui::End();
}

}  // namespace keyscope::viewer
