#include "ui.hpp"

#include <imgui.h>
#include <imgui_internal.h>  // GetActiveID, ClearActiveID: no public way to end an edit
#include <imgui_stdlib.h>

#include <algorithm>
#include <cstdint>
#include <initializer_list>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "keyscope/extract/words.hpp"

namespace keyscope::viewer {

namespace {

constexpr ImGuiWindowFlags kPanelFlags = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                                         ImGuiWindowFlags_NoCollapse |
                                         ImGuiWindowFlags_NoSavedSettings |
                                         ImGuiWindowFlags_NoBringToFrontOnFocus;

ImU32 to_u32(const Rgba& c, float alpha_scale = 1.0f) {
  return ImGui::ColorConvertFloat4ToU32(ImVec4(c[0], c[1], c[2], c[3] * alpha_scale));
}

// ImGui's packed colour (IM_COL32: red in the low byte) as the timeline picture's bytes.
Rgba8 rgba8(ImU32 c) {
  return {static_cast<std::uint8_t>(c & 0xFF), static_cast<std::uint8_t>((c >> 8) & 0xFF),
          static_cast<std::uint8_t>((c >> 16) & 0xFF), static_cast<std::uint8_t>((c >> 24) & 0xFF)};
}

// Framebuffer pixels per ImGui unit (HiDPI); the panels' pictures are drawn in whole pixels.
float framebuffer_scale() {
  const float scale = ImGui::GetIO().DisplayFramebufferScale.x;
  return scale > 0 ? scale : 1.0f;
}

// The first pixel whose centre lies at or after `units` (ImGui's fills take the pixels whose
// centres they cover, so a picture from here to pixel_edge(end) covers what a fill covered).
int pixel_edge(float units, float scale) { return static_cast<int>(std::ceil(units * scale - 0.5f)); }

// Places a panel's picture for this frame with its top left corner at framebuffer pixel (left, top).
template <typename Picture>
void place_picture(Picture& picture, int left, int top) {
  picture.shown = true;
  picture.left = left;
  picture.top = top;
}

// The panels with a picture draw their window's background themselves, around the picture, in
// the background list (under every window): under llvmpipe each full layer over the ~170,000
// pixels a weight change redraws costs about a millisecond, and the host copies the picture
// into its rectangle before ImGui's lists are drawn, so nothing of ImGui may lie under it.
constexpr ImGuiWindowFlags kPictureWindowFlags = ImGuiWindowFlags_NoBackground;

// The current window's background (below its title bar) but for the rectangle [hole_min,
// hole_max), whose edges lie on whole pixels: four rectangles around it that take each pixel once.
void add_background_around(const ImVec2& hole_min, const ImVec2& hole_max) {
  const ImVec2 pos = ImGui::GetWindowPos(), size = ImGui::GetWindowSize();
  const ImVec2 lo(pos.x, pos.y + ImGui::GetFrameHeight()), hi(pos.x + size.x, pos.y + size.y);
  ImDrawList* under = ImGui::GetBackgroundDrawList();
  const ImU32 bg = ImGui::GetColorU32(ImGuiCol_WindowBg);
  if (hole_max.x <= hole_min.x || hole_max.y <= hole_min.y) {
    under->AddRectFilled(lo, hi, bg);
    return;
  }
  under->AddRectFilled(lo, ImVec2(hi.x, hole_min.y), bg);
  under->AddRectFilled(ImVec2(lo.x, hole_max.y), hi, bg);
  under->AddRectFilled(ImVec2(lo.x, hole_min.y), ImVec2(hole_min.x, hole_max.y), bg);
  under->AddRectFilled(ImVec2(hole_max.x, hole_min.y), ImVec2(hi.x, hole_max.y), bg);
}

// ImGui leaves out the border of a window without background: drawn as ImGui does (unclipped by
// the window's inner rectangle).
void draw_window_border() {
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const ImVec2 pos = ImGui::GetWindowPos(), size = ImGui::GetWindowSize();
  dl->PushClipRectFullScreen();
  dl->AddRect(pos, ImVec2(pos.x + size.x, pos.y + size.y), ImGui::GetColorU32(ImGuiCol_Border), 0.0f, 0,
              ImGui::GetStyle().WindowBorderSize);
  dl->PopClipRect();
}

constexpr ImU32 kAccent = IM_COL32(66, 150, 250, 255);
constexpr ImU32 kAdded = IM_COL32(90, 220, 120, 255);
constexpr ImU32 kRemoved = IM_COL32(240, 80, 80, 255);
constexpr ImU32 kCursor = IM_COL32(255, 255, 255, 230);
constexpr ImU32 kErrorCurve = IM_COL32(250, 170, 60, 255);
constexpr ImU32 kTrack = IM_COL32(30, 32, 36, 255);
constexpr ImU32 kGridLine = IM_COL32(70, 74, 82, 255);
constexpr ImU32 kLabel = IM_COL32(170, 175, 185, 255);

void begin_panel(const char* title, const PixelRect& r, ImGuiWindowFlags extra = 0) {
  ImGui::SetNextWindowPos(ImVec2(r.x, r.y));
  ImGui::SetNextWindowSize(ImVec2(r.width, r.height));
  ImGui::Begin(title, nullptr, kPanelFlags | extra);
}

// --- toolbar ------------------------------------------------------------------------------------

void draw_toolbar(ViewerState& state, UiState& ui, const PixelRect& r) {
  begin_panel("##toolbar", r, ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoScrollbar);
  ImGui::TextColored(ImVec4(0.26f, 0.59f, 0.98f, 1.0f), "KeyScope");
  ImGui::SameLine();
  // A path set from outside the field (a file dropped while typing) replaces the typing: an
  // active ImGui text field keeps its own copy of the text and would write that back.
  if (ui.path_field_replaced) {
    if (ImGui::GetActiveID() == ImGui::GetID("##path")) ImGui::ClearActiveID();
    ui.path_field_replaced = false;
  }
  ImGui::SetNextItemWidth(230.0f);
  const bool enter = ImGui::InputTextWithHint("##path", "path to a .bvh file", &ui.path_field,
                                              ImGuiInputTextFlags_EnterReturnsTrue);
  ImGui::SameLine();
  if ((ImGui::Button("Open") || enter) && !ui.path_field.empty()) open_clip(state, ui, ui.path_field);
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

  ImGui::SameLine(0, 18.0f);
  const bool has = state.has_clip();
  if (!has) ImGui::BeginDisabled();
  if (ImGui::Button("Export keys")) ui.want_export = true;
  ImGui::SameLine();
  ImGui::SetNextItemWidth(130.0f);
  ImGui::InputText("##export", &ui.export_path);
  ImGui::SameLine();
  if (ImGui::Button("Screenshot")) ui.want_screenshot = true;
  if (!has) ImGui::EndDisabled();
  ImGui::End();
}

// --- joint weights --------------------------------------------------------------------------------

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

// --- method and settings ---------------------------------------------------------------------------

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
  if (ImGui::InputInt("keys (0: as ISODATA)", &keys, 1, 10)) state.set_key_count(keys);
  if (budget) ImGui::EndDisabled();
  // Error budget (issue 5): the fewest keys whose largest error stays within the slider's value,
  // instead of the method and its count (as `keyscope batch --max-error 2cm|2deg`).
  bool use_budget = budget;
  if (ImGui::Checkbox("max error", &use_budget))
    state.set_error_budget(use_budget ? ui.budget_value : 0.0, ui.budget_degrees);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(92);
  ImGui::SliderFloat("##budget", &ui.budget_value, 0.1f, 30.0f, ui.budget_degrees ? "%.1f deg" : "%.1f cm",
                     ImGuiSliderFlags_Logarithmic);
  if (ImGui::IsItemDeactivatedAfterEdit() && use_budget) state.set_error_budget(ui.budget_value, ui.budget_degrees);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("applied when the slider is let go");
  ImGui::SameLine();
  if (ImGui::Checkbox("deg", &ui.budget_degrees) && use_budget) state.set_error_budget(ui.budget_value, ui.budget_degrees);
  // Eq. 1's per-joint term (`--distance`); the wrap setting belongs to the Euler reading alone.
  const extract::FrameMetric reading = state.request().distance;
  ImGui::SetNextItemWidth(110);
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
    if (!ui.hide_timings) row("time", "%.2f ms", x.time_ms);
    ImGui::EndTable();
  }
}

