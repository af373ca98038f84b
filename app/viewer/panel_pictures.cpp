#include "panel_pictures.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace keyscope::viewer {

Rgba8 RgbaPicture::pixel(int x, int y) const {
  const std::size_t at = (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) * 4;
  return {rgba[at], rgba[at + 1], rgba[at + 2], rgba[at + 3]};
}

PictureCanvas::PictureCanvas(int width, int height, Rgba8 background) {
  picture_.width = std::max(width, 0);
  picture_.height = std::max(height, 0);
  picture_.rgba.resize(static_cast<std::size_t>(picture_.width) * static_cast<std::size_t>(picture_.height) * 4);
  for (std::size_t i = 0; i < picture_.rgba.size(); i += 4) {
    for (std::size_t c = 0; c < 3; ++c) picture_.rgba[i + c] = background[c];
    picture_.rgba[i + 3] = 255;  // opaque: the shapes blend over it, the picture replaces what is under it
  }
}

void PictureCanvas::blend(int x, int y, float coverage, Rgba8 colour) {
  const float a = coverage * static_cast<float>(colour[3]) / 255.0f;
  if (a <= 0.0f) return;
  std::uint8_t* p = &picture_.rgba[(static_cast<std::size_t>(y) * static_cast<std::size_t>(picture_.width) +
                                    static_cast<std::size_t>(x)) * 4];
  // A convex mix of two bytes stays in 0..255: rounded, no clamp needed.
  for (std::size_t c = 0; c < 3; ++c) {
    const float was = static_cast<float>(p[c]);
    p[c] = static_cast<std::uint8_t>(was + (static_cast<float>(colour[c]) - was) * a + 0.5f);
  }
}

namespace {

// The pixels whose centres lie in [lo, hi): the first and one past the last, cut to [0, size).
std::pair<int, int> centre_span(float lo, float hi, int size) {
  const int first = std::max(static_cast<int>(std::ceil(lo - 0.5f)), 0);
  const int last = std::min(static_cast<int>(std::ceil(hi - 0.5f)), size);
  return {first, last};
}

// The pixels a shape reaching [lo, hi) can touch with its one-pixel ramp, cut to [0, size).
std::pair<int, int> touched_span(float lo, float hi, int size) {
  const int first = std::max(static_cast<int>(std::floor(lo - 1.0f)), 0);
  const int last = std::min(static_cast<int>(std::ceil(hi + 1.0f)), size);
  return {first, last};
}

float distance_to_segment(float px, float py, float ax, float ay, float bx, float by) {
  const float dx = bx - ax, dy = by - ay;
  const float length2 = dx * dx + dy * dy;
  const float t = length2 > 0.0f ? std::clamp(((px - ax) * dx + (py - ay) * dy) / length2, 0.0f, 1.0f) : 0.0f;
  const float ex = px - (ax + t * dx), ey = py - (ay + t * dy);
  return std::sqrt(ex * ex + ey * ey);
}

// A line's coverage of a pixel whose centre is `distance` from its middle line: full within
// half the thickness, falling to none over the next pixel (a thin line keeps its weight: a
// one-pixel line through a pixel's centre covers it fully, half a pixel off it covers two halves).
float line_coverage(float distance, float thickness) {
  return std::clamp(0.5f * thickness + 0.5f - distance, 0.0f, 1.0f);
}

}  // namespace

void PictureCanvas::fill_rect(float x0, float y0, float x1, float y1, Rgba8 colour) {
  const auto [xa, xb] = centre_span(x0, x1, picture_.width);
  const auto [ya, yb] = centre_span(y0, y1, picture_.height);
  for (int y = ya; y < yb; ++y)
    for (int x = xa; x < xb; ++x) blend(x, y, 1.0f, colour);
}

void PictureCanvas::fill_rounded_rect(float x0, float y0, float x1, float y1, float radius, Rgba8 colour) {
  const float r = std::clamp(radius, 0.0f, 0.5f * std::min(x1 - x0, y1 - y0));
  const auto [xa, xb] = touched_span(x0, x1, picture_.width);
  const auto [ya, yb] = touched_span(y0, y1, picture_.height);
  for (int y = ya; y < yb; ++y)
    for (int x = xa; x < xb; ++x) {
      const float sx = static_cast<float>(x) + 0.5f, sy = static_cast<float>(y) + 0.5f;
      // Inside the straight part the rectangle's rule (pixel centres); at the corners the
      // distance to the corner's circle.
      const float dx = std::max({x0 + r - sx, sx - (x1 - r), 0.0f});
      const float dy = std::max({y0 + r - sy, sy - (y1 - r), 0.0f});
      if (sx < x0 || sx >= x1 || sy < y0 || sy >= y1) continue;
      if (dx > 0.0f && dy > 0.0f) {
        blend(x, y, std::clamp(r + 0.5f - std::sqrt(dx * dx + dy * dy), 0.0f, 1.0f), colour);
      } else {
        blend(x, y, 1.0f, colour);
      }
    }
}

