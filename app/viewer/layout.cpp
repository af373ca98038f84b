// The fixed layout of the main window (ui.hpp's Layout) for a display size.
#include "ui.hpp"

#include <algorithm>

namespace keyscope::viewer {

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

}  // namespace keyscope::viewer