// --- threshold curve --------------------------------------------------------------------------------

void draw_threshold(const ViewerState& state, UiState& ui, float height) {
  const ExtractionView& x = state.extraction();
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const ImVec2 p0 = ImGui::GetCursorScreenPos();
  const float w = ImGui::GetContentRegionAvail().x;
  const ImVec2 p1(p0.x + w, p0.y + height);
  ImGui::Dummy(ImVec2(w, height));
  const auto& curve = x.dispersion_curve;
  ui.threshold_picture.shown = false;
  if (curve.size() < 2) {
    add_background_around(p0, p0);
    dl->AddRectFilled(p0, p1, kTrack, 3.0f);
    dl->AddText(ImVec2(p0.x + 8, p0.y + 8), kLabel, "no threshold for this method");
    return;
  }
  // One value per pixel column (the minimum in the column, so the minimum stays visible), on a
  // log scale: the curve spans decades near its ends.
  const int columns = std::max(static_cast<int>(w), 2);
  if (ui.cache_curve_extraction != state.extraction_count() || ui.cache_curve_width != w) {
    ui.curve_columns.assign(columns, 0.0f);
    const double n = static_cast<double>(curve.size());
    for (int c = 0; c < columns; ++c) {
      const auto a = static_cast<std::size_t>(c * n / columns);
      const auto b = std::max(a + 1, static_cast<std::size_t>((c + 1) * n / columns));
      double lo = std::numeric_limits<double>::max();
      for (std::size_t i = a; i < std::min(b, curve.size()); ++i)
        if (std::isfinite(curve[i])) lo = std::min(lo, curve[i]);
      ui.curve_columns[c] = static_cast<float>(std::log10(std::max(lo, 1e-12)));
    }
    ui.cache_curve_extraction = state.extraction_count();
    ui.cache_curve_width = w;
  }
  const auto [mn, mx] = std::minmax_element(ui.curve_columns.begin(), ui.curve_columns.end());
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
  for (int c = 0; c < columns; ++c) in.curve_y[c] = py(y_of(ui.curve_columns[c]));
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
  update_picture(ui.threshold_picture, in);
  place_picture(ui.threshold_picture, left, picture_top);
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

// --- tables ----------------------------------------------------------------------------------------

// A scrolling table of `height` pixels with a frozen header row of `columns`; false when ImGui
// skips it (then no EndTable).
bool begin_table(const char* id, std::initializer_list<const char*> columns, float height) {
  constexpr ImGuiTableFlags flags = ImGuiTableFlags_ScrollY | ImGuiTableFlags_RowBg |
                                    ImGuiTableFlags_BordersInnerV | ImGuiTableFlags_SizingStretchProp;
  if (!ImGui::BeginTable(id, static_cast<int>(columns.size()), flags, ImVec2(0, height))) return false;
  ImGui::TableSetupScrollFreeze(0, 1);
  for (const char* column : columns) ImGui::TableSetupColumn(column);
  ImGui::TableHeadersRow();
  return true;
}

// --- clusters --------------------------------------------------------------------------------------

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

// --- comparison of every method ------------------------------------------------------------------

void draw_comparison(ViewerState& state, const UiState& ui, float height) {
  const int count = static_cast<int>(state.extraction().keys.size());
  if (ImGui::Button("Compare methods")) state.compare_methods();
  ImGui::SameLine();
  ImGui::TextDisabled("each at %d keys; on demand", count);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("Runs every method of the library once (the exact optimum alone takes about 0.2 s on 4511 frames)");
  const auto& rows = state.comparison();
  if (rows.empty()) {
    ImGui::TextDisabled("not run for this clip yet");
    return;
  }
  if (!state.comparison_current())
    ImGui::TextColored(ImVec4(0.95f, 0.75f, 0.3f, 1), "made at %d keys, before the last change", state.comparison_key_count());
  else if (!ui.hide_timings)
    ImGui::TextDisabled("took %.0f ms", state.comparison_ms());
  else
    ImGui::TextDisabled("at %d keys", state.comparison_key_count());
  if (!begin_table("##comparison", {"method", "keys", "E", "mean cm", "max cm", "SSE/opt"},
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

// --- reconstruction ---------------------------------------------------------------------------------

void draw_reconstruction(ViewerState& state, UiState& ui) {
  int view = static_cast<int>(ui.scene.reconstruction_view);
  ImGui::RadioButton("off", &view, static_cast<int>(ReconstructionView::Off));
  ImGui::SameLine();
  ImGui::RadioButton("side by side", &view, static_cast<int>(ReconstructionView::SideBySide));
  ImGui::SameLine();
  ImGui::RadioButton("overlaid", &view, static_cast<int>(ReconstructionView::Overlay));
  ui.scene.reconstruction_view = static_cast<ReconstructionView>(view);
  int interp = state.request().interpolation == extract::Interpolation::Slerp ? 1 : 0;
  bool changed = ImGui::RadioButton("linear", &interp, 0);
  ImGui::SameLine();
  changed |= ImGui::RadioButton("slerp", &interp, 1);
  if (changed) state.set_interpolation(interp == 1 ? extract::Interpolation::Slerp : extract::Interpolation::Linear);
  ImGui::SetNextItemWidth(120);
  ImGui::SliderFloat("red at (cm)", &ui.scene.error_full_scale_cm, 1.0f, 50.0f, "%.0f");
  // The colour ramp of the bones.
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const ImVec2 p = ImGui::GetCursorScreenPos();
  const float w = ImGui::GetContentRegionAvail().x;
  for (int i = 0; i < 32; ++i) {
    const float a = w * static_cast<float>(i) / 32.0f, b = w * static_cast<float>(i + 1) / 32.0f;
    dl->AddRectFilled(ImVec2(p.x + a, p.y), ImVec2(p.x + b, p.y + 8),
                      to_u32(error_colour(ui.scene.error_full_scale_cm * static_cast<float>(i) / 31.0f, ui.scene.error_full_scale_cm)));
  }
  ImGui::Dummy(ImVec2(w, 10));
  const auto& errors = state.extraction().frame_error_cm;
  const int f = state.frame();
  if (f >= 0 && f < static_cast<int>(errors.size()))
    ImGui::Text("this frame: %.2f cm mean joint error", errors[f]);
}

// --- timeline ----------------------------------------------------------------------------------------

void rebuild_timeline_cache(const ViewerState& state, UiState& ui, float width) {
  const ExtractionView& x = state.extraction();
  const int frames = state.clip() ? state.clip()->frame_count() : 0;
  const int columns = std::max(static_cast<int>(width), 1);
  ui.error_columns.assign(columns, 0.0f);
  ui.cluster_columns.assign(columns, -1);
  for (int c = 0; c < columns && frames > 0; ++c) {
    const int a = static_cast<int>(static_cast<long long>(c) * frames / columns);
    const int b = std::max(a + 1, static_cast<int>(static_cast<long long>(c + 1) * frames / columns));
    float worst = 0.0f;
    for (int f = a; f < b && f < static_cast<int>(x.frame_error_cm.size()); ++f)
      worst = std::max(worst, static_cast<float>(x.frame_error_cm[f]));
    ui.error_columns[c] = worst;  // max over the column: an error spike never disappears
    const int mid = std::min((a + b) / 2, frames - 1);
    if (mid < static_cast<int>(x.cluster_of_frame.size())) ui.cluster_columns[c] = x.cluster_of_frame[mid];
  }
  ui.cache_extraction = state.extraction_count();
  ui.cache_clip = state.clip();
  ui.cache_width = width;
}

void draw_timeline(ViewerState& state, UiState& ui, const PixelRect& r) {
  begin_panel("Timeline", r, kPictureWindowFlags);
  ui.timeline_picture.shown = false;
  draw_window_border();
  const LoadedClip* clip = state.clip();
  const int frames = clip ? clip->frame_count() : 0;
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  const float label_w = 64.0f;
  const float x0 = origin.x + label_w, width = std::max(avail.x - label_w, 1.0f);
  // Rows, top to bottom: axis, error curve, key markers, added/removed, cluster strip.
  const float axis_h = 16, curve_h = std::max(avail.y - 16 - 18 - 10 - 16 - 4, 20.0f), key_h = 18,
              diff_h = 10, strip_h = 16;
  const float y_axis = origin.y, y_curve = y_axis + axis_h, y_keys = y_curve + curve_h,
              y_diff = y_keys + key_h, y_strip = y_diff + diff_h, y_end = y_strip + strip_h;
  ui.timeline = {x0, width, y_axis, y_curve, y_keys, y_diff, y_strip, y_end, frames};
  const TimelineGeometry& tl = ui.timeline;

  dl->AddText(ImVec2(origin.x, y_curve + 2), kLabel, "error cm");
  dl->AddText(ImVec2(origin.x, y_keys + 2), kLabel, "keys");
  dl->AddText(ImVec2(origin.x, y_strip + 1), kLabel, "clusters");

  ImGui::SetCursorScreenPos(ImVec2(x0, y_axis));
  ImGui::InvisibleButton("##timeline", ImVec2(width, y_end - y_axis));
  const bool active = ImGui::IsItemActive();
  const bool clicked = ImGui::IsItemClicked(ImGuiMouseButton_Left);
  if (frames == 0) {
    add_background_around(ImVec2(x0, y_curve), ImVec2(x0, y_curve));
    dl->AddRectFilled(ImVec2(x0, y_curve), ImVec2(x0 + width, y_end), kTrack);
    ImGui::End();
    return;
  }
  if (ui.cache_extraction != state.extraction_count() || ui.cache_clip != clip || ui.cache_width != width)
    rebuild_timeline_cache(state, ui, width);

  // Axis ticks at a step that keeps labels ~80 px apart.
  const int raw_step = std::max(1, static_cast<int>(80.0f * static_cast<float>(frames) / width));
  int step = 1;
  for (int s : {1, 2, 5, 10, 20, 50, 100, 120, 200, 250, 500, 1000, 2000, 5000, 10000, 50000})
    if (s >= raw_step) { step = s; break; } else step = s;
  for (int f = 0; f < frames; f += step) {
    const float x = tl.x_of_frame(f);
    dl->AddLine(ImVec2(x, y_axis + 10), ImVec2(x, y_curve), kGridLine);
    char t[16];
    std::snprintf(t, sizeof t, "%d", f);
    dl->AddText(ImVec2(x + 2, y_axis - 2), kLabel, t);
  }
  const ExtractionView& x = state.extraction();
  const float peak = std::max(*std::max_element(ui.error_columns.begin(), ui.error_columns.end()), 1e-3f);
  char peak_label[32];
  std::snprintf(peak_label, sizeof peak_label, "%.1f", peak);
  dl->AddText(ImVec2(origin.x, y_curve + 16), kLabel, peak_label);

  // The data layer, from the grid under the curve down to the cluster strip, as a picture
  // (panel_pictures.hpp) in whole framebuffer pixels: those whose centres the track covers.
  const float scale = framebuffer_scale();
  const int left = pixel_edge(x0, scale), right = pixel_edge(x0 + width, scale);
  const int top = pixel_edge(y_curve, scale), bottom = pixel_edge(y_end, scale);
  const auto px = [&](float units) { return units * scale - static_cast<float>(left); };
  const auto py = [&](float units) { return units * scale - static_cast<float>(top); };
  TimelinePictureInput in;
  in.width = std::max(right - left, 0);
  in.height = std::max(bottom - top, 0);
  in.scale = scale;
  in.background = rgba8(kTrack);
  // ImGui's AddLine strokes through pixel centres (it adds half a unit); the picture does the same.
  for (int f = 0; f < frames; f += step) in.grid_x.push_back(px(tl.x_of_frame(f) + 0.5f));
  in.grid_y0 = py(y_curve + 0.5f);
  in.grid_y1 = py(y_keys + 0.5f);
  in.grid_colour = rgba8(IM_COL32(50, 53, 60, 255));
  // Error curve (max per column), scaled to the clip's worst frame.
  const int columns = static_cast<int>(ui.error_columns.size());
  in.curve_y.resize(static_cast<std::size_t>(columns));
  for (int c = 0; c < columns; ++c) in.curve_y[c] = py(y_keys - 2 - ui.error_columns[c] / peak * (curve_h - 6));
  in.curve_x0 = px(x0);
  in.curve_step = scale;
  in.curve_colour = rgba8(kErrorCurve);
  // Cluster strip (dimmed outside the selected cluster): one run per stretch of columns of one cluster.
  const int selected = state.selected_cluster();
  for (int c = 0; c < columns;) {
    const int k = ui.cluster_columns[c];
    int end = c + 1;
    while (end < columns && ui.cluster_columns[end] == k) ++end;
    if (k >= 0) {
      const float alpha = selected < 0 || selected == k ? 1.0f : 0.25f;
      in.strip.push_back({px(x0 + static_cast<float>(c)), px(x0 + static_cast<float>(end)),
                          rgba8(to_u32(cluster_colour(k), alpha))});
    }
    c = end;
  }
  in.strip_y0 = py(y_strip + 2);
  in.strip_y1 = py(y_end - 2);
  // Key markers coloured by their cluster; added keys as green squares, removed keys as red crosses.
  auto key_cluster = [&](int key) {
    return key < static_cast<int>(x.cluster_of_frame.size()) ? x.cluster_of_frame[key] : -1;
  };
  for (int key : x.keys) in.keys.push_back({px(tl.x_of_frame(key)), rgba8(to_u32(cluster_colour(key_cluster(key))))});
  in.key_top = py(y_keys + 2);
  in.key_bottom = py(y_keys + key_h - 3);
  for (int key : state.removed_keys()) in.removed_x.push_back(px(tl.x_of_frame(key) + 0.5f));
  in.diff_y0 = py(y_diff + 0.5f);
  in.diff_y1 = py(y_diff + diff_h + 0.5f);
  for (int key : state.added_keys()) in.added_left.push_back(px(std::floor(tl.x_of_frame(key)) - 2.0f));
  in.added_top = py(std::floor(y_diff + diff_h * 0.5f) - 2.0f);
  in.removed_colour = rgba8(kRemoved);
  in.added_colour = rgba8(kAdded);
  // Marker glitches: an orange bar along the top of the curve's row over each glitch's frames.
  if (const LoadedClip* glitch_clip = state.clip(); glitch_clip != nullptr)
    for (const extract::Glitch& g : glitch_clip->glitches)
      in.glitches.emplace_back(px(tl.x_of_frame(g.first_frame)), px(tl.x_of_frame(g.first_frame + g.frames)));
  in.glitch_y0 = py(y_curve + 1);
  in.glitch_y1 = py(y_curve + 5);
  in.glitch_colour = rgba8(IM_COL32(255, 150, 40, 255));
  update_picture(ui.timeline_picture, in);
  place_picture(ui.timeline_picture, left, top);
  add_background_around(ImVec2(static_cast<float>(left) / scale, static_cast<float>(top) / scale),
                        ImVec2(static_cast<float>(right) / scale, static_cast<float>(bottom) / scale));

  if (selected >= 0 && selected < static_cast<int>(x.clusters.size())) {
    const ClusterRow& s = x.clusters[selected];
    const float a = tl.x_of_frame(s.first) - 1, b = tl.x_of_frame(s.last) + 1;
    dl->AddRectFilled(ImVec2(a, y_curve), ImVec2(b, y_end), IM_COL32(255, 255, 255, 28));
    dl->AddRect(ImVec2(a, y_curve), ImVec2(b, y_end), IM_COL32(255, 255, 255, 160));
  }

  // Cursor: on a draw list of its own (the foreground's), so that while playing the timeline's
  // list stays the same and the host redraws only the cursor's old and new column.
  ImDrawList* cursor = ImGui::GetForegroundDrawList();
  const float cx = tl.x_of_frame(state.frame());
  cursor->PushClipRect(ImVec2(r.x, r.y), ImVec2(r.x + r.width, r.y + r.height));
  cursor->AddLine(ImVec2(cx, y_axis), ImVec2(cx, y_end), kCursor, 1.5f);
  cursor->AddTriangleFilled(ImVec2(cx - 5, y_axis), ImVec2(cx + 5, y_axis), ImVec2(cx, y_axis + 7), kCursor);
  cursor->PopClipRect();

  // Input: a click on a key marker jumps to it (and holds there until release); any other click
  // or drag scrubs.
  // ImGui floors the mouse to its pixel's corner; the pixel's centre is where the user points
  // (else a click lands half a pixel left: on the key left of the marker under it).
  const ImVec2 mouse(ImGui::GetIO().MousePos.x + 0.5f, ImGui::GetIO().MousePos.y + 0.5f);
  if (clicked) {
    ui.timeline_key_grab = false;
    if (mouse.y >= y_keys && mouse.y < y_diff) {
      int best = -1;
      float best_d = 6.0f;
      for (std::size_t i = 0; i < x.keys.size(); ++i) {
        const float d = std::fabs(tl.x_of_frame(x.keys[i]) - mouse.x);
        if (d <= best_d) {
          best_d = d;
          best = static_cast<int>(i);
        }
      }
      if (best >= 0) {
        state.jump_to_key(best);
        ui.timeline_key_grab = true;
      }
    }
  }
  if (active && !ui.timeline_key_grab) state.playback().seek(tl.frame_at(mouse.x));
  if (!active) ui.timeline_key_grab = false;
  if (ImGui::IsItemHovered()) {
    const int hover = tl.frame_at(mouse.x);
    ImGui::SetTooltip("frame %d  (%.3f s)%s", hover, hover * clip->motion.frame_time,
                      hover < static_cast<int>(x.frame_error_cm.size())
                          ? (std::string("  error ") + std::to_string(x.frame_error_cm[hover]).substr(0, 5) + " cm").c_str()
                          : "");
  }
  ImGui::End();
}

// --- status bar ----------------------------------------------------------------------------------------

void draw_status(ViewerState& state, UiState& ui, const PixelRect& r) {
  begin_panel("##status", r, ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoScrollbar);
  const LoadedClip* clip = state.clip();
  if (clip) {
    ImGui::Text("%s   %d frames   %.0f fps   %d joints", clip->name.c_str(), clip->frame_count(),
                1.0 / clip->motion.frame_time, static_cast<int>(clip->motion.joints.size()));
  } else {
    ImGui::TextDisabled("no clip: type a path above or drop a .bvh file on the window");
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
  } else if (!ui.message.empty()) {
    ImGui::SameLine(0, 16);
    ImGui::TextColored(ui.message_is_error ? ImVec4(1, 0.42f, 0.42f, 1) : ImVec4(0.55f, 0.85f, 0.6f, 1), "%s",
                       ui.message.c_str());
  }
  ImGui::End();
}

void handle_keys(ViewerState& state) {
  const ImGuiIO& io = ImGui::GetIO();
  if (io.WantTextInput) return;
  Playback& p = state.playback();
  if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Space), false)) p.toggle_playing();
  if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_LeftArrow))) p.step(-1);
  if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_RightArrow))) p.step(1);
  if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Home), false)) p.first();
  if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_End), false)) p.last();
  if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_PageUp))) state.jump_to_adjacent_key(-1);
  if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_PageDown))) state.jump_to_adjacent_key(1);
}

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
  ImGui::Checkbox("follow root", &ui.follow_root);
  ImGui::SameLine();
  if (ImGui::SmallButton("frame skeleton")) ui.camera_framed = false;
  if (const LoadedClip* clip = state.clip()) {
    ImGui::SetCursorPos(ImVec2(8, r.height - 24));
    ImGui::TextDisabled("%s%s", clip->name.c_str(),
                        ui.scene.reconstruction_view == ReconstructionView::SideBySide
                            ? "   left: original   right: reconstruction"
                            : (ui.scene.reconstruction_view == ReconstructionView::Overlay ? "   overlaid: reconstruction in colour" : ""));
  }
  // The scene under them: drags orbit and pan, the wheel zooms.
  ImGui::SetCursorPos(ImVec2(0, 0));
  ImGui::InvisibleButton("##scene", ImVec2(r.width, r.height),
                         ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight |
                             ImGuiButtonFlags_MouseButtonMiddle);
  const ImGuiIO& io = ImGui::GetIO();
  if (ImGui::IsItemActive()) {
    if (ImGui::IsMouseDragging(ImGuiMouseButton_Left, 0.0f)) ui.camera.orbit(io.MouseDelta.x, io.MouseDelta.y);
    if (ImGui::IsMouseDragging(ImGuiMouseButton_Right, 0.0f) || ImGui::IsMouseDragging(ImGuiMouseButton_Middle, 0.0f)) {
      ui.camera.pan(io.MouseDelta.x, io.MouseDelta.y, static_cast<int>(r.height));
      ui.follow_root = false;
    }
  }
  if (ImGui::IsItemHovered() && io.MouseWheel != 0.0f) ui.camera.zoom(io.MouseWheel);
  ImGui::End();
}

}  // namespace

