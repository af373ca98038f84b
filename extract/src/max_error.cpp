#include "keyscope/extract/max_error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "keyscope/extract/cubic.hpp"

namespace keyscope::extract {

SegmentMaxError channel_max_error(const ChordCost& values) {
  return [&values](int i, int j, double stop_above) {
    using Row = Eigen::Map<const Eigen::RowVectorXd>;
    const int d = values.column_count();
    if (d == 0) return 0.0;
    const Row a(values.row(i), d);
    const Row b(values.row(j), d);
    double worst = 0.0;
    for (int u = i + 1; u < j; ++u) {
      const double s = static_cast<double>(u - i) / static_cast<double>(j - i);
      // The same operations per column as a scalar loop (so the same values), in vector
      // registers: this is most of the error budget's and minimax's time.
      worst = std::max(worst, (Row(values.row(u), d) - (a + s * (b - a))).cwiseAbs().maxCoeff());
      if (worst > stop_above) return worst;
    }
    return worst;
  };
}

SegmentMaxError point_max_error(const base::ChannelMatrix& positions) {
  return [&positions](int i, int j, double stop_above) {
    const int points = static_cast<int>(positions.cols() / 3);
    const double stop_squared = stop_above * stop_above;
    double worst = 0.0;
    for (int u = i + 1; u < j; ++u) {
      const double s = static_cast<double>(u - i) / static_cast<double>(j - i);
      for (int p = 0; p < points; ++p) {
        double squared = 0.0;
        for (int axis = 0; axis < 3; ++axis) {
          const int c = 3 * p + axis;
          const double r = positions(u, c) - ((1.0 - s) * positions(i, c) + s * positions(j, c));
          squared += r * r;
        }
        worst = std::max(worst, squared);
      }
      if (worst > stop_squared) break;
    }
    return std::sqrt(worst);
  };
}

namespace {

// The farthest end frame the greedy accepts from key `from`: doubles the length while the
// segment stays within the tolerance, then bisects between the last good and first bad length.
int farthest_within(const SegmentMaxError& error, int from, int last, double tolerance) {
  int good = from + 1;  // a segment with no interior frame is exact
  if (good >= last) return last;
  int step = 2;
  int bad = -1;
  while (true) {
    const int probe = std::min(from + step, last);
    if (error(from, probe, tolerance) <= tolerance) {
      good = probe;
      if (probe == last) return last;
      step *= 2;
    } else {
      bad = probe;
      break;
    }
  }
  while (bad - good > 1) {
    const int middle = good + (bad - good) / 2;
    (error(from, middle, tolerance) <= tolerance ? good : bad) = middle;
  }
  return good;
}

}  // namespace

namespace {

// The farthest end a segment from each start may reach: the first pin after it (n - 1: none).
std::vector<int> farthest_ends(int n, const base::KeySet& pinned) {
  std::vector<int> farthest_end(static_cast<size_t>(n), n - 1);
  std::vector<char> is_pin(static_cast<size_t>(n), 0);
  for (const int p : pinned)
    if (p > 0 && p < n - 1) is_pin[static_cast<size_t>(p)] = 1;
  for (int i = n - 2; i >= 0; --i)
    farthest_end[static_cast<size_t>(i)] = is_pin[static_cast<size_t>(i + 1)] ? i + 1 : farthest_end[static_cast<size_t>(i + 1)];
  return farthest_end;
}

// The breadth-first search of budget_keys with its stopping rule given: first_bad_window[e] is
// the length of a window of frames ending at e that lies in the interior of no segment within
// the tolerance (n + 1: none known). No segment jumps over a pin.
base::KeySet budget_keys_with_windows(const SegmentMaxError& error, int n, const std::vector<int>& first_bad_window,
                                      double tolerance, const base::KeySet& pinned) {
  const std::vector<int> farthest_end = farthest_ends(n, pinned);
  // Breadth-first over key frames: dist[j] = fewest segments from frame 0 to a key at j.
  std::vector<int> parent(n, -1);
  std::vector<char> reached(n, 0);
  std::vector<int> queue{0};
  reached[0] = 1;
  for (size_t head = 0; head < queue.size() && !reached[n - 1]; ++head) {
    const int i = queue[head];
    for (int j = i + 1; j <= farthest_end[static_cast<size_t>(i)]; ++j) {
      // Frame j - 1 just joined the interior (frames i+1 .. j-1): if a window of the interior
      // ending there fits no line within the tolerance, no chord from i to j or beyond does.
      if (j >= i + 2 && first_bad_window[static_cast<size_t>(j - 1)] <= j - 1 - i) break;
      if (reached[j]) continue;
      if (j == i + 1 || error(i, j, tolerance) <= tolerance) {
        reached[j] = 1;
        parent[j] = i;
        queue.push_back(j);
      }
    }
  }
  base::KeySet keys;
  for (int j = n - 1; j >= 0; j = parent[j]) keys.push_back(j);
  std::reverse(keys.begin(), keys.end());
  return keys;
}

}  // namespace

base::KeySet budget_keys(const SegmentMaxError& error, const ChordCost& bounds, double tolerance,
                         const base::KeySet& pinned) {
  const int n = bounds.frame_count();
  if (n <= 0) return {};
  if (n == 1) return {0};
  const double allowed = tolerance * tolerance;
  // The stopping rule: a window of frames [e - length + 1, e] (length 4, 8, 16, ...) in which
  // some column fits no line within the tolerance lies in the interior of no chord within it.
  // It depends on the window's last frame e, not on the key the chord starts from, so each
  // frame's shortest such window is found once: first_bad_window[e] (a length; n + 1: none).
  std::vector<int> first_bad_window(static_cast<size_t>(n), n + 1);
  for (int e = 0; e < n; ++e)
    for (int length = 4; length <= e + 1; length *= 2)
      if (bounds.largest_column_line_fit(e - length + 1, e) > length * allowed * (1 + 1e-9) + bounds.rounding()) {
        first_bad_window[static_cast<size_t>(e)] = length;
        break;
      }
  return budget_keys_with_windows(error, n, first_bad_window, tolerance, pinned);
}

base::KeySet budget_keys(const SegmentMaxError& error, const CubicCost& bounds, double tolerance,
                         const base::KeySet& pinned) {
  const int n = bounds.frame_count();
  if (n <= 0) return {};
  if (n == 1) return {0};
  // The same rule for cubics: an aligned block of frames in which some column fits no cubic
  // within the tolerance lies in the interior of no Hermite segment within it.
  return budget_keys_with_windows(error, n, bounds.bad_window_lengths(tolerance), tolerance, pinned);
}

namespace {

// The fitted Hermite (cubic.hpp) of `columns` columns of row-major `values` over segment (i, j),
// frame by frame: calls visit(u, residuals of that frame) until it returns false.
template <typename Visit>
void hermite_residuals(const double* values, int stride, int columns, int i, int j, Eigen::ArrayXd& out_tangent,
                       Eigen::ArrayXd& in_tangent, Eigen::ArrayXd& residual, Visit&& visit) {
  const int length = j - i;
  out_tangent.resize(columns);
  in_tangent.resize(columns);
  residual.resize(columns);
  const double* start = values + static_cast<long>(i) * stride;
  const double* end = values + static_cast<long>(j) * stride;
  for (int c = 0; c < columns; ++c) {
    const std::array<double, 2> tangents = fit_hermite_tangents(start + c, stride, length);
    out_tangent[c] = tangents[0];
    in_tangent[c] = tangents[1];
  }
  for (int u = i + 1; u < j; ++u) {
    const std::array<double, 4> h = hermite_basis(static_cast<double>(u - i) / length);
    const double* at = values + static_cast<long>(u) * stride;
    for (int c = 0; c < columns; ++c)
      residual[c] = at[c] - (h[0] * start[c] + h[1] * length * out_tangent[c] + h[2] * end[c] +
                             h[3] * length * in_tangent[c]);
    if (!visit(u, residual)) return;
  }
}

}  // namespace

SegmentMaxError cubic_channel_max_error(const CubicCost& values) {
  return [&values](int i, int j, double stop_above) {
    const int d = values.column_count();
    if (d == 0 || j - i <= 2) return 0.0;  // one interior frame: the tangents fit it
    Eigen::ArrayXd out, in, residual;
    double worst = 0.0;
    hermite_residuals(values.row(0), d, d, i, j, out, in, residual, [&](int, const Eigen::ArrayXd& r) {
      worst = std::max(worst, r.abs().maxCoeff());
      return worst <= stop_above;
    });
    return worst;
  };
}

SegmentMaxError cubic_point_max_error(const base::ChannelMatrix& positions) {
  return [&positions](int i, int j, double stop_above) {
    const int columns = static_cast<int>(positions.cols());
    if (columns == 0 || j - i <= 2) return 0.0;
    const double stop_squared = stop_above * stop_above;
    Eigen::ArrayXd out, in, residual;
    double worst = 0.0;
    hermite_residuals(positions.data(), columns, columns, i, j, out, in, residual, [&](int, const Eigen::ArrayXd& r) {
      for (int p = 0; p + 2 < columns; p += 3)
        worst = std::max(worst, r[p] * r[p] + r[p + 1] * r[p + 1] + r[p + 2] * r[p + 2]);
      return worst <= stop_squared;
    });
    return std::sqrt(worst);
  };
}

base::KeySet budget_keys_greedy(const SegmentMaxError& error, int frame_count, double tolerance) {
  if (frame_count <= 0) return {};
  base::KeySet keys{0};
  while (keys.back() < frame_count - 1)
    keys.push_back(farthest_within(error, keys.back(), frame_count - 1, tolerance));
  return keys;
}

double key_set_max_error(const SegmentMaxError& error, const base::KeySet& keys) {
  double worst = 0.0;
  for (size_t k = 1; k < keys.size(); ++k)
    worst = std::max(worst, error(keys[k - 1], keys[k], std::numeric_limits<double>::infinity()));
  return worst;
}

MinimaxResult minimax_keys(const SegmentMaxError& error, int frame_count, int key_count) {
  MinimaxResult result;
  if (frame_count <= 0) return result;
  if (frame_count == 1) {
    result.keys = {0};
    return result;
  }
  key_count = std::clamp(key_count, 2, frame_count);
  // Bisect on the tolerance: high always has a greedy set of <= key_count keys.
  double low = 0.0;
  double high = error(0, frame_count - 1, std::numeric_limits<double>::infinity());
  base::KeySet best{0, frame_count - 1};
  for (int iteration = 0; iteration < 60 && high - low > 1e-6 * high; ++iteration) {
    const double middle = 0.5 * (low + high);
    base::KeySet keys = budget_keys_greedy(error, frame_count, middle);
    if (static_cast<int>(keys.size()) <= key_count) {
      high = middle;
      best = std::move(keys);
    } else {
      low = middle;
    }
  }
  // Keys left over go where the error is worst: split the worst segment in the middle.
  while (static_cast<int>(best.size()) < key_count) {
    size_t worst = 0;
    double worst_error = -1.0;
    for (size_t k = 1; k < best.size(); ++k) {
      if (best[k] - best[k - 1] < 2) continue;
      const double e = error(best[k - 1], best[k], std::numeric_limits<double>::infinity());
      if (e > worst_error) {
        worst_error = e;
        worst = k;
      }
    }
    best.insert(best.begin() + static_cast<long>(worst), (best[worst - 1] + best[worst]) / 2);
  }
  result.max_error = key_set_max_error(error, best);
  result.keys = std::move(best);
  return result;
}

}  // namespace keyscope::extract
