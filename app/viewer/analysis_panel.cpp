// The analysis column's middle: two tabs, the clusters (one row each) and the comparison of
// every method at the current key count.
#include "panels.hpp"

#include <imgui.h>

#include <algorithm>
#include <cstdio>

#include "panel_common.hpp"

namespace keyscope::viewer {

namespace {

void draw_clusters(ViewerState& state, float height) {
  const ExtractionView& x = state.extraction();
  if (!begin_table("##clusters", {"#", "first", "last", "size", "key", "dispersion"}, height)) return;
  ImGuiListClipper clipper;
  clipper.Begin(static_cast<int>(x.clusters.size()));
  while (clipper.Step()) {
    for (int i = clipper.DisplayStart; i < clipper.DisplayEnd; ++i) {
      const ClusterRow& c = x.clusters[i];
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::PushID(i);
      const ImVec2 chip = ImGui::GetCursorScreenPos();
      ImGui::GetWindowDrawList()->AddRectFilled(ImVec2(chip.x, chip.y + 2),
                                                ImVec2(chip.x + 8, chip.y + 12),
                                                to_u32(cluster_colour(i)));
      char label[16];
      std::snprintf(label, sizeof label, "   %d", i);
      if (ImGui::Selectable(label, state.selected_cluster() == i,
                            ImGuiSelectableFlags_SpanAllColumns)) {
        state.select_cluster(state.selected_cluster() == i ? -1 : i);
        if (state.selected_cluster() == i && c.key_frame >= 0) state.playback().seek(c.key_frame);
      }
      ImGui::PopID();
      ImGui::TableNextColumn();
      ImGui::Text("%d", c.first);
      ImGui::TableNextColumn();
      ImGui::Text("%d", c.last);
      ImGui::TableNextColumn();
      ImGui::Text("%d", c.size);
      ImGui::TableNextColumn();
      ImGui::Text("%d", c.key_frame);
      ImGui::TableNextColumn();
      ImGui::Text("%.3f", c.dispersion);
    }
  }
  ImGui::EndTable();
}

void draw_comparison(ViewerState& state, const UiState& ui, float height) {
  const int count = static_cast<int>(state.extraction().keys.size());
  if (ImGui::Button("Compare methods")) state.compare_methods();
  char about[64];
  std::snprintf(about, sizeof about, "each at %d keys; on demand", count);
  same_line_if_fits(ImGui::CalcTextSize(about).x);
  ImGui::TextDisabled("%s", about);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("Runs every method of the library once, on demand (the exact optimum alone takes about 0.2 s on "
                      "4511 frames); mean and max: joint position error in cm");
  const auto& rows = state.comparison();
  if (rows.empty()) {
    ImGui::TextDisabled("not run for this clip yet");
    return;
  }
  if (!state.comparison_current())
    ImGui::TextColored(ImVec4(0.95f, 0.75f, 0.3f, 1), "made at %d keys, before the last change", state.comparison_key_count());
  else if (!ui.prefs.hide_timings)
    ImGui::TextDisabled("took %.0f ms; errors in cm", state.comparison_ms());
  else
    ImGui::TextDisabled("at %d keys; errors in cm", state.comparison_key_count());
  if (!begin_table("##comparison", {"method", "keys", "E", "mean", "max", "SSE/opt"},
                   std::max(height - ImGui::GetCursorPosY(), 40.0f)))
    return;
  for (const MethodComparison& row : rows) {
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(row.method.c_str());
    if (!row.error.empty()) {
      ImGui::TableNextColumn();
      ImGui::TextColored(ImVec4(1, 0.42f, 0.42f, 1), "%s", row.error.c_str());
      continue;
    }
    ImGui::TableNextColumn();
    ImGui::Text("%d", row.keys);
    ImGui::TableNextColumn();
    ImGui::Text("%.3f", row.eq7);
    ImGui::TableNextColumn();
    ImGui::Text("%.2f", row.position_mean_cm);
    ImGui::TableNextColumn();
    ImGui::Text("%.1f", row.position_max_cm);
    ImGui::TableNextColumn();
    ImGui::Text("%.2f", row.ratio_to_optimal);
  }
  ImGui::EndTable();
}

}  // namespace

void draw_analysis_panel(ViewerState& state, UiState& ui, const PixelRect& r) {
  // The clusters and the comparison of every method share the middle of the analysis column.
  begin_panel("##analysis", r, ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoTitleBar);
  if (ImGui::BeginTabBar("##analysis_tabs")) {
    char clusters_title[48];
    std::snprintf(clusters_title, sizeof clusters_title, "Clusters (%d)###clusters",
                  static_cast<int>(state.extraction().clusters.size()));
    const auto select = [&](int tab) {
      return ui.requests.select_analysis_tab == tab ? ImGuiTabItemFlags_SetSelected : ImGuiTabItemFlags_None;
    };
    const int request = ui.requests.select_analysis_tab;
    if (ImGui::BeginTabItem(clusters_title, nullptr, select(0))) {
      ui.prefs.analysis_tab = 0;
      draw_clusters(state, std::max(ImGui::GetContentRegionAvail().y, 30.0f));
      ImGui::EndTabItem();
    }
    if (ImGui::BeginTabItem("Compare methods###compare", nullptr, select(1))) {
      ui.prefs.analysis_tab = 1;
      draw_comparison(state, ui, ImGui::GetContentRegionAvail().y + ImGui::GetCursorPosY());
      ImGui::EndTabItem();
    }
    if (request == ui.requests.select_analysis_tab) ui.requests.select_analysis_tab = -1;
    ImGui::EndTabBar();
  }
  ImGui::End();
}

}  // namespace keyscope::viewer