float TimelineGeometry::x_of_frame(int frame) const {
  return x0 + (static_cast<float>(frame) + 0.5f) * width / static_cast<float>(std::max(frames, 1));
}

int TimelineGeometry::frame_at(float x) const {
  if (frames <= 0 || width <= 0) return 0;
  return std::clamp(static_cast<int>(std::floor((x - x0) / width * static_cast<float>(frames))), 0, frames - 1);
}

Layout compute_layout(float display_width, float display_height) {
  Layout l;
  const float w = std::max(display_width, 320.0f), h = std::max(display_height, 240.0f);
  const float toolbar_h = 34, status_h = 26, timeline_h = std::clamp(h * 0.24f, 120.0f, 220.0f);
  const float left_w = std::clamp(w * 0.22f, 220.0f, 340.0f), right_w = std::clamp(w * 0.26f, 260.0f, 400.0f);
  const float middle_h = h - toolbar_h - status_h - timeline_h;
  l.toolbar = {0, 0, w, toolbar_h};
  l.left = {0, toolbar_h, left_w, middle_h};
  l.right = {w - right_w, toolbar_h, right_w, middle_h};
  l.viewport = {left_w, toolbar_h, w - left_w - right_w, middle_h};
  l.timeline = {0, toolbar_h + middle_h, w, timeline_h};
  l.status = {0, h - status_h, w, status_h};
  const float method_h = std::min(284.0f, 0.6f * middle_h);  // room for the budget row and the time
  l.weights = {l.left.x, l.left.y, l.left.width, middle_h - method_h};
  l.method = {l.left.x, l.left.y + middle_h - method_h, l.left.width, method_h};
  const float threshold_h = std::min(130.0f, 0.3f * middle_h), reconstruction_h = std::min(142.0f, 0.32f * middle_h);
  l.threshold = {l.right.x, l.right.y, l.right.width, threshold_h};
  l.reconstruction = {l.right.x, l.right.y + middle_h - reconstruction_h, l.right.width, reconstruction_h};
  l.clusters = {l.right.x, l.right.y + threshold_h, l.right.width, middle_h - threshold_h - reconstruction_h};
  return l;
}

