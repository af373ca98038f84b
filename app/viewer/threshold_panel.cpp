// The threshold curve of Eq. 2: the dispersion over T on a log scale as a picture
// (panel_pictures.hpp), its minimum marked.
#include "panels.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "panel_common.hpp"

namespace keyscope::viewer {

namespace {

void draw_threshold(const ViewerState& state, UiState& ui, float height) {
  const ExtractionView& x = state.extraction();
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const ImVec2 p0 = ImGui::GetCursorScreenPos();
  const float w = ImGui::GetContentRegionAvail().x;
  const ImVec2 p1(p0.x + w, p0.y + height);
  ImGui::Dummy(ImVec2(w, height));
  const auto& curve = x.dispersion_curve;
  ui.caches.threshold_picture.shown = false;
  if (curve.size() < 2) {
    add_background_around(p0, p0);
    dl->AddRectFilled(p0, p1, kTrack, 3.0f);
    dl->AddText(ImVec2(p0.x + 8, p0.y + 8), kLabel, "no threshold for this method");
    return;
  }
  // One value per pixel column (the minimum in the column, so the minimum stays visible), on a
  // log scale: the curve spans decades near its ends.
  const int columns = std::max(static_cast<int>(w), 2);
  if (ui.caches.curve_extraction != state.extraction_count() || ui.caches.curve_width != w) {
    ui.caches.curve_columns.assign(columns, 0.0f);
    const double n = static_cast<double>(curve.size());
    for (int c = 0; c < columns; ++c) {
      const auto a = static_cast<std::size_t>(c * n / columns);
      const auto b = std::max(a + 1, static_cast<std::size_t>((c + 1) * n / columns));
      double lo = std::numeric_limits<double>::max();
      for (std::size_t i = a; i < std::min(b, curve.size()); ++i)
        if (std::isfinite(curve[i])) lo = std::min(lo, curve[i]);
      ui.caches.curve_columns[c] = static_cast<float>(std::log10(std::max(lo, 1e-12)));
    }
    ui.caches.curve_extraction = state.extraction_count();
    ui.caches.curve_width = w;
  }
  const auto [mn, mx] = std::minmax_element(ui.caches.curve_columns.begin(), ui.caches.curve_columns.end());
  const float lo = *mn, hi = std::max(*mx, *mn + 1e-6f);
  const float top = p0.y + 18, bottom = p1.y - 6;
  auto y_of = [&](float v) { return bottom - (v - lo) / (hi - lo) * (bottom - top); };
  // The track, the curve and the minimum's marker as a picture (panel_pictures.hpp) in whole
  // framebuffer pixels; the label stays text.
  const float scale = framebuffer_scale();
  const int left = pixel_edge(p0.x, scale), right = pixel_edge(p1.x, scale);
  const int picture_top = pixel_edge(p0.y, scale), picture_bottom = pixel_edge(p1.y, scale);
  const auto px = [&](float units) { return units * scale - static_cast<float>(left); };
  const auto py = [&](float units) { return units * scale - static_cast<float>(picture_top); };
  ThresholdPictureInput in;
  in.width = std::max(right - left, 0);
  in.height = std::max(picture_bottom - picture_top, 0);
  in.scale = scale;
  in.panel_background = rgba8(ImGui::GetColorU32(ImGuiCol_WindowBg));
  in.track_colour = rgba8(kTrack);
  in.track_rounding = 3.0f * scale;
  in.curve_y.resize(static_cast<std::size_t>(columns));
  for (int c = 0; c < columns; ++c) in.curve_y[c] = py(y_of(ui.caches.curve_columns[c]));
  in.curve_x0 = px(p0.x);
  in.curve_step = scale;
  in.curve_colour = rgba8(kAccent);
  in.minimum_colour = rgba8(kErrorCurve);
  if (x.threshold_T >= 1) {
    // curve[T - 1] is the value at T (T is 1-based).
    const std::size_t ti = std::min<std::size_t>(static_cast<std::size_t>(x.threshold_T - 1), curve.size() - 1);
    const float tx = p0.x + (static_cast<float>(ti) + 0.5f) * w / static_cast<float>(curve.size());
    in.has_minimum = true;
    in.minimum_x = px(tx);
    // ImGui's AddLine strokes through pixel centres (it adds half a unit); the picture does the same.
    in.minimum_line_x = px(tx + 0.5f);
    in.minimum_line_y0 = py(top - 4 + 0.5f);
    in.minimum_line_y1 = py(bottom + 0.5f);
    in.minimum_y = py(y_of(static_cast<float>(std::log10(std::max(curve[ti], 1e-12)))));
  }
  update_picture(ui.caches.threshold_picture, in);
  place_picture(ui.caches.threshold_picture, left, picture_top);
  // The panel's background around the picture (the window draws none: see draw_timeline).
  const ImVec2 picture_min(static_cast<float>(left) / scale, static_cast<float>(picture_top) / scale);
  const ImVec2 picture_max(static_cast<float>(right) / scale, static_cast<float>(picture_bottom) / scale);
  add_background_around(picture_min, picture_max);
  if (x.threshold_T >= 1) {
    char label[96];
    std::snprintf(label, sizeof label, "min at T = %d   D_T = %.3f", x.threshold_T, x.threshold_D_T);
    dl->AddText(ImVec2(p0.x + 6, p0.y + 3), kLabel, label);
  }
}

}  // namespace

void draw_threshold_panel(const ViewerState& state, UiState& ui, const PixelRect& r) {
  begin_panel("Threshold curve (Eq. 2)", r, ImGuiWindowFlags_NoScrollbar | kPictureWindowFlags);
  draw_window_border();
  draw_threshold(state, ui, std::max(ImGui::GetContentRegionAvail().y, 30.0f));
  ImGui::End();
}

}  // namespace keyscope::viewer
