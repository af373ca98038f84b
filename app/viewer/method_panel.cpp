// The method and its settings: the method, the key count, the error budget, Eq. 1's reading,
// the cluster rule, and the extraction's results.
#include "panels.hpp"

#include <imgui.h>

#include <algorithm>
#include <string>
#include <string_view>

#include "keyscope/extract/words.hpp"
#include "panel_common.hpp"

namespace keyscope::viewer {

namespace {

void draw_method(ViewerState& state, UiState& ui) {
  const auto& methods = state.methods();
  const std::string current = state.request().method;
  const bool budget = state.request().max_error > 0.0;
  if (budget) ImGui::BeginDisabled();
  ImGui::SetNextItemWidth(-1);
  if (ImGui::BeginCombo("##method", current.c_str())) {
    for (const auto& m : methods)
      if (ImGui::Selectable(m.c_str(), m == current)) state.set_method(m);
    ImGui::EndCombo();
  }
  int keys = state.request().keys;
  ImGui::SetNextItemWidth(110);
  if (ImGui::InputInt("keys (0: auto)", &keys, 1, 10)) state.set_key_count(keys);
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
    ImGui::SetTooltip("key count of the fixed-count methods; 0: as many as ISODATA finds");
  if (budget) ImGui::EndDisabled();
  // Error budget: the fewest keys whose largest error stays within the slider's value,
  // instead of the method and its count (as `keyscope batch --max-error 2cm|2deg`).
  bool use_budget = budget;
  if (ImGui::Checkbox("max error", &use_budget))
    state.set_error_budget(use_budget ? ui.prefs.budget_value : 0.0, ui.prefs.budget_degrees);
  ImGui::SameLine();
  // The slider gives up width on a narrow panel so that "deg" stays beside it.
  const ImGuiStyle& style = ImGui::GetStyle();
  const float deg_width = ImGui::GetFrameHeight() + style.ItemInnerSpacing.x + ImGui::CalcTextSize("deg").x;
  ImGui::SetNextItemWidth(std::min(92.0f, ImGui::GetContentRegionAvail().x - style.ItemSpacing.x - deg_width));
  ImGui::SliderFloat("##budget", &ui.prefs.budget_value, 0.1f, 30.0f, ui.prefs.budget_degrees ? "%.1f deg" : "%.1f cm",
                     ImGuiSliderFlags_Logarithmic);
  if (ImGui::IsItemDeactivatedAfterEdit() && use_budget) state.set_error_budget(ui.prefs.budget_value, ui.prefs.budget_degrees);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("applied when the slider is let go");
  ImGui::SameLine();
  if (ImGui::Checkbox("deg", &ui.prefs.budget_degrees) && use_budget) state.set_error_budget(ui.prefs.budget_value, ui.prefs.budget_degrees);
  // Eq. 1's per-joint term (`--distance`); the wrap setting belongs to the Euler reading alone.
  const extract::FrameMetric reading = state.request().distance;
  ImGui::SetNextItemWidth(std::min(
      110.0f, ImGui::GetContentRegionAvail().x - style.ItemInnerSpacing.x - ImGui::CalcTextSize("Eq. 1 distance").x));
  if (ImGui::BeginCombo("Eq. 1 distance", std::string(extract::to_string(reading)).c_str())) {
    for (const std::string_view word : extract::words<extract::FrameMetric>()) {
      extract::FrameMetric metric{};
      if (!extract::parse(word, metric)) continue;
      if (ImGui::Selectable(std::string(word).c_str(), metric == reading)) state.set_distance(metric);
    }
    ImGui::EndCombo();
  }
  const bool euler = reading == extract::FrameMetric::Euler;
  if (!euler) ImGui::BeginDisabled();
  bool wrap = state.request().angle_difference == extract::AngleDifference::Wrapped;
  if (ImGui::Checkbox("wrap angle differences", &wrap))
    state.set_angle_difference(wrap ? extract::AngleDifference::Wrapped : extract::AngleDifference::Raw);
  if (!euler) ImGui::EndDisabled();
  bool pose = state.request().cluster_space == extract::ClusterSpace::Pose;
  if (ImGui::Checkbox("clusters in pose space", &pose))
    state.set_cluster_space(pose ? extract::ClusterSpace::Pose : extract::ClusterSpace::Runs);

  const ExtractionView& x = state.extraction();
  ImGui::Spacing();
  if (!x.error.empty()) {
    ImGui::TextColored(ImVec4(1, 0.4f, 0.4f, 1), "%s", x.error.c_str());
    return;
  }
  if (ImGui::BeginTable("##results", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV)) {
    // The names as wide as the longest, the values the rest: both whole on a narrow panel.
    ImGui::TableSetupColumn("name", ImGuiTableColumnFlags_WidthFixed);
    ImGui::TableSetupColumn("value", ImGuiTableColumnFlags_WidthStretch);
    auto row = [](const char* name, const char* fmt, double value) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(name);
      ImGui::TableNextColumn();
      ImGui::Text(fmt, value);
    };
    const int frames = state.clip() ? state.clip()->frame_count() : 0;
    if (budget) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextUnformatted("method");
      ImGui::TableNextColumn();
      ImGui::Text("budget %.1f %s", state.request().max_error, state.request().max_error_degrees ? "deg" : "cm");
    }
    row("key-frames", "%.0f", static_cast<double>(x.keys.size()));
    row("compression", "%.1f %%", frames > 0 ? 100.0 * static_cast<double>(x.keys.size()) / frames : 0.0);
    row("E (Eq. 7)", "%.4f", x.eq7);
    row("pos. error mean", "%.2f cm", x.position_mean_cm);
    row("pos. error max", "%.2f cm", x.position_max_cm);
    row("clusters", "%.0f", static_cast<double>(x.clusters.size()));
    if (!ui.prefs.hide_timings) row("time", "%.2f ms", x.time_ms);
    ImGui::EndTable();
  }
}

}  // namespace

void draw_method_panel(ViewerState& state, UiState& ui, const PixelRect& r) {
  begin_panel("Method and settings", r);
  draw_method(state, ui);
  ImGui::End();
}

}  // namespace keyscope::viewer