void apply_theme() {
  ImGui::StyleColorsDark();
  ImGuiStyle& s = ImGui::GetStyle();
  s.WindowRounding = 0.0f;
  s.FrameRounding = 3.0f;
  s.GrabRounding = 3.0f;
  s.WindowBorderSize = 1.0f;
  s.FramePadding = ImVec2(6, 3);
  s.ItemSpacing = ImVec2(6, 4);
  s.WindowPadding = ImVec2(8, 6);
  ImVec4* c = s.Colors;
  c[ImGuiCol_WindowBg] = ImVec4(0.105f, 0.11f, 0.125f, 1.0f);
  c[ImGuiCol_ChildBg] = ImVec4(0.09f, 0.095f, 0.11f, 1.0f);
  c[ImGuiCol_TitleBg] = ImVec4(0.14f, 0.15f, 0.17f, 1.0f);
  c[ImGuiCol_TitleBgActive] = ImVec4(0.16f, 0.18f, 0.21f, 1.0f);
  c[ImGuiCol_Border] = ImVec4(0.04f, 0.04f, 0.05f, 1.0f);
  c[ImGuiCol_FrameBg] = ImVec4(0.17f, 0.18f, 0.21f, 1.0f);
  c[ImGuiCol_FrameBgHovered] = ImVec4(0.22f, 0.24f, 0.28f, 1.0f);
  c[ImGuiCol_Header] = ImVec4(0.26f, 0.59f, 0.98f, 0.35f);
  c[ImGuiCol_TableRowBgAlt] = ImVec4(1, 1, 1, 0.03f);
}

