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

void draw_timeline(ViewerState& state, UiState& ui, const PixelRect& r) {
  begin_panel("Timeline", r, kPictureWindowFlags);
  ui.caches.timeline_picture.shown = false;
  draw_window_border();
  const LoadedClip* clip = state.clip();
  const int frames = clip ? clip->frame_count() : 0;
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  // What the data layer's picture depends on besides the data (picture_inputs.hpp builds it).
  TimelineLayout layout;
  layout.origin_x = origin.x;
  layout.origin_y = origin.y;
  layout.avail_x = avail.x;
  layout.avail_y = avail.y;
  layout.scale = framebuffer_scale();
  layout.track = rgba8(kTrack);
  layout.grid = rgba8(IM_COL32(50, 53, 60, 255));
  layout.curve = rgba8(kErrorCurve);
  layout.removed = rgba8(kRemoved);
  layout.added = rgba8(kAdded);
  layout.glitch = rgba8(IM_COL32(255, 150, 40, 255));
  layout.pinned_key = rgba8(kPinnedKey);
  layout.hand_added_key = rgba8(kHandAddedKey);
  ui.caches.picture_layouts.timeline = layout;
  // Rows, top to bottom: axis, error curve, key markers, added/removed, cluster strip.
  ui.caches.timeline = timeline_geometry(layout, frames);
  const TimelineGeometry& tl = ui.caches.timeline;
  const float x0 = tl.x0, width = tl.width;
  const float y_axis = tl.y_axis, y_curve = tl.y_curve, y_keys = tl.y_keys, y_diff = tl.y_diff,
              y_strip = tl.y_strip, y_end = tl.y_end;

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
  const ExtractionView& x = state.extraction();
  if (ui.caches.timeline_extraction != state.extraction_count() || ui.caches.timeline_clip != clip ||
      ui.caches.timeline_width != width) {
    ui.caches.timeline_columns = timeline_columns(x, frames, width);
    ui.caches.timeline_extraction = state.extraction_count();
    ui.caches.timeline_clip = clip;
    ui.caches.timeline_width = width;
  }

  // Axis ticks at a step that keeps labels ~80 px apart.
  const int step = timeline_tick_step(frames, width);
  for (int f = 0; f < frames; f += step) {
    const float tick_x = tl.x_of_frame(f);
    dl->AddLine(ImVec2(tick_x, y_axis + 10), ImVec2(tick_x, y_curve), kGridLine);
    char t[16];
    std::snprintf(t, sizeof t, "%d", f);
    dl->AddText(ImVec2(tick_x + 2, y_axis - 2), kLabel, t);
  }
  const float peak = timeline_peak(ui.caches.timeline_columns);
  char peak_label[32];
  std::snprintf(peak_label, sizeof peak_label, "%.1f", peak);
  dl->AddText(ImVec2(origin.x, y_curve + 16), kLabel, peak_label);

  // The data layer, from the grid under the curve down to the cluster strip, as a picture
  // (panel_pictures.hpp) in whole framebuffer pixels: those whose centres the track covers.
  // The frame that swaps a background run's result in finds it prepared by the run, for this
  // layout if it did not change meanwhile (ViewerState::prepared_pictures).
  const int selected = state.selected_cluster();
  const TimelinePictureInput in =
      timeline_picture_input(layout, frames, ui.caches.timeline_columns, x,
                             {state.edits(), state.added_keys(), state.removed_keys(), selected, clip->glitches});
  const PreparedPictures* prepared = state.prepared_pictures();
  update_picture(ui.caches.timeline_picture, in, prepared && prepared->timeline ? &*prepared->timeline : nullptr);
  const PictureBox box = timeline_picture_box(layout, frames);
  const float scale = layout.scale;
  place_picture(ui.caches.timeline_picture, box.left, box.top);
  add_background_around(ImVec2(static_cast<float>(box.left) / scale, static_cast<float>(box.top) / scale),
                        ImVec2(static_cast<float>(box.right) / scale, static_cast<float>(box.bottom) / scale));

  if (selected >= 0 && selected < static_cast<int>(x.clusters.size())) {
    const ClusterRow& s = x.clusters[selected];
    const float a = tl.x_of_frame(s.first) - 1, b = tl.x_of_frame(s.last) + 1;
    dl->AddRectFilled(ImVec2(a, y_curve), ImVec2(b, y_end), IM_COL32(255, 255, 255, 28));
    dl->AddRect(ImVec2(a, y_curve), ImVec2(b, y_end), IM_COL32(255, 255, 255, 160));
  }

  // The tooltip's legend of the edited keys' colours.
  const KeyEdits& edits = state.edits();
  const auto edit_colour = [&](int key) -> ImU32 {
    if (std::binary_search(edits.added.begin(), edits.added.end(), key)) return kHandAddedKey;
    if (std::binary_search(edits.pinned.begin(), edits.pinned.end(), key)) return kPinnedKey;
    return 0;
  };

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
