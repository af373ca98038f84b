#pragma once
// Line charts drawn offscreen: OSMesa (render::OffscreenContext) and Dear ImGui's draw lists
// (lines, markers, text) through KeyScope's OpenGL3 backend, read back as an image for
// render::write_png (atomic). What `keyscope compare --plot` draws; no window, no display.

#include <string>
#include <vector>

#include "keyscope/render/image.hpp"

namespace keyscope::plot {

struct Series {
  std::string name;
  std::vector<double> x, y;  // same length; one point draws a marker alone (no line)
};

struct Chart {
  std::string title;
  std::string x_label;
  std::string y_label;
  bool log_y = false;  // decades (and 2, 5 between them on short ranges) as ticks; y must be > 0
  bool legend = true;  // the series' names and colours, top right inside the frame
  std::vector<Series> series;
};

// The charts side by side in a width x height picture (white background): each with a frame,
// ticks and tick labels on both axes, axis labels, a title and a legend (a colour per series,
// the same colour for the same series index in every chart). Points that are not finite (or
// <= 0 on a log axis) are left out. Throws std::runtime_error when no offscreen GL context can
// be made. Deterministic for the same input on the same Mesa.
render::Image draw_charts(const std::vector<Chart>& charts, int width, int height);

// "WIDTHxHEIGHT" with each in [min_side, 8192]. False for anything else.
bool parse_size(const std::string& text, int& width, int& height, int min_side);

}  // namespace keyscope::plot