bool open_clip(ViewerState& state, UiState& ui, std::string path) {
  ui.path_field = path;
  ui.path_field_replaced = true;
  if (!state.open(path)) return false;
  ui.camera_framed = false;
  return true;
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
  if (!ui.camera_framed) {
    // Frame this frame's skeleton (the whole clip's box would be a walk's length), and in the
    // side-by-side view the reconstruction beside it as well.
    render::Bounds box;
    for (Eigen::Index c = 0; c + 2 < clip->positions.cols(); c += 3) box.add(point(c));
    if (ui.scene.reconstruction_view == ReconstructionView::SideBySide && !box.empty()) {
      const float half = 0.5f * side_by_side_spacing(*clip) * metres;
      box.min.x -= half;
      box.max.x += half;
    }
    ui.camera.frame(box, viewport.height > 0 ? viewport.width / viewport.height : 16.0f / 9.0f);
    ui.camera_framed = true;
  }
  // Follow the root across the floor; the camera keeps its height so the ground does not bob.
  if (ui.follow_root) ui.camera.follow(point(0));
}

PixelRect draw_ui(ViewerState& state, UiState& ui) {
  const ImGuiIO& io = ImGui::GetIO();
  const Layout layout = compute_layout(io.DisplaySize.x, io.DisplaySize.y);
  handle_keys(state);
  draw_toolbar(state, ui, layout.toolbar);

  begin_panel("Joint weights (Eq. 1)", layout.weights);
  draw_weights(state, std::max(ImGui::GetContentRegionAvail().y - ImGui::GetFrameHeightWithSpacing(), 40.0f));
  ImGui::End();
  begin_panel("Method and settings", layout.method);
  draw_method(state, ui);
  ImGui::End();

  begin_panel("Threshold curve (Eq. 2)", layout.threshold, ImGuiWindowFlags_NoScrollbar | kPictureWindowFlags);
  draw_window_border();
  draw_threshold(state, ui, std::max(ImGui::GetContentRegionAvail().y, 30.0f));
  ImGui::End();
  // The clusters and the comparison of every method share the middle of the analysis column.
  begin_panel("##analysis", layout.clusters, ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoTitleBar);
  if (ImGui::BeginTabBar("##analysis_tabs")) {
    char clusters_title[48];
    std::snprintf(clusters_title, sizeof clusters_title, "Clusters (%d)###clusters",
                  static_cast<int>(state.extraction().clusters.size()));
    const auto select = [&](int tab) {
      return ui.select_analysis_tab == tab ? ImGuiTabItemFlags_SetSelected : ImGuiTabItemFlags_None;
    };
    const int request = ui.select_analysis_tab;
    if (ImGui::BeginTabItem(clusters_title, nullptr, select(0))) {
      ui.analysis_tab = 0;
      draw_clusters(state, std::max(ImGui::GetContentRegionAvail().y, 30.0f));
      ImGui::EndTabItem();
    }
    if (ImGui::BeginTabItem("Compare methods###compare", nullptr, select(1))) {
      ui.analysis_tab = 1;
      draw_comparison(state, ui, ImGui::GetContentRegionAvail().y + ImGui::GetCursorPosY());
      ImGui::EndTabItem();
    }
    if (request == ui.select_analysis_tab) ui.select_analysis_tab = -1;
    ImGui::EndTabBar();
  }
  ImGui::End();
  begin_panel("Reconstruction", layout.reconstruction, ImGuiWindowFlags_NoScrollbar);
  draw_reconstruction(state, ui);
  ImGui::End();

  draw_timeline(state, ui, layout.timeline);
  draw_status(state, ui, layout.status);
  handle_viewport_input(state, ui, layout.viewport);
  update_camera(state, ui, layout.viewport);
  return layout.viewport;
}

}  // namespace keyscope::viewer
