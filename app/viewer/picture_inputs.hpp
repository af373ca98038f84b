#pragma once
// The inputs of the panels' pictures (panel_pictures.hpp) as pure functions of what they show
// and of the layout the panel lays them out in. The panels build them every frame; the state's
// run thread builds the same for a result it has just made and rasterizes them there
// (prepare_pictures), so that on a long clip the frame that swaps the result in installs the
// pictures instead of rasterizing them (ViewerState::prepared_pictures). No ImGui: the layouts
// carry the rectangles and colours the panels read from ImGui.

#include <cmath>
#include <optional>
#include <vector>

#include "panel_pictures.hpp"
#include "scene.hpp"
#include "viewer_state.hpp"

namespace keyscope::viewer {

// The first pixel whose centre lies at or after `units` (ImGui's fills take the pixels whose
// centres they cover, so a picture from here to pixel_edge(end) covers what a fill covered).
inline int pixel_edge(float units, float scale) { return static_cast<int>(std::ceil(units * scale - 0.5f)); }

// A colour of the scene (floats) as a picture's bytes, alpha scaled: ImGui's conversion
// (ColorConvertFloat4ToU32: each channel clamped to [0, 1], times 255, rounded), without ImGui.
Rgba8 rgba8_of(const Rgba& colour, float alpha_scale = 1.0f);

// Where the last frame drew the timeline's track, in pixels: its frame columns and its rows
// (top to bottom: axis, error curve, key markers, added/removed keys, cluster strip). Drawing
// and the mouse's hit tests both use it, so a click lands on the frame drawn under it.
struct TimelineGeometry {
  float x0 = 0, width = 0;  // frame f covers [x0 + f * width / frames, x0 + (f + 1) * width / frames)
  float y_axis = 0, y_curve = 0, y_keys = 0, y_diff = 0, y_strip = 0, y_end = 0;
  int frames = 0;
  float x_of_frame(int frame) const;  // the centre of the frame's column
  int frame_at(float x) const;        // the frame whose column holds x, clamped to the clip
};

// The timeline panel as the frame lays it out: its content region (ImGui units, as
// GetCursorScreenPos and GetContentRegionAvail give it), the framebuffer's scale and the colours
// of its data layer. With the data, all its picture depends on.
struct TimelineLayout {
  float origin_x = 0, origin_y = 0;
  float avail_x = 0, avail_y = 0;
  float scale = 1.0f;  // framebuffer pixels per ImGui unit
  Rgba8 track{}, grid{}, curve{}, removed{}, added{}, glitch{}, pinned_key{}, hand_added_key{};
  bool operator==(const TimelineLayout&) const = default;
};

// The rows' heights, ImGui units (the curve's takes what the others leave).
struct TimelineRows {
  static constexpr float kLabelWidth = 64, kAxis = 16, kKeys = 18, kDiff = 10, kStrip = 16;
  float curve = 0;
};
TimelineRows timeline_rows(const TimelineLayout& layout);
TimelineGeometry timeline_geometry(const TimelineLayout& layout, int frames);
// The axis' tick step in frames: labels about 80 units apart.
int timeline_tick_step(int frames, float width);

// The timeline's values per pixel column of a track `width` units wide: the worst frame's error
// (an error spike never disappears) and the cluster of the column's middle frame (-1: none).
struct TimelineColumns {
  std::vector<float> error;
  std::vector<int> cluster;
};
TimelineColumns timeline_columns(const ExtractionView& extraction, int frames, float width);
// The curve's full scale: the worst column (at least 1e-3 cm).
float timeline_peak(const TimelineColumns& columns);

// A picture's rectangle in framebuffer pixels, [left, right) x [top, bottom).
struct PictureBox {
  int left = 0, top = 0, right = 0, bottom = 0;
};
// The timeline's data layer: from the grid under the curve down to the cluster strip.
PictureBox timeline_picture_box(const TimelineLayout& layout, int frames);

// What the timeline's picture shows besides the extraction: the user's key edits, the keys the
// last change added and removed, the selected cluster (-1: none) and the clip's glitches.
struct TimelineMarks {
  const KeyEdits& edits;
  const base::KeySet& added;
  const base::KeySet& removed;
  int selected_cluster = -1;
  const std::vector<extract::Glitch>& glitches;
};
// The timeline's data layer for a clip of `frames` frames (> 0), `columns` made for it.
TimelinePictureInput timeline_picture_input(const TimelineLayout& layout, int frames, const TimelineColumns& columns,
                                            const ExtractionView& extraction, const TimelineMarks& marks);

// The threshold panel's plot as the frame lays it out: its rectangle (ImGui units), the scale
// and the colours.
struct ThresholdLayout {
  float x = 0, y = 0, width = 0, height = 0;
  float scale = 1.0f;
  Rgba8 panel_background{}, track{}, curve{}, minimum{};
  bool operator==(const ThresholdLayout&) const = default;
};
// The dispersion curve of Eq. 2, one value per pixel column of a plot `width` units wide: the
// minimum in the column (so the minimum stays visible), log10 (the curve spans decades).
std::vector<float> threshold_columns(const std::vector<double>& dispersion_curve, float width);
PictureBox threshold_picture_box(const ThresholdLayout& layout);
// The plot's picture for an extraction with a curve (at least two values), `columns` made for it.
ThresholdPictureInput threshold_picture_input(const ThresholdLayout& layout, const std::vector<float>& columns,
                                              const ExtractionView& extraction);

// The layouts the panels last drew their pictures in (none: the panel has not drawn yet), and
// the cluster the timeline showed selected: what a run builds its result's pictures for.
struct PictureLayouts {
  std::optional<TimelineLayout> timeline;
  std::optional<ThresholdLayout> threshold;
  int selected_cluster = -1;
  bool operator==(const PictureLayouts&) const = default;
};

// The pictures of a result for the layouts it was made for (none where the panel shows no
// picture for it: no clip, no threshold curve).
struct PreparedPictures {
  std::optional<PreparedTimelinePicture> timeline;
  std::optional<PreparedThresholdPicture> threshold;
};

// The pictures the panels will show once `next` is swapped in: its keys marked added and
// removed against `shown_keys` (the keys shown until then; null: none of this clip, nothing
// marked) and the selection cleared if `next` has no such cluster, as ViewerState::show does.
PreparedPictures prepare_pictures(const PictureLayouts& layouts, const LoadedClip& clip, const ExtractionView& next,
                                  const KeyEdits& edits, const base::KeySet* shown_keys);

}  // namespace keyscope::viewer
