#pragma once
// The panels' data plots as pictures rasterized on the CPU, only when what they show changes:
// the timeline's data layer (grid, per-frame error curve, cluster strip, key markers, added and
// removed keys) and the threshold panel's dispersion curve. Under llvmpipe a frame's ImGui cost
// follows its triangles, and a weight change redrew some 6000 of them here (two or more per
// pixel column of a curve, seven per anti-aliased marker); as pictures they are copied into the
// framebuffer, only the tiles that changed. Pure code: no ImGui, no GL; the panels fill the
// inputs and place the pictures, the host uploads and copies them (picture_texture.hpp).

#include <array>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace keyscope::viewer {

using Rgba8 = std::array<std::uint8_t, 4>;  // straight (not premultiplied) alpha

// Opaque RGBA pixels, top row first.
struct RgbaPicture {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  // width * height * 4
  Rgba8 pixel(int x, int y) const;
  bool operator==(const RgbaPicture&) const = default;
};

// Draws anti-aliased shapes over an opaque background, in pixel coordinates of the picture:
// pixel (i, j) covers [i, i + 1) x [j, j + 1), its centre is (i + 0.5, j + 0.5). Coverage is
// the pixel centre's distance to the shape's edge (a one-pixel ramp), as ImGui's anti-aliased
// lines and fills look; rectangles take the pixels whose centres they hold (GL's rule, as
// ImGui's unrounded filled rectangles).
class PictureCanvas {
 public:
  PictureCanvas(int width, int height, Rgba8 background);

  void fill_rect(float x0, float y0, float x1, float y1, Rgba8 colour);
  // A filled rectangle with corners rounded by `radius`, anti-aliased (ImGui's rounded fill).
  void fill_rounded_rect(float x0, float y0, float x1, float y1, float radius, Rgba8 colour);
  void disc(float cx, float cy, float radius, Rgba8 colour);
  // A line of `thickness` pixels with round ends.
  void line(float x0, float y0, float x1, float y1, float thickness, Rgba8 colour);
  // A filled triangle (either winding).
  void triangle(float ax, float ay, float bx, float by, float cx, float cy, Rgba8 colour);
  // Connected segments through the points, blended once per pixel (the largest coverage of any
  // segment, so the joints do not darken): points[i] = (xs[i], ys[i]).
  void polyline(const std::vector<float>& xs, const std::vector<float>& ys, float thickness, Rgba8 colour);

  const RgbaPicture& picture() const { return picture_; }
  RgbaPicture take_picture() { return std::move(picture_); }  // leaves the canvas empty

 private:
  void blend(int x, int y, float coverage, Rgba8 colour);
  RgbaPicture picture_;
  // polyline's scratch: the largest coverage so far per pixel (zero but where it is drawing),
  // and the pixels it touched.
  std::vector<float> coverage_;
  std::vector<std::uint32_t> touched_;
};

// What the timeline's data layer shows, in the picture's pixels (x from its left edge, y from its
// top). Equal inputs give equal pictures.
struct TimelinePictureInput {
  int width = 0, height = 0;
  float scale = 1.0f;  // pixels per ImGui unit: line widths and marker sizes follow it
  Rgba8 background{};
  // Grid: a vertical line per axis tick, over the curve's row.
  std::vector<float> grid_x;
  float grid_y0 = 0, grid_y1 = 0;
  Rgba8 grid_colour{};
  // The error curve: one point per column, column c at x = curve_x0 + c * curve_step.
  std::vector<float> curve_y;
  float curve_x0 = 0, curve_step = 1;
  Rgba8 curve_colour{};
  // The cluster strip: runs of columns of one cluster, [x0, x1) between strip_y0 and strip_y1.
  struct StripRun {
    float x0 = 0, x1 = 0;
    Rgba8 colour{};
    bool operator==(const StripRun&) const = default;
  };
  std::vector<StripRun> strip;
  float strip_y0 = 0, strip_y1 = 0;
  // Key markers: triangles pointing up, apex at (x, key_top), base at key_bottom.
  struct KeyMarker {
    float x = 0;
    Rgba8 colour{};
    bool operator==(const KeyMarker&) const = default;
  };
  std::vector<KeyMarker> keys;
  float key_top = 0, key_bottom = 0;
  // Keys the user edited (pinned, added): a disc of 2.5 units radius on the marker's apex each.
  std::vector<KeyMarker> edited;
  // Keys the last change removed (a red cross each, in the row between diff_y0 and diff_y1) and
  // added (a green square of 5 units each, its top left corner at (added_left[i], added_top)).
  std::vector<float> removed_x;
  float diff_y0 = 0, diff_y1 = 0;
  std::vector<float> added_left;
  float added_top = 0;
  Rgba8 removed_colour{}, added_colour{};
  // Marker glitches (extract/glitches.hpp): a bar over each one's frames [x0, x1) between
  // glitch_y0 and glitch_y1, at least 2 units wide so that a one-frame glitch shows.
  std::vector<std::pair<float, float>> glitches;
  float glitch_y0 = 0, glitch_y1 = 0;
  Rgba8 glitch_colour{};

