#pragma once
// Pixel boxes of the framebuffer and the merging of many small damaged ones into few that do not
// overlap: the geometry under the viewer's partial redraws. No GL, no ImGui.

#include <cstddef>
#include <vector>

namespace keyscope::viewer {

// An integer pixel box of the framebuffer, top-left origin, [x0, x1) x [y0, y1).
struct PixelBox {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool empty() const { return x1 <= x0 || y1 <= y0; }
  long long area() const { return empty() ? 0 : static_cast<long long>(x1 - x0) * (y1 - y0); }
  PixelBox intersect(const PixelBox& o) const;
  PixelBox unite(const PixelBox& o) const;  // the bounding box of both (an empty one is ignored)
  bool overlaps(const PixelBox& o) const { return !intersect(o).empty(); }
  bool operator==(const PixelBox&) const = default;
};

// Few boxes for many small damaged ones: every pixel of `boxes` is in one of the result, no two
// of the result overlap (so a pixel is never drawn twice), boxes whose union costs little more
// area than both are joined, and there are at most max(max_boxes, 1) of them. Deterministic.
std::vector<PixelBox> merge_damage_boxes(std::vector<PixelBox> boxes, std::size_t max_boxes);

// `box` without `hole`: at most four boxes (above, below, left, right of it), not overlapping,
// appended to `out`. All of `box` when they do not meet; nothing of an empty box.
void subtract_box(const PixelBox& box, const PixelBox& hole, std::vector<PixelBox>& out);

// Joins boxes that come one after the other (neighbouring triangles: a line of text, a curve)
// while their union wastes at most `slack` pixels over both; each finished run goes to `out`.
// Empty boxes are skipped. flush() ends the current run.
struct RunJoiner {
  std::vector<PixelBox>& out;
  long long slack;
  PixelBox run;
  void add(const PixelBox& box) {
    if (box.empty()) return;
    const PixelBox both = run.unite(box);
    if (run.empty() || both.area() <= run.area() + box.area() + slack) {
      run = both;
    } else {
      out.push_back(run);
      run = box;
    }
  }
  void flush() {
    if (!run.empty()) out.push_back(run);
    run = {};
  }
};

}  // namespace keyscope::viewer