void PictureCanvas::disc(float cx, float cy, float radius, Rgba8 colour) {
  const auto [xa, xb] = touched_span(cx - radius, cx + radius, picture_.width);
  const auto [ya, yb] = touched_span(cy - radius, cy + radius, picture_.height);
  for (int y = ya; y < yb; ++y)
    for (int x = xa; x < xb; ++x) {
      const float dx = static_cast<float>(x) + 0.5f - cx, dy = static_cast<float>(y) + 0.5f - cy;
      blend(x, y, std::clamp(radius + 0.5f - std::sqrt(dx * dx + dy * dy), 0.0f, 1.0f), colour);
    }
}

void PictureCanvas::line(float x0, float y0, float x1, float y1, float thickness, Rgba8 colour) {
  const float reach = 0.5f * thickness;
  const auto [xa, xb] = touched_span(std::min(x0, x1) - reach, std::max(x0, x1) + reach, picture_.width);
  const auto [ya, yb] = touched_span(std::min(y0, y1) - reach, std::max(y0, y1) + reach, picture_.height);
  for (int y = ya; y < yb; ++y)
    for (int x = xa; x < xb; ++x) {
      const float d = distance_to_segment(static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f, x0, y0, x1, y1);
      blend(x, y, line_coverage(d, thickness), colour);
    }
}