  bool operator==(const TimelinePictureInput&) const = default;
};

// Draws the layer, bottom to top: background, grid, curve, glitch bars, strip, removed crosses,
// key markers, edited keys' discs, added squares (the order the panel drew them in as ImGui
// primitives, the discs after).
RgbaPicture rasterize_timeline(const TimelinePictureInput& input);

// What the threshold panel plots, in the picture's pixels: its rounded track (over the panel's
// background, which shows in the corners), the dispersion curve (one point per column) and the
// minimum's marker (a vertical line and a dot).
struct ThresholdPictureInput {
  int width = 0, height = 0;
  float scale = 1.0f;  // pixels per ImGui unit
  Rgba8 panel_background{}, track_colour{};
  float track_rounding = 0;
  std::vector<float> curve_y;
  float curve_x0 = 0, curve_step = 1;
  Rgba8 curve_colour{};
  bool has_minimum = false;
  float minimum_x = 0, minimum_y = 0;                               // the dot's centre
  float minimum_line_x = 0, minimum_line_y0 = 0, minimum_line_y1 = 0;  // the line's
  Rgba8 minimum_colour{};

  bool operator==(const ThresholdPictureInput&) const = default;
};

// Draws the panel: track, curve (two units thick), the minimum's line and dot of 4 units.
RgbaPicture rasterize_threshold(const ThresholdPictureInput& input);

// A picture as a panel keeps it between frames, cut into vertical tiles of kTileWidth pixels,
// each with a revision that counts how often its pixels changed: the host uploads and redraws
// only the tiles whose revision it has not drawn yet.
struct TiledPicture {
  static constexpr int kTileWidth = 32;
  RgbaPicture picture;
  std::vector<std::uint32_t> tile_revision;  // per tile: how often its pixels changed
  int tile_count() const { return (picture.width + kTileWidth - 1) / kTileWidth; }
};

// Makes `tiles` show `next`: a new revision for exactly the tiles whose pixels differ (all of
// them restart at revision 0 on a new size). Returns whether any pixel changed.
bool replace_picture(TiledPicture& tiles, RgbaPicture next);

// A panel's picture with the input it was rasterized from (rasterized again only for another
// input), and where the last frame placed it. The panel leaves that rectangle to the picture
// (nothing of ImGui under it); the host copies the picture there before drawing ImGui's lists
// over it (the cursor, a selection's outline, tooltips).
template <typename Input>
struct CachedPicture {
  bool rasterized = false;
  Input input;
  TiledPicture tiles;
  bool shown = false;    // placed by the last frame
  int left = 0, top = 0;  // its top left corner, framebuffer pixels
  // How many pictures it rasterized itself, and how many prepared ones it installed instead.
  std::uint64_t rasterize_count = 0, install_count = 0;
};
using TimelinePicture = CachedPicture<TimelinePictureInput>;
using ThresholdPicture = CachedPicture<ThresholdPictureInput>;

// A picture rasterized ahead (off the frame that shows it), with the input it was rasterized
// from. Immutable once made: a panel installs a copy.
template <typename Input>
struct PreparedPicture {
  Input input;
  RgbaPicture picture;
};
using PreparedTimelinePicture = PreparedPicture<TimelinePictureInput>;
using PreparedThresholdPicture = PreparedPicture<ThresholdPictureInput>;

// Make the cache show the input: nothing to do when it equals the cached input; else the
// prepared picture when it was rasterized from an equal input (the same pixels, without the
// rasterizing), else rasterized here. Return whether any pixel changed.
bool update_picture(TimelinePicture& cache, const TimelinePictureInput& input,
                    const PreparedTimelinePicture* prepared = nullptr);
bool update_picture(ThresholdPicture& cache, const ThresholdPictureInput& input,
                    const PreparedThresholdPicture* prepared = nullptr);

}  // namespace keyscope::viewer
