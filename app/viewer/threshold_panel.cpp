// The threshold curve of Eq. 2: the dispersion over T on a log scale as a picture
// (panel_pictures.hpp), its minimum marked.
#include "panels.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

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
  // What the plot's picture depends on besides the data (picture_inputs.hpp builds it).
  ThresholdLayout layout;
  layout.x = p0.x;
  layout.y = p0.y;
  layout.width = w;
  layout.height = height;
  layout.scale = framebuffer_scale();
  layout.panel_background = rgba8(ImGui::GetColorU32(ImGuiCol_WindowBg));
  layout.track = rgba8(kTrack);
  layout.curve = rgba8(kAccent);
  layout.minimum = rgba8(kErrorCurve);
  ui.caches.picture_layouts.threshold = layout;
  if (curve.size() < 2) {
    add_background_around(p0, p0);
    dl->AddRectFilled(p0, p1, kTrack, 3.0f);
    dl->AddText(ImVec2(p0.x + 8, p0.y + 8), kLabel, "no threshold for this method");
    return;
  }
  if (ui.caches.curve_extraction != state.extraction_count() || ui.caches.curve_width != w) {
    ui.caches.curve_columns = threshold_columns(curve, w);
    ui.caches.curve_extraction = state.extraction_count();
    ui.caches.curve_width = w;
  }
  // The track, the curve and the minimum's marker as a picture (panel_pictures.hpp) in whole
  // framebuffer pixels, prepared by the run in the frame that swaps its result in (as the
  // timeline's); the label stays text.
  const ThresholdPictureInput in = threshold_picture_input(layout, ui.caches.curve_columns, x);
  const PreparedPictures* prepared = state.prepared_pictures();
  update_picture(ui.caches.threshold_picture, in, prepared && prepared->threshold ? &*prepared->threshold : nullptr);
  const PictureBox box = threshold_picture_box(layout);
  const float scale = layout.scale;
  place_picture(ui.caches.threshold_picture, box.left, box.top);
  // The panel's background around the picture (the window draws none: see draw_timeline).
  const ImVec2 picture_min(static_cast<float>(box.left) / scale, static_cast<float>(box.top) / scale);
  const ImVec2 picture_max(static_cast<float>(box.right) / scale, static_cast<float>(box.bottom) / scale);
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
