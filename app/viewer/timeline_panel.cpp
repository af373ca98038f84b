// The timeline: the frame axis, and as a picture (panel_pictures.hpp) the error curve, the key
// markers, the keys added and removed by the last change, the cluster strip and the glitches;
// the cursor, clicks and drags on it.
#include "panels.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "panel_common.hpp"

namespace keyscope::viewer {

namespace {

void rebuild_timeline_cache(const ViewerState& state, UiCaches& cache, float width) {
  const ExtractionView& x = state.extraction();
  const int frames = state.clip() ? state.clip()->frame_count() : 0;
  const int columns = std::max(static_cast<int>(width), 1);
  cache.error_columns.assign(columns, 0.0f);
  cache.cluster_columns.assign(columns, -1);
  for (int c = 0; c < columns && frames > 0; ++c) {
    const int a = static_cast<int>(static_cast<long long>(c) * frames / columns);
    const int b = std::max(a + 1, static_cast<int>(static_cast<long long>(c + 1) * frames / columns));
    float worst = 0.0f;
    for (int f = a; f < b && f < static_cast<int>(x.frame_error_cm.size()); ++f)
      worst = std::max(worst, static_cast<float>(x.frame_error_cm[f]));
    cache.error_columns[c] = worst;  // max over the column: an error spike never disappears
    const int mid = std::min((a + b) / 2, frames - 1);
    if (mid < static_cast<int>(x.cluster_of_frame.size())) cache.cluster_columns[c] = x.cluster_of_frame[mid];
  }
  cache.timeline_extraction = state.extraction_count();
  cache.timeline_clip = state.clip();
  cache.timeline_width = width;
}

}  // namespace

float TimelineGeometry::x_of_frame(int frame) const {
  return x0 + (static_cast<float>(frame) + 0.5f) * width / static_cast<float>(std::max(frames, 1));
}

int key_marker_at(const TimelineGeometry& tl, const base::KeySet& keys, float x) {
  int best = -1;
  float best_d = 6.0f;
  for (const int key : keys) {
    const float d = std::fabs(tl.x_of_frame(key) - x);
    if (d <= best_d) {
      best_d = d;
      best = key;
    }
  }
  return best;
}

int TimelineGeometry::frame_at(float x) const {
  if (frames <= 0 || width <= 0) return 0;
  return std::clamp(static_cast<int>(std::floor((x - x0) / width * static_cast<float>(frames))), 0, frames - 1);
}

void draw_timeline(ViewerState& state, UiState& ui, const PixelRect& r) {
  begin_panel("Timeline", r, kPictureWindowFlags);
  ui.caches.timeline_picture.shown = false;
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
  ui.caches.timeline = {x0, width, y_axis, y_curve, y_keys, y_diff, y_strip, y_end, frames};
  const TimelineGeometry& tl = ui.caches.timeline;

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
  if (ui.caches.timeline_extraction != state.extraction_count() || ui.caches.timeline_clip != clip || ui.caches.timeline_width != width)
    rebuild_timeline_cache(state, ui.caches, width);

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
  const float peak = std::max(*std::max_element(ui.caches.error_columns.begin(), ui.caches.error_columns.end()), 1e-3f);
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
  const int columns = static_cast<int>(ui.caches.error_columns.size());
  in.curve_y.resize(static_cast<std::size_t>(columns));
  for (int c = 0; c < columns; ++c) in.curve_y[c] = py(y_keys - 2 - ui.caches.error_columns[c] / peak * (curve_h - 6));
  in.curve_x0 = px(x0);
  in.curve_step = scale;
  in.curve_colour = rgba8(kErrorCurve);
  // Cluster strip (dimmed outside the selected cluster): one run per stretch of columns of one cluster.
  const int selected = state.selected_cluster();
  for (int c = 0; c < columns;) {
    const int k = ui.caches.cluster_columns[c];
    int end = c + 1;
    while (end < columns && ui.caches.cluster_columns[end] == k) ++end;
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
  // Edited keys (pinned, added by hand) in their own colour, with a disc on the apex.
  const KeyEdits& edits = state.edits();
  const auto edit_colour = [&](int key) -> ImU32 {
    if (std::binary_search(edits.added.begin(), edits.added.end(), key)) return kHandAddedKey;
    if (std::binary_search(edits.pinned.begin(), edits.pinned.end(), key)) return kPinnedKey;
    return 0;
  };
  for (int key : x.keys) {
    const ImU32 edited = edit_colour(key);
    in.keys.push_back({px(tl.x_of_frame(key)), rgba8(edited != 0 ? edited : to_u32(cluster_colour(key_cluster(key))))});
    if (edited != 0) in.edited.push_back({px(tl.x_of_frame(key)), rgba8(edited)});
  }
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
  update_picture(ui.caches.timeline_picture, in);
  place_picture(ui.caches.timeline_picture, left, top);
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
  // The click that pinned or unpinned a marker (ui.cpp, before the panels) jumps to it too.
  if (clicked) {
    ui.requests.timeline_key_grab = false;
    const int key = ui.requests.timeline_pinned_frame >= 0
                        ? ui.requests.timeline_pinned_frame
                        : (mouse.y >= y_keys && mouse.y < y_diff ? key_marker_at(tl, x.keys, mouse.x) : -1);
    if (key >= 0) {
      state.playback().seek(key);
      ui.requests.timeline_key_grab = true;
    }
  }
  if (active && !ui.requests.timeline_key_grab) state.playback().seek(tl.frame_at(mouse.x));
  if (!active) ui.requests.timeline_key_grab = false;
  if (ImGui::IsItemHovered()) {
    const int hover = tl.frame_at(mouse.x);
    // Over the key row: what the marker is (the legend of the edited keys' colours) and the keys.
    std::string marker;
    if (mouse.y >= y_keys && mouse.y < y_diff) {
      const int key = key_marker_at(tl, x.keys, mouse.x);
      const ImU32 edited = key >= 0 ? edit_colour(key) : 0;
      if (key >= 0)
        marker = "\nkey " + std::to_string(key) +
                 (edited == kHandAddedKey ? ": added by hand (cyan)" : edited == kPinnedKey ? ": pinned (gold)" : ": found");
      marker += "\nclick a key: pin/unpin  K: add at playhead  Delete: remove  Ctrl+Z/Ctrl+Shift+Z: undo/redo";
    }
    ImGui::SetTooltip("frame %d  (%.3f s)%s%s", hover, hover * clip->motion.frame_time,
                      hover < static_cast<int>(x.frame_error_cm.size())
                          ? (std::string("  error ") + std::to_string(x.frame_error_cm[hover]).substr(0, 5) + " cm").c_str()
                          : "",
                      marker.c_str());
  }
  ImGui::End();
}

}  // namespace keyscope::viewer
