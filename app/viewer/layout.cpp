// The fixed layout of the main window (ui.hpp's Layout) for a display size.
#include "ui.hpp"

#include <algorithm>

namespace keyscope::viewer {

Layout compute_layout(float display_width, float display_height) {
  Layout l;
  const float w = std::max(display_width, 320.0f), h = std::max(display_height, 240.0f);
  l.toolbar_rows = w < kToolbarOneRowWidth ? 2 : 1;
  const float toolbar_row_h = 23;  // a frame and the spacing under it
  const float toolbar_h = 34 + toolbar_row_h * static_cast<float>(l.toolbar_rows - 1), status_h = 26;
  const float timeline_h = std::clamp(h * 0.24f, 120.0f, 220.0f);
  // The columns' least widths: the method panel's rows beside its scrollbar (250), the
  // comparison table's six columns beside their own (305). Wider displays give them a share.
  const float left_w = std::clamp(w * 0.22f, 250.0f, 340.0f), right_w = std::clamp(w * 0.26f, 305.0f, 400.0f);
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
  // The reconstruction panel does not scroll: at least its five rows (128).
  const float threshold_h = std::min(130.0f, 0.3f * middle_h);
  const float reconstruction_h = std::min(142.0f, std::max(0.32f * middle_h, 128.0f));
  l.threshold = {l.right.x, l.right.y, l.right.width, threshold_h};
  l.reconstruction = {l.right.x, l.right.y + middle_h - reconstruction_h, l.right.width, reconstruction_h};
  l.clusters = {l.right.x, l.right.y + threshold_h, l.right.width, middle_h - threshold_h - reconstruction_h};
  return l;
}

}  // namespace keyscope::viewer