void PictureCanvas::triangle(float ax, float ay, float bx, float by, float cx, float cy, Rgba8 colour) {
  // Signed distance to each edge, positive outside; the pixel's coverage ramps over a pixel
  // centred on the edge (the nearest edge's distance: exact along edges, a slight bevel at corners).
  const float area2 = (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
  if (area2 == 0.0f) return;
  const float orientation = area2 > 0.0f ? 1.0f : -1.0f;
  const float px[3] = {ax, bx, cx}, py[3] = {ay, by, cy};
  float nx[3], ny[3], offset[3];
  for (int e = 0; e < 3; ++e) {
    const int f = (e + 1) % 3;
    const float ex = px[f] - px[e], ey = py[f] - py[e];
    const float length = std::sqrt(ex * ex + ey * ey);
    // The outward normal of edge e -> f.
    nx[e] = orientation * ey / length;
    ny[e] = -orientation * ex / length;
    offset[e] = nx[e] * px[e] + ny[e] * py[e];
  }
  const auto [xa, xb] = touched_span(std::min({ax, bx, cx}), std::max({ax, bx, cx}), picture_.width);
  const auto [ya, yb] = touched_span(std::min({ay, by, cy}), std::max({ay, by, cy}), picture_.height);
  for (int y = ya; y < yb; ++y)
    for (int x = xa; x < xb; ++x) {
      const float sx = static_cast<float>(x) + 0.5f, sy = static_cast<float>(y) + 0.5f;
      float outside = -1e30f;
      for (int e = 0; e < 3; ++e) outside = std::max(outside, nx[e] * sx + ny[e] * sy - offset[e]);
      blend(x, y, std::clamp(0.5f - outside, 0.0f, 1.0f), colour);
    }
}

void PictureCanvas::polyline(const std::vector<float>& xs, const std::vector<float>& ys, float thickness, Rgba8 colour) {
  const std::size_t n = std::min(xs.size(), ys.size());
  if (n == 0) return;
  const auto width = static_cast<std::size_t>(picture_.width);
  coverage_.resize(width * static_cast<std::size_t>(picture_.height), 0.0f);
  touched_.clear();
  const float reach = 0.5f * thickness;
  for (std::size_t i = 0; i + 1 < std::max<std::size_t>(n, 2); ++i) {
    const std::size_t j = std::min(i + 1, n - 1);
    const float x0 = xs[i], y0 = ys[i], x1 = xs[j], y1 = ys[j];
    const auto [xa, xb] = touched_span(std::min(x0, x1) - reach, std::max(x0, x1) + reach, picture_.width);
    const auto [ya, yb] = touched_span(std::min(y0, y1) - reach, std::max(y0, y1) + reach, picture_.height);
    for (int y = ya; y < yb; ++y)
      for (int x = xa; x < xb; ++x) {
        const float d = distance_to_segment(static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f, x0, y0, x1, y1);
        const float covered = line_coverage(d, thickness);
        if (covered <= 0.0f) continue;
        const std::size_t at = static_cast<std::size_t>(y) * width + static_cast<std::size_t>(x);
        if (coverage_[at] == 0.0f) touched_.push_back(static_cast<std::uint32_t>(at));
        coverage_[at] = std::max(coverage_[at], covered);
      }
  }
  // Blended once each, and the scratch left all zero for the next polyline.
  for (const std::uint32_t at : touched_) {
    blend(static_cast<int>(at % width), static_cast<int>(at / width), coverage_[at], colour);
    coverage_[at] = 0.0f;
  }
}

RgbaPicture rasterize_timeline(const TimelinePictureInput& in) {
  PictureCanvas canvas(in.width, in.height, in.background);
  const float s = in.scale;
  for (float x : in.grid_x) canvas.line(x, in.grid_y0, x, in.grid_y1, s, in.grid_colour);
  std::vector<float> curve_x(in.curve_y.size());
  for (std::size_t c = 0; c < curve_x.size(); ++c) curve_x[c] = in.curve_x0 + static_cast<float>(c) * in.curve_step;
  canvas.polyline(curve_x, in.curve_y, s, in.curve_colour);
  for (const auto& [x0, x1] : in.glitches) {
    const float middle = 0.5f * (x0 + x1), half = std::max(0.5f * (x1 - x0), s);
    canvas.fill_rect(middle - half, in.glitch_y0, middle + half, in.glitch_y1, in.glitch_colour);
  }
  for (const auto& run : in.strip) canvas.fill_rect(run.x0, in.strip_y0, run.x1, in.strip_y1, run.colour);
  // A cross of 6 x (row - 2) units per removed key; a triangle 8 units wide per key; a square of
  // 5 units per added key (the sizes the panel used to draw with ImGui).
  for (float x : in.removed_x) {
    canvas.line(x - 3 * s, in.diff_y0 + s, x + 3 * s, in.diff_y1 - s, s, in.removed_colour);
    canvas.line(x + 3 * s, in.diff_y0 + s, x - 3 * s, in.diff_y1 - s, s, in.removed_colour);
  }
  for (const auto& key : in.keys)
    canvas.triangle(key.x, in.key_top, key.x - 4 * s, in.key_bottom, key.x + 4 * s, in.key_bottom, key.colour);
  for (const auto& key : in.edited) canvas.disc(key.x, in.key_top + 2.5f * s, 2.5f * s, key.colour);
  for (float left : in.added_left)
    canvas.fill_rect(left, in.added_top, left + 5 * s, in.added_top + 5 * s, in.added_colour);
  return canvas.take_picture();
}

RgbaPicture rasterize_threshold(const ThresholdPictureInput& in) {
  PictureCanvas canvas(in.width, in.height, in.panel_background);
  const float s = in.scale;
  canvas.fill_rounded_rect(0, 0, static_cast<float>(in.width), static_cast<float>(in.height), in.track_rounding,
                           in.track_colour);
  std::vector<float> curve_x(in.curve_y.size());
  for (std::size_t c = 0; c < curve_x.size(); ++c) curve_x[c] = in.curve_x0 + static_cast<float>(c) * in.curve_step;
  canvas.polyline(curve_x, in.curve_y, 2 * s, in.curve_colour);
  if (in.has_minimum) {
    canvas.line(in.minimum_line_x, in.minimum_line_y0, in.minimum_line_x, in.minimum_line_y1, s, in.minimum_colour);
    canvas.disc(in.minimum_x, in.minimum_y, 4 * s, in.minimum_colour);
  }
  return canvas.take_picture();
}

bool replace_picture(TiledPicture& tiles, RgbaPicture next) {
  if (next.width != tiles.picture.width || next.height != tiles.picture.height || tiles.tile_revision.empty()) {
    tiles.picture = std::move(next);
    tiles.tile_revision.assign(static_cast<std::size_t>(tiles.tile_count()), 0);
    return true;
  }
  bool changed = false;
  const std::size_t row_bytes = static_cast<std::size_t>(next.width) * 4;
  for (int tile = 0; tile < tiles.tile_count(); ++tile) {
    const int x0 = tile * TiledPicture::kTileWidth;
    const std::size_t bytes = static_cast<std::size_t>(std::min(TiledPicture::kTileWidth, next.width - x0)) * 4;
    bool same = true;
    for (int y = 0; y < next.height && same; ++y) {
      const std::size_t at = static_cast<std::size_t>(y) * row_bytes + static_cast<std::size_t>(x0) * 4;
      same = std::memcmp(&next.rgba[at], &tiles.picture.rgba[at], bytes) == 0;
    }
    if (!same) {
      ++tiles.tile_revision[static_cast<std::size_t>(tile)];
      changed = true;
    }
  }
  tiles.picture = std::move(next);
  return changed;
}

namespace {
template <typename Input, typename Rasterize>
bool update_cached(CachedPicture<Input>& cache, const Input& input, const PreparedPicture<Input>* prepared,
                   Rasterize rasterize) {
  if (cache.rasterized && input == cache.input) return false;
  cache.rasterized = true;
  cache.input = input;
  if (prepared != nullptr && prepared->input == input) {
    ++cache.install_count;
    return replace_picture(cache.tiles, prepared->picture);
  }
  ++cache.rasterize_count;
  return replace_picture(cache.tiles, rasterize(input));
}
}  // namespace

bool update_picture(TimelinePicture& cache, const TimelinePictureInput& input, const PreparedTimelinePicture* prepared) {
  return update_cached(cache, input, prepared, rasterize_timeline);
}

bool update_picture(ThresholdPicture& cache, const ThresholdPictureInput& input,
                    const PreparedThresholdPicture* prepared) {
  return update_cached(cache, input, prepared, rasterize_threshold);
}

}  // namespace keyscope::viewer
