#include "keyscope/extract/optimal.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "keyscope/extract/simplify.hpp"

namespace keyscope::extract {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

int clamp_count(int key_count, int frames) {
  return frames == 0 ? 0 : std::clamp(key_count, std::min(2, frames), frames);
}

KeySet evenly_spaced(int frames, int count) {
  KeySet keys;
  for (int m = 0; m < count; ++m)
    keys.push_back(static_cast<int>(std::lround(m * (frames - 1.0) / (count - 1.0))));
  return keys;
}

// Segments (i, j) grouped by end frame j: starts reach[j] .. j-1 in order, compressed.
struct SegmentSet {
  std::vector<std::int64_t> offset;  // frames + 1
  std::vector<int> start;
  std::vector<double> cost;
  std::int64_t size() const { return static_cast<std::int64_t>(start.size()); }
};

// Facts 1 and 2 of optimal.hpp: every segment of cost <= bound, and no other whose interior
// line fit is above it. reach(j) never decreases with j (a longer interior fits no better), so
// two pointers find every reach in O(N) line fits.
SegmentSet segments_within(const ChordCost& cost, double bound) {
  const int n = cost.frame_count();
  SegmentSet set;
  set.offset.assign(static_cast<size_t>(n) + 1, 0);
  int reach = 0;
  for (int j = 0; j < n; ++j) {
    set.offset[j] = set.size();
    if (j == 0) continue;
    while (reach < j - 1 && cost.interior_line_fit(reach, j) > bound) ++reach;
    for (int i = reach; i < j; ++i) {
      const double c = cost.segment(i, j);
      if (c <= bound) {
        set.start.push_back(i);
        set.cost.push_back(c);
      }
    }
  }
  set.offset[n] = set.size();
  return set;
}

// Best key set of any size at a price per segment: value, segment count, parents.
struct Priced {
  std::vector<double> value;
  std::vector<int> count;
  std::vector<int> parent;
};

// Forward pass. Ties go to the fewer segments, so the count is the smallest optimal one.
void priced_forward(const SegmentSet& set, int frames, double price, Priced& out) {
  out.value.assign(frames, kInfinity);
  out.count.assign(frames, 0);
  out.parent.assign(frames, -1);
  out.value[0] = 0.0;
  for (int j = 1; j < frames; ++j) {
    double best = kInfinity;
    int best_count = 0;
    int best_parent = -1;
    for (std::int64_t e = set.offset[j]; e < set.offset[j + 1]; ++e) {
      const int i = set.start[e];
      const double v = out.value[i] + set.cost[e] + price;
      const int c = out.count[i] + 1;
      if (v < best || (v == best && c < best_count)) {
        best = v;
        best_count = c;
        best_parent = i;
      }
    }
    out.value[j] = best;
    out.count[j] = best_count;
    out.parent[j] = best_parent;
  }
}

// Backward pass: the best priced cost from frame i to the last frame.
std::vector<double> priced_backward(const SegmentSet& set, int frames, double price) {
  std::vector<double> value(frames, kInfinity);
  value[frames - 1] = 0.0;
  for (int j = frames - 1; j >= 1; --j) {
    if (value[j] == kInfinity) continue;
    for (std::int64_t e = set.offset[j]; e < set.offset[j + 1]; ++e) {
      const int i = set.start[e];
      value[i] = std::min(value[i], set.cost[e] + price + value[j]);
    }
  }
  return value;
}

KeySet trace(const std::vector<int>& parent, int last) {
  KeySet keys;
  for (int j = last; j >= 0; j = parent[j]) keys.push_back(j);
  std::reverse(keys.begin(), keys.end());
  return keys;
}

// The plain layered programme over a segment set: exactly `key_count` keys.
KeySet layered(const SegmentSet& set, int frames, int key_count) {
  const int n = frames;
  std::vector<double> previous(n, kInfinity);
  std::vector<double> current(n, kInfinity);
  std::vector<int> parent(static_cast<size_t>(key_count) * n, -1);
  previous[0] = 0.0;  // one key, at frame 0
  for (int k = 2; k <= key_count; ++k) {
    std::fill(current.begin(), current.end(), kInfinity);
    // The k-th key is at j >= k-1 and leaves room for the key_count - k keys after it.
    const int last_end = n - 1 - (key_count - k);
    int* layer_parent = parent.data() + static_cast<size_t>(k - 1) * n;
    for (int j = k - 1; j <= last_end; ++j) {
      double best = kInfinity;
      int best_parent = -1;
      for (std::int64_t e = set.offset[j]; e < set.offset[j + 1]; ++e) {
        const double v = previous[set.start[e]] + set.cost[e];
        if (v < best) {
          best = v;
          best_parent = set.start[e];
        }
      }
      current[j] = best;
      layer_parent[j] = best_parent;
    }
    std::swap(previous, current);
  }
  KeySet keys(key_count);
  int j = n - 1;
  for (int k = key_count; k >= 1; --k) {
    keys[k - 1] = j;
    if (k > 1) j = parent[static_cast<size_t>(k - 1) * n + j];
  }
  return keys;
}

}  // namespace

