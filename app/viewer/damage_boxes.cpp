#include "damage_boxes.hpp"

#include <algorithm>
#include <cstddef>
#include <utility>

namespace keyscope::viewer {

PixelBox PixelBox::intersect(const PixelBox& o) const {
  return {std::max(x0, o.x0), std::max(y0, o.y0), std::min(x1, o.x1), std::min(y1, o.y1)};
}

PixelBox PixelBox::unite(const PixelBox& o) const {
  if (empty()) return o;
  if (o.empty()) return *this;
  return {std::min(x0, o.x0), std::min(y0, o.y0), std::max(x1, o.x1), std::max(y1, o.y1)};
}

namespace {

using Box = PixelBox;

// Two boxes are joined when their union is at most this many pixels more than both together: a
// box of its own costs a clear and a draw call per command it reaches, which under llvmpipe is
// about what drawing some hundreds more pixels of panel costs.
constexpr long long kNearSlack = 512;
// Above this many boxes, joining runs in their order first (pairwise joining is quadratic).
constexpr std::size_t kPairwiseLimit = 256;
// The strips strip_cover cuts the damage into: the narrowest first, then twice as wide.
constexpr int kFirstStrip = 32;
constexpr int kLastStrip = 512;

// Joins two boxes into their union while `may_join(boxes, i, j)` allows some pair, until none does.
template <typename MayJoin>
void join_while(std::vector<Box>& boxes, MayJoin may_join) {
  for (bool joined = true; joined;) {
    joined = false;
    for (std::size_t i = 0; i < boxes.size(); ++i)
      for (std::size_t j = i + 1; j < boxes.size();) {
        if (may_join(boxes, i, j)) {
          boxes[i] = boxes[i].unite(boxes[j]);
          boxes.erase(boxes.begin() + static_cast<std::ptrdiff_t>(j));
          joined = true;
          j = i + 1;  // the grown box may reach ones it did not
        } else {
          ++j;
        }
      }
  }
}

// Joins every two boxes that overlap or whose union costs at most `slack` more pixels.
void join_pairs(std::vector<Box>& boxes, long long slack) {
  join_while(boxes, [slack](const std::vector<Box>& b, std::size_t i, std::size_t j) {
    return b[i].overlaps(b[j]) || b[i].unite(b[j]).area() - b[i].area() - b[j].area() <= slack;
  });
}

// Disjoint boxes that cover `boxes`: the bounding box of everything cut into vertical strips
// `strip` pixels wide, and in each strip the runs of rows the boxes reach there (runs less than
// slack / strip rows apart joined), each as wide as what reaches it. Unlike joining overlapping
// boxes into their union, a long thin damage (a curve, a row of markers) stays thin.
std::vector<Box> strip_cover(const std::vector<Box>& boxes, int strip, long long slack) {
  Box bound;
  for (const Box& b : boxes) bound = bound.unite(b);
  const long long gap = slack / strip;
  std::vector<Box> out, pieces;
  for (int sx = bound.x0; sx < bound.x1; sx += strip) {
    const Box column{sx, bound.y0, std::min(sx + strip, bound.x1), bound.y1};
    pieces.clear();
    for (const Box& b : boxes)
      if (const Box piece = b.intersect(column); !piece.empty()) pieces.push_back(piece);
    std::sort(pieces.begin(), pieces.end(), [](const Box& a, const Box& b) { return a.y0 < b.y0 || (a.y0 == b.y0 && a.x0 < b.x0); });
    Box run;
    for (const Box& piece : pieces) {
      if (!run.empty() && piece.y0 > run.y1 + gap) {
        out.push_back(run);
        run = {};
      }
      run = run.unite(piece);
    }
    if (!run.empty()) out.push_back(run);
  }
  return out;
}

// Joins two disjoint boxes whose union costs at most `slack` more pixels and overlaps no third
// box, until none are left that could: the boxes stay disjoint.
void join_disjoint(std::vector<Box>& boxes, long long slack) {
  join_while(boxes, [slack](const std::vector<Box>& b, std::size_t i, std::size_t j) {
    const Box both = b[i].unite(b[j]);
    if (both.area() - b[i].area() - b[j].area() > slack) return false;
    for (std::size_t k = 0; k < b.size(); ++k)
      if (k != i && k != j && both.overlaps(b[k])) return false;
    return true;
  });
}

}  // namespace

std::vector<PixelBox> merge_damage_boxes(std::vector<PixelBox> boxes, std::size_t max_boxes) {
  max_boxes = std::max<std::size_t>(max_boxes, 1);
  boxes.erase(std::remove_if(boxes.begin(), boxes.end(), [](const Box& b) { return b.empty(); }), boxes.end());
  long long slack = kNearSlack;
  while (boxes.size() > kPairwiseLimit) {
    std::vector<Box> joined;
    RunJoiner runs{joined, slack, {}};
    for (const Box& box : boxes) runs.add(box);
    runs.flush();
    boxes = std::move(joined);
    slack = std::max<long long>(slack * 4, 256);
  }
  // Thin strips first, wider ones while that gives too many boxes.
  for (int strip = kFirstStrip; strip <= kLastStrip; strip *= 2) {
    std::vector<Box> cover = strip_cover(boxes, strip, kNearSlack);
    if (cover.size() > kPairwiseLimit) continue;  // join_disjoint is cubic: wider strips first
    join_disjoint(cover, kNearSlack);
    if (cover.size() <= max_boxes) return cover;
  }
  // Still too many: overlapping boxes joined into their union, the cheapest joins first.
  for (;;) {
    join_pairs(boxes, slack);
    if (boxes.size() <= max_boxes) return boxes;
    slack = std::max<long long>(slack * 4, 256);  // too many: join the cheapest ones next
  }
}

void subtract_box(const PixelBox& box, const PixelBox& hole, std::vector<PixelBox>& out) {
  const PixelBox cut = box.intersect(hole);
  if (cut.empty()) {
    if (!box.empty()) out.push_back(box);
    return;
  }
  const PixelBox pieces[] = {{box.x0, box.y0, box.x1, cut.y0},
                             {box.x0, cut.y1, box.x1, box.y1},
                             {box.x0, cut.y0, cut.x0, cut.y1},
                             {cut.x1, cut.y0, box.x1, cut.y1}};
  for (const PixelBox& piece : pieces)
    if (!piece.empty()) out.push_back(piece);
}

}  // namespace keyscope::viewer
