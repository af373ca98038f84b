#include "picture_inputs.hpp"

#include <algorithm>
#include <cstdint>
#include <limits>

namespace keyscope::viewer {

Rgba8 rgba8_of(const Rgba& colour, float alpha_scale) {
  const auto byte = [](float v) {
    return static_cast<std::uint8_t>(static_cast<int>(std::clamp(v, 0.0f, 1.0f) * 255.0f + 0.5f));
  };
  return {byte(colour[0]), byte(colour[1]), byte(colour[2]), byte(colour[3] * alpha_scale)};
}

float TimelineGeometry::x_of_frame(int frame) const {
  return x0 + (static_cast<float>(frame) + 0.5f) * width / static_cast<float>(std::max(frames, 1));
}

int TimelineGeometry::frame_at(float x) const {
  if (frames <= 0 || width <= 0) return 0;
  return std::clamp(static_cast<int>(std::floor((x - x0) / width * static_cast<float>(frames))), 0, frames - 1);
}

TimelineRows timeline_rows(const TimelineLayout& layout) {
  using R = TimelineRows;
  return {std::max(layout.avail_y - R::kAxis - R::kKeys - R::kDiff - R::kStrip - 4, 20.0f)};
}

TimelineGeometry timeline_geometry(const TimelineLayout& layout, int frames) {
  using R = TimelineRows;
  const float x0 = layout.origin_x + R::kLabelWidth, width = std::max(layout.avail_x - R::kLabelWidth, 1.0f);
  const float y_axis = layout.origin_y, y_curve = y_axis + R::kAxis, y_keys = y_curve + timeline_rows(layout).curve,
              y_diff = y_keys + R::kKeys, y_strip = y_diff + R::kDiff, y_end = y_strip + R::kStrip;
  return {x0, width, y_axis, y_curve, y_keys, y_diff, y_strip, y_end, frames};
}

int timeline_tick_step(int frames, float width) {
  const int raw_step = std::max(1, static_cast<int>(80.0f * static_cast<float>(frames) / width));
  int step = 1;
  for (int s : {1, 2, 5, 10, 20, 50, 100, 120, 200, 250, 500, 1000, 2000, 5000, 10000, 50000})
    if (s >= raw_step) { step = s; break; } else step = s;
  return step;
}

TimelineColumns timeline_columns(const ExtractionView& x, int frames, float width) {
  const int columns = std::max(static_cast<int>(width), 1);
  TimelineColumns out;
  out.error.assign(columns, 0.0f);
  out.cluster.assign(columns, -1);
  for (int c = 0; c < columns && frames > 0; ++c) {
    const int a = static_cast<int>(static_cast<long long>(c) * frames / columns);
    const int b = std::max(a + 1, static_cast<int>(static_cast<long long>(c + 1) * frames / columns));
    float worst = 0.0f;
    for (int f = a; f < b && f < static_cast<int>(x.frame_error_cm.size()); ++f)
      worst = std::max(worst, static_cast<float>(x.frame_error_cm[f]));
    out.error[c] = worst;
    const int mid = std::min((a + b) / 2, frames - 1);
    if (mid < static_cast<int>(x.cluster_of_frame.size())) out.cluster[c] = x.cluster_of_frame[mid];
  }
  return out;
}

float timeline_peak(const TimelineColumns& columns) {
  return std::max(*std::max_element(columns.error.begin(), columns.error.end()), 1e-3f);
}

PictureBox timeline_picture_box(const TimelineLayout& layout, int frames) {
  const TimelineGeometry tl = timeline_geometry(layout, frames);
  const float scale = layout.scale;
  return {pixel_edge(tl.x0, scale), pixel_edge(tl.y_curve, scale), pixel_edge(tl.x0 + tl.width, scale),
          pixel_edge(tl.y_end, scale)};
}

TimelinePictureInput timeline_picture_input(const TimelineLayout& layout, int frames, const TimelineColumns& columns,
                                            const ExtractionView& x, const TimelineMarks& marks) {
  const TimelineGeometry tl = timeline_geometry(layout, frames);
  const float curve_h = timeline_rows(layout).curve;
  const float scale = layout.scale;
  const PictureBox box = timeline_picture_box(layout, frames);
  const auto px = [&](float units) { return units * scale - static_cast<float>(box.left); };
  const auto py = [&](float units) { return units * scale - static_cast<float>(box.top); };
  TimelinePictureInput in;
  in.width = std::max(box.right - box.left, 0);
  in.height = std::max(box.bottom - box.top, 0);
  in.scale = scale;
  in.background = layout.track;
  // ImGui's AddLine strokes through pixel centres (it adds half a unit); the picture does the same.
  const int step = timeline_tick_step(frames, tl.width);
  for (int f = 0; f < frames; f += step) in.grid_x.push_back(px(tl.x_of_frame(f) + 0.5f));
  in.grid_y0 = py(tl.y_curve + 0.5f);
  in.grid_y1 = py(tl.y_keys + 0.5f);
  in.grid_colour = layout.grid;
  // Error curve (max per column), scaled to the clip's worst frame.
  const float peak = timeline_peak(columns);
  const int count = static_cast<int>(columns.error.size());
  in.curve_y.resize(static_cast<std::size_t>(count));
  for (int c = 0; c < count; ++c) in.curve_y[c] = py(tl.y_keys - 2 - columns.error[c] / peak * (curve_h - 6));
  in.curve_x0 = px(tl.x0);
  in.curve_step = scale;
  in.curve_colour = layout.curve;
  // Cluster strip (dimmed outside the selected cluster): one run per stretch of columns of one cluster.
  const int selected = marks.selected_cluster;
  for (int c = 0; c < count;) {
    const int k = columns.cluster[c];
    int end = c + 1;
    while (end < count && columns.cluster[end] == k) ++end;
    if (k >= 0) {
      const float alpha = selected < 0 || selected == k ? 1.0f : 0.25f;
      in.strip.push_back({px(tl.x0 + static_cast<float>(c)), px(tl.x0 + static_cast<float>(end)),
                          rgba8_of(cluster_colour(k), alpha)});
    }
    c = end;
  }
  in.strip_y0 = py(tl.y_strip + 2);
  in.strip_y1 = py(tl.y_end - 2);
  // Key markers coloured by their cluster; edited keys (pinned, added by hand) in their own
  // colour, with a disc on the apex.
  const auto key_cluster = [&](int key) {
    return key < static_cast<int>(x.cluster_of_frame.size()) ? x.cluster_of_frame[key] : -1;
  };
  const auto edit_colour = [&](int key) -> std::optional<Rgba8> {
    if (std::binary_search(marks.edits.added.begin(), marks.edits.added.end(), key)) return layout.hand_added_key;
    if (std::binary_search(marks.edits.pinned.begin(), marks.edits.pinned.end(), key)) return layout.pinned_key;
    return std::nullopt;
  };
  for (int key : x.keys) {
    const std::optional<Rgba8> edited = edit_colour(key);
    in.keys.push_back({px(tl.x_of_frame(key)), edited ? *edited : rgba8_of(cluster_colour(key_cluster(key)))});
    if (edited) in.edited.push_back({px(tl.x_of_frame(key)), *edited});
  }
  in.key_top = py(tl.y_keys + 2);
  in.key_bottom = py(tl.y_keys + TimelineRows::kKeys - 3);
  // Keys the last change removed (red crosses) and added (green squares).
  for (int key : marks.removed) in.removed_x.push_back(px(tl.x_of_frame(key) + 0.5f));
  in.diff_y0 = py(tl.y_diff + 0.5f);
  in.diff_y1 = py(tl.y_diff + TimelineRows::kDiff + 0.5f);
  for (int key : marks.added) in.added_left.push_back(px(std::floor(tl.x_of_frame(key)) - 2.0f));
  in.added_top = py(std::floor(tl.y_diff + TimelineRows::kDiff * 0.5f) - 2.0f);
  in.removed_colour = layout.removed;
  in.added_colour = layout.added;
  // Marker glitches: an orange bar along the top of the curve's row over each glitch's frames.
  for (const extract::Glitch& g : marks.glitches)
    in.glitches.emplace_back(px(tl.x_of_frame(g.first_frame)), px(tl.x_of_frame(g.first_frame + g.frames)));
  in.glitch_y0 = py(tl.y_curve + 1);
  in.glitch_y1 = py(tl.y_curve + 5);
  in.glitch_colour = layout.glitch;
  return in;
}

std::vector<float> threshold_columns(const std::vector<double>& curve, float width) {
  const int columns = std::max(static_cast<int>(width), 2);
  std::vector<float> out(static_cast<std::size_t>(columns), 0.0f);
  const double n = static_cast<double>(curve.size());
  for (int c = 0; c < columns; ++c) {
    const auto a = static_cast<std::size_t>(c * n / columns);
    const auto b = std::max(a + 1, static_cast<std::size_t>((c + 1) * n / columns));
    double lo = std::numeric_limits<double>::max();
    for (std::size_t i = a; i < std::min(b, curve.size()); ++i)
      if (std::isfinite(curve[i])) lo = std::min(lo, curve[i]);
    out[c] = static_cast<float>(std::log10(std::max(lo, 1e-12)));
  }
  return out;
}

PictureBox threshold_picture_box(const ThresholdLayout& layout) {
  const float scale = layout.scale;
  return {pixel_edge(layout.x, scale), pixel_edge(layout.y, scale), pixel_edge(layout.x + layout.width, scale),
          pixel_edge(layout.y + layout.height, scale)};
}

ThresholdPictureInput threshold_picture_input(const ThresholdLayout& layout, const std::vector<float>& columns,
                                              const ExtractionView& x) {
  const auto& curve = x.dispersion_curve;
  const float w = layout.width;
  const auto [mn, mx] = std::minmax_element(columns.begin(), columns.end());
  const float lo = *mn, hi = std::max(*mx, *mn + 1e-6f);
  const float top = layout.y + 18, bottom = layout.y + layout.height - 6;
  const auto y_of = [&](float v) { return bottom - (v - lo) / (hi - lo) * (bottom - top); };
  const float scale = layout.scale;
  const PictureBox box = threshold_picture_box(layout);
  const auto px = [&](float units) { return units * scale - static_cast<float>(box.left); };
  const auto py = [&](float units) { return units * scale - static_cast<float>(box.top); };
  ThresholdPictureInput in;
  in.width = std::max(box.right - box.left, 0);
  in.height = std::max(box.bottom - box.top, 0);
  in.scale = scale;
  in.panel_background = layout.panel_background;
  in.track_colour = layout.track;
  in.track_rounding = 3.0f * scale;
  in.curve_y.resize(columns.size());
  for (std::size_t c = 0; c < columns.size(); ++c) in.curve_y[c] = py(y_of(columns[c]));
  in.curve_x0 = px(layout.x);
  in.curve_step = scale;
  in.curve_colour = layout.curve;
  in.minimum_colour = layout.minimum;
  if (x.threshold_T >= 1) {
    // curve[T - 1] is the value at T (T is 1-based).
    const std::size_t ti = std::min<std::size_t>(static_cast<std::size_t>(x.threshold_T - 1), curve.size() - 1);
    const float tx = layout.x + (static_cast<float>(ti) + 0.5f) * w / static_cast<float>(curve.size());
    in.has_minimum = true;
    in.minimum_x = px(tx);
    // ImGui's AddLine strokes through pixel centres (it adds half a unit); the picture does the same.
    in.minimum_line_x = px(tx + 0.5f);
    in.minimum_line_y0 = py(top - 4 + 0.5f);
    in.minimum_line_y1 = py(bottom + 0.5f);
    in.minimum_y = py(y_of(static_cast<float>(std::log10(std::max(curve[ti], 1e-12)))));
  }
  return in;
}

PreparedPictures prepare_pictures(const PictureLayouts& layouts, const LoadedClip& clip, const ExtractionView& next,
                                  const KeyEdits& edits, const base::KeySet* shown_keys) {
  PreparedPictures out;
  const int frames = clip.frame_count();
  if (layouts.timeline && frames > 0) {
    const base::KeySet added = shown_keys ? key_difference(next.keys, *shown_keys) : base::KeySet{};
    const base::KeySet removed = shown_keys ? key_difference(*shown_keys, next.keys) : base::KeySet{};
    const int selected = layouts.selected_cluster < static_cast<int>(next.clusters.size()) ? layouts.selected_cluster : -1;
    const TimelineGeometry tl = timeline_geometry(*layouts.timeline, frames);
    const TimelineColumns columns = timeline_columns(next, frames, tl.width);
    PreparedTimelinePicture timeline;
    timeline.input = timeline_picture_input(*layouts.timeline, frames, columns, next,
                                            {edits, added, removed, selected, clip.glitches});
    timeline.picture = rasterize_timeline(timeline.input);
    out.timeline = std::move(timeline);
  }
  if (layouts.threshold && next.dispersion_curve.size() >= 2) {
    PreparedThresholdPicture threshold;
    threshold.input = threshold_picture_input(
        *layouts.threshold, threshold_columns(next.dispersion_curve, layouts.threshold->width), next);
    threshold.picture = rasterize_threshold(threshold.input);
    out.threshold = std::move(threshold);
  }
  return out;
}

}  // namespace keyscope::viewer