OptimalResult optimal_keys_plain(const ChordCost& cost, int key_count) {
  const int n = cost.frame_count();
  OptimalResult result;
  key_count = clamp_count(key_count, n);
  if (n <= 2 || key_count == n) {
    for (int f = 0; f < n && static_cast<int>(result.keys.size()) < key_count; ++f)
      result.keys.push_back(f);
    result.cost = 0.0;
    return result;
  }
  // Every segment, no pruning.
  SegmentSet all;
  all.offset.assign(static_cast<size_t>(n) + 1, 0);
  for (int j = 0; j < n; ++j) {
    all.offset[j] = all.size();
    for (int i = 0; i < j; ++i) {
      all.start.push_back(i);
      all.cost.push_back(cost.segment(i, j));
    }
  }
  all.offset[n] = all.size();
  result.keys = layered(all, n, key_count);
  result.cost = cost.key_set(result.keys);
  result.stats.candidate_segments = all.size();
  result.stats.layered_segments = all.size();
  return result;
}

OptimalResult optimal_keys(const ChordCost& cost, int key_count, const OptimalOptions& options) {
  const int n = cost.frame_count();
  OptimalResult result;
  key_count = clamp_count(key_count, n);
  if (n <= 2 || key_count == n) return optimal_keys_plain(cost, key_count);
  const int segments = key_count - 1;

  // Fact 1: a feasible key set bounds the optimum.
  KeySet best = simplify_keys(cost, SimplifyOptions{key_count, 0.0});
  double upper = cost.key_set(best);
  const KeySet uniform = evenly_spaced(n, key_count);
  if (const double u = cost.key_set(uniform); u < upper) {
    upper = u;
    best = uniform;
  }
  result.stats.upper_bound = upper;
  // A hair of slack so that rounding in the O(D) formulas never drops a segment of the optimum.
  const double slack = 1e-9 * upper + 1e-12;
  const SegmentSet candidates = segments_within(cost, upper + slack);
  result.stats.candidate_segments = candidates.size();

  SegmentSet kept = candidates;
  if (options.lagrangian) {
    // Fact 3. The smallest optimal count never increases with the price; bisect for K-1.
    Priced priced;
    double low = 0.0;
    double high = upper * (1.0 + 1e-9) + 1.0;  // above it, no path beats the UB set's count
    double best_price = 0.0;
    double best_dual = -kInfinity;
    for (int iteration = 0; iteration < 100; ++iteration) {
      const double price = iteration == 0 ? high : 0.5 * (low + high);
      priced_forward(candidates, n, price, priced);
      result.stats.lagrangian_iterations = iteration + 1;
      const int count = priced.count[n - 1];
      const double dual = priced.value[n - 1] - price * segments;  // a lower bound of the optimum
      if (dual > best_dual) {
        best_dual = dual;
        best_price = price;
      }
      if (count == segments) {
        result.keys = trace(priced.parent, n - 1);
        result.cost = cost.key_set(result.keys);
        result.stats.certified_by_lagrangian = true;
        return result;
      }
      if (iteration > 0) (count > segments ? low : high) = price;
      if (high - low <= 1e-12 * high) break;
    }
    // No price gives exactly K keys: keep only segments that the Lagrangian bound at the best
    // price does not rule out, G(i) + c + price + H(j) <= UB + price (K-1).
    priced_forward(candidates, n, best_price, priced);
    const std::vector<double> backward = priced_backward(candidates, n, best_price);
    const double limit = upper + best_price * segments;
    const double limit_slack = 1e-9 * limit + 1e-12;
    kept = SegmentSet{};
    kept.offset.assign(static_cast<size_t>(n) + 1, 0);
    for (int j = 0; j < n; ++j) {
      kept.offset[j] = kept.size();
      if (j == 0) continue;
      for (std::int64_t e = candidates.offset[j]; e < candidates.offset[j + 1]; ++e) {
        const int i = candidates.start[e];
        if (priced.value[i] + candidates.cost[e] + best_price + backward[j] <= limit + limit_slack) {
          kept.start.push_back(i);
          kept.cost.push_back(candidates.cost[e]);
        }
      }
    }
    kept.offset[n] = kept.size();
  }
  result.stats.layered_segments = kept.size();
  result.keys = layered(kept, n, key_count);
  result.cost = cost.key_set(result.keys);
  if (upper < result.cost) {  // never, by fact 1; kept as a guard against rounding
    result.keys = best;
    result.cost = upper;
  }
  return result;
}

}  // namespace keyscope::extract
