#include "keyscope/extract/simplify.hpp"

#include <algorithm>
#include <cmath>
#include <queue>
#include <tuple>

namespace keyscope::extract {

namespace {

struct Split {
  double distance = 0.0;  // Euclidean distance of the worst frame from the chord
  int frame = -1;         // that frame (-1: nothing to split)
  int first = 0;
  int last = 0;
  // Worst first; equal distances split the earlier frame first (deterministic).
  bool operator<(const Split& other) const {
    return std::tie(distance, other.frame) < std::tie(other.distance, frame);
  }
};

Split worst_frame(const ChordCost& cost, int first, int last) {
  Split split{0.0, -1, first, last};
  const int d = cost.column_count();
  const double* a = cost.row(first);
  const double* b = cost.row(last);
  for (int u = first + 1; u < last; ++u) {
    const double s = static_cast<double>(u - first) / static_cast<double>(last - first);
    const double* x = cost.row(u);
    double squared = 0.0;
    for (int c = 0; c < d; ++c) {
      const double r = x[c] - (a[c] + s * (b[c] - a[c]));
      squared += r * r;
    }
    if (squared > split.distance) {
      split.distance = squared;
      split.frame = u;
    }
  }
  split.distance = std::sqrt(split.distance);
  return split;
}

}  // namespace

base::KeySet simplify_keys(const ChordCost& cost, const SimplifyOptions& options) {
  const int n = cost.frame_count();
  if (n == 0) return {};
  if (n == 1) return {0};
  const int limit = options.key_count > 0 ? std::clamp(options.key_count, 2, n) : n;
  base::KeySet keys{0, n - 1};
  std::priority_queue<Split> queue;
  queue.push(worst_frame(cost, 0, n - 1));
  while (static_cast<int>(keys.size()) < limit && !queue.empty()) {
    const Split top = queue.top();
    if (top.frame < 0 || top.distance <= options.tolerance) break;
    queue.pop();
    keys.push_back(top.frame);
    queue.push(worst_frame(cost, top.first, top.frame));
    queue.push(worst_frame(cost, top.frame, top.last));
  }
  // A key count above the number of frames off their chords: fill the longest gaps, so that the
  // count asked for is the count returned (every method of a comparison has the same count).
  std::sort(keys.begin(), keys.end());
  const bool fill = options.key_count > 0 && options.tolerance <= 0.0;
  while (fill && static_cast<int>(keys.size()) < limit) {
    int best = 0;
    for (size_t k = 1; k < keys.size(); ++k)
      if (keys[k] - keys[k - 1] > keys[best + 1] - keys[best]) best = static_cast<int>(k) - 1;
    keys.insert(keys.begin() + best + 1, (keys[best] + keys[best + 1]) / 2);
  }
  return keys;
}

}  // namespace keyscope::extract
