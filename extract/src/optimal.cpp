#include "keyscope/extract/optimal.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "keyscope/base/parallel.hpp"

namespace keyscope::extract {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

int clamp_count(int key_count, int frames, int forced = 0) {
  return frames == 0 ? 0 : std::clamp(std::max(key_count, forced), std::min(2, frames), frames);
}

// Per end frame j, the lowest start a segment ending there may have: the last forced key before
// j (a segment from further back would jump over it, and its key set would lack that key).
// Empty without pins (every start allowed). Non-decreasing in j.
std::vector<int> lowest_starts(const base::KeySet& forced, int frames) {
  if (forced.size() <= 2) return {};
  std::vector<int> lowest(static_cast<size_t>(frames), 0);
  size_t next = 0;  // forced[next] is the first forced key >= j
  for (int j = 0; j < frames; ++j) {
    while (next < forced.size() && forced[next] < j) ++next;
    lowest[static_cast<size_t>(j)] = next > 0 ? forced[next - 1] : 0;
  }
  return lowest;
}

int lowest_start(const std::vector<int>& lowest, int j) {
  return lowest.empty() ? 0 : lowest[static_cast<size_t>(j)];
}

bool is_forced(const base::KeySet& forced, int frame) {
  return std::binary_search(forced.begin(), forced.end(), frame);
}

base::KeySet evenly_spaced(int frames, int count) {
  base::KeySet keys;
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
// With pins, `lowest` (lowest_starts) raises each end's first start past the pins before it.
SegmentSet segments_within(const SegmentCost& cost, double bound, int max_length = 0,
                           const std::vector<int>& lowest = {}, base::WorkerPool* workers = nullptr) {
  const int n = cost.frame_count();
  std::vector<int> first(static_cast<size_t>(n), 0);
  for (int j = 1, reach = 0; j < n; ++j) {
    while (reach < j - 1 && cost.segment_lower_bound(reach, j) > bound) ++reach;
    first[j] = std::max(max_length > 0 ? std::max(reach, j - max_length) : reach, lowest_start(lowest, j));
  }
  SegmentSet set;
  set.offset.assign(static_cast<size_t>(n) + 1, 0);
  if (n <= 1) return set;
  // Ends in blocks, so that the costs come from a few large matrix products. The blocks are cut
  // into runs of consecutive blocks, each run costed on its own (a worker's, with a workspace of
  // its own: a cost that keeps running sums across blocks starts them afresh at a run's first
  // block, with the same values) and the runs' segments joined in order: the same set, bit for
  // bit, for any thread count.
  constexpr int kBlock = 32;
  const int blocks = (n - 1 + kBlock - 1) / kBlock;
  const int threads = workers == nullptr ? 1 : workers->threads();
  const int runs = std::min(blocks, threads == 1 ? 1 : 8 * threads);
  struct Run {
    std::vector<int> start;
    std::vector<double> cost;
    std::vector<std::int64_t> count;  // per end of the run: segments kept
  };
  std::vector<Run> kept(static_cast<size_t>(runs));
  base::for_each_block(workers, static_cast<size_t>(runs), 1, [&](size_t run_begin, size_t run_end) {
    Eigen::MatrixXd block;
    SegmentCost::BlockWorkspace workspace;
    for (size_t r = run_begin; r < run_end; ++r) {
      Run& run = kept[r];
      const int j_begin = 1 + static_cast<int>(static_cast<std::int64_t>(blocks) * static_cast<std::int64_t>(r) / runs) * kBlock;
      const int j_end = std::min(n, 1 + static_cast<int>(static_cast<std::int64_t>(blocks) * static_cast<std::int64_t>(r + 1) / runs) * kBlock);
      std::int64_t scanned = 0;  // the segments up to the reach: an upper bound on what is kept
      for (int j = j_begin; j < j_end; ++j) scanned += j - first[j];
      run.start.reserve(static_cast<size_t>(scanned));
      run.cost.reserve(static_cast<size_t>(scanned));
      for (int j0 = j_begin; j0 < j_end; j0 += kBlock) {
        const int j1 = std::min(j_end, j0 + kBlock);
        const int block_first = first[j0];  // first[] never decreases
        cost.segment_block(block_first, j0, j1, block, workspace);
        for (int j = j0; j < j1; ++j) {
          const size_t before = run.start.size();
          for (int i = first[j]; i < j; ++i) {
            const double c = i + 1 >= j ? 0.0 : block(i - block_first, j - j0);
            if (c <= bound) {
              run.start.push_back(i);
              run.cost.push_back(c);
            }
          }
          run.count.push_back(static_cast<std::int64_t>(run.start.size() - before));
        }
      }
    }
  });
  std::int64_t total = 0;
  for (const Run& run : kept) total += static_cast<std::int64_t>(run.start.size());
  if (kept.size() > 1) {
    set.start.reserve(static_cast<size_t>(total));
    set.cost.reserve(static_cast<size_t>(total));
  }
  int j = 1;
  std::int64_t offset = 0;
  for (Run& run : kept) {
    for (const std::int64_t count : run.count) {
      set.offset[static_cast<size_t>(j++)] = offset;
      offset += count;
    }
    if (kept.size() == 1) {  // one thread: the run's vectors are the set's, no copy
      set.start = std::move(run.start);
      set.cost = std::move(run.cost);
      break;
    }
    set.start.insert(set.start.end(), run.start.begin(), run.start.end());
    set.cost.insert(set.cost.end(), run.cost.begin(), run.cost.end());
    std::vector<int>().swap(run.start);
    std::vector<double>().swap(run.cost);
  }
  set.offset[static_cast<size_t>(n)] = set.size();
  return set;
}

// Best key set of any size at a price per segment: value, segment count, parents.
struct Priced {
  std::vector<double> value;
  std::vector<int> count;
  std::vector<int> parent;
};

// The best start of end j among its segments [e0, e1): the smallest value G(i) + c + price, of
// those the fewest segments, of those the first in the set's order (a scan that takes a start
// only when it is strictly better).
struct BestStart {
  double value = kInfinity;
  int count = 0;
  int parent = -1;
};

BestStart scan_starts(const SegmentSet& set, const Priced& out, double price, std::int64_t e0, std::int64_t e1) {
  BestStart best;
  for (std::int64_t e = e0; e < e1; ++e) {
    const int i = set.start[e];
    const double v = out.value[i] + set.cost[e] + price;
    const int c = out.count[i] + 1;
    if (v < best.value || (v == best.value && c < best.count)) best = {v, c, i};
  }
  return best;
}

#if defined(__SSE2__)
// scan_starts when the starts are consecutive frames (the capped graph's): four starts per step in
// two packets of two lanes, each lane keeping its own best by the same rule, then the lanes and
// the last starts merged by (value, count, start): the same start as the scan, since a lane's
// best is the first of its starts with the lane's smallest (value, count) and the merge takes the
// smallest start among equal ones. Two packets, not one: each lane's best is a chain of compares
// and selects from one start to the next, and two independent chains keep the core busy (about
// 5% of the optimum on 01_03 over one packet). The sums are the scan's, (G(i) + c) + price.
struct LaneBests {
  __m128d value = _mm_set1_pd(kInfinity);
  __m128d count = _mm_setzero_pd();
  __m128d start = _mm_set1_pd(-1.0);

  // Starts i and i + 1 (as doubles in `starts`), segment costs at `cost`.
  void take(const Priced& out, const double* cost, int i, __m128d starts, __m128d price) {
    const __m128d v = _mm_add_pd(_mm_add_pd(_mm_loadu_pd(out.value.data() + i), _mm_loadu_pd(cost)), price);
    const __m128d c = _mm_add_pd(_mm_cvtepi32_pd(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(out.count.data() + i))),
                                 _mm_set1_pd(1.0));
    const __m128d better = _mm_or_pd(_mm_cmplt_pd(v, value), _mm_and_pd(_mm_cmpeq_pd(v, value), _mm_cmplt_pd(c, count)));
    value = _mm_or_pd(_mm_and_pd(better, v), _mm_andnot_pd(better, value));
    count = _mm_or_pd(_mm_and_pd(better, c), _mm_andnot_pd(better, count));
    start = _mm_or_pd(_mm_and_pd(better, starts), _mm_andnot_pd(better, start));
  }
};

BestStart scan_consecutive_starts(const SegmentSet& set, const Priced& out, double price, std::int64_t e0,
                                  std::int64_t e1) {
  const int first = set.start[e0];
  const std::int64_t n = e1 - e0;
  const __m128d price2 = _mm_set1_pd(price);
  const __m128d four = _mm_set1_pd(4.0);
  LaneBests low, high;  // starts first + 4m + {0, 1} and first + 4m + {2, 3}
  __m128d low_starts = _mm_setr_pd(first, first + 1.0);
  __m128d high_starts = _mm_setr_pd(first + 2.0, first + 3.0);
  std::int64_t k = 0;
  for (; k + 4 <= n; k += 4) {
    const int i = first + static_cast<int>(k);
    low.take(out, set.cost.data() + e0 + k, i, low_starts, price2);
    high.take(out, set.cost.data() + e0 + k + 2, i + 2, high_starts, price2);
    low_starts = _mm_add_pd(low_starts, four);
    high_starts = _mm_add_pd(high_starts, four);
  }
  if (k + 2 <= n) {  // two more starts, on the first packet's lanes (their starts come later)
    low.take(out, set.cost.data() + e0 + k, first + static_cast<int>(k), low_starts, price2);
    k += 2;
  }
  BestStart best;
  // Lane candidates, then the odd start: take the smallest (value, count, start).
  const auto take = [&](double v, int c, int parent) {
    if (parent < 0) return;  // the lane never took a start: as the scan, nothing better than (inf, 0)
    const bool better = v < best.value || (v == best.value && c < best.count) ||
                        (v == best.value && c == best.count && parent < best.parent);
    if (better) best = {v, c, parent};
  };
  for (const LaneBests* lanes : {&low, &high}) {
    double values[2], counts[2], starts[2];
    _mm_storeu_pd(values, lanes->value);
    _mm_storeu_pd(counts, lanes->count);
    _mm_storeu_pd(starts, lanes->start);
    take(values[0], static_cast<int>(counts[0]), static_cast<int>(starts[0]));
    take(values[1], static_cast<int>(counts[1]), static_cast<int>(starts[1]));
  }
  if (k < n) take(out.value[first + static_cast<int>(k)] + set.cost[e0 + k] + price,
                  out.count[first + static_cast<int>(k)] + 1, first + static_cast<int>(k));
  return best;
}
#endif

// Forward pass. Ties go to the fewer segments, so the count is the smallest optimal one.
void priced_forward(const SegmentSet& set, int frames, double price, Priced& out) {
  out.value.assign(frames, kInfinity);
  out.count.assign(frames, 0);
  out.parent.assign(frames, -1);
  out.value[0] = 0.0;
  for (int j = 1; j < frames; ++j) {
    const std::int64_t e0 = set.offset[j], e1 = set.offset[j + 1];
#if defined(__SSE2__)
    // Sorted and unique, so consecutive exactly when the last is first + count - 1.
    const bool consecutive = e1 - e0 >= 4 && set.start[e1 - 1] - set.start[e0] == e1 - e0 - 1;
    const BestStart best = consecutive ? scan_consecutive_starts(set, out, price, e0, e1) : scan_starts(set, out, price, e0, e1);
#else
    const BestStart best = scan_starts(set, out, price, e0, e1);
#endif
    out.value[j] = best.value;
    out.count[j] = best.count;
    out.parent[j] = best.parent;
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

// Fact 3: search the price for a best priced key set with exactly `segments` segments. The
// smallest optimal count never increases with the price. Returns its keys (empty when no price
// tried gives that count) and the price with the best Lagrangian lower bound.
//
// The best priced value is a concave, piecewise linear function of the price (the lower envelope
// of one line f + price c per key set, f its cost, c its segment count). The search keeps the
// best sets on both sides of the count, with more segments at a price `low` and with fewer at
// `high`, and tries next where their two lines cross (a secant step on the envelope, which
// lands on the next envelope vertex in between): a few passes where halving the bracket takes
// 15 to 50. When the set found where they cross lies on both lines, the envelope has no vertex
// between them: no price gives the count (a duality gap), and the crossing is the best bound.
// A step that would not shrink the bracket halves it instead.
base::KeySet trace(const std::vector<int>& parent, int last);

struct PriceSearch {
  base::KeySet keys;
  base::KeySet too_many;  // at the largest price tried whose best set had more than K keys (or empty)
  double best_price = 0.0;
  double price = 0.0;  // the price that gave `keys`
  Priced priced;       // the priced pass at that price, which gave `keys` (empty without keys)
  int iterations = 0;
};

PriceSearch search_price(const SegmentSet& set, int frames, int segments, double upper,
                         double hint = -1.0) {
  PriceSearch search;
  Priced priced;
  double low = 0.0;
  double high = upper * (1.0 + 1e-9) + 1.0;  // above it, no path beats the UB set's count
  // The lines of the best sets at `low` and `high` (cost, segment count). At price 0 every frame a
  // key costs 0, the least there is: its line supports the envelope there.
  double low_cost = 0.0, high_cost = 0.0;
  int low_count = frames - 1, high_count = -1;  // -1: no set at `high` yet
  double best_dual = -kInfinity;
  // Aiming stops for good once an aimed try leaves the bracket's counts as far apart as before
  // (near a gap it would bounce between the two sides): the crossings then finish.
  bool aiming = true;
  for (int iteration = 0; iteration < 100; ++iteration) {
    const int count_gap = high_count >= 0 ? low_count - high_count : frames;
    bool aimed = false;
    // The first try is the hint (the price that worked before segments were added), if any, then
    // the bracket's top, then the crossings.
    double price = high;
    bool crossing = false;
    if (iteration == 0 && hint >= 0.0) {
      price = hint;
    } else if (high_count >= 0) {
      price = 0.5 * (low + high);
      const double cross =
          low_count > high_count ? (high_cost - low_cost) / static_cast<double>(low_count - high_count) : -1.0;
      // Far from the count, the price at which a count is best follows a power of the count
      // closely (a straight line in log-log): aim at the count on that line first.
      const double aim = aiming && low > 0.0 && low_count - high_count > 2
                             ? std::exp(std::log(low) + std::log(high / low) *
                                                           std::log(static_cast<double>(low_count) / segments) /
                                                           std::log(static_cast<double>(low_count) / high_count))
                             : -1.0;
      if (aim > low && aim < high) {
        price = aim;
        aimed = true;
      } else if (cross > low && cross < high) {
        price = cross;
        crossing = true;
      }
    }
    priced_forward(set, frames, price, priced);
    search.iterations = iteration + 1;
    if (priced.value[frames - 1] == kInfinity) return search;  // no path at all
    const int count = priced.count[frames - 1];
    const double value = priced.value[frames - 1];
    const double dual = value - price * segments;  // <= the optimum
    if (dual > best_dual) {
      best_dual = dual;
      search.best_price = price;
    }
    if (count == segments) {
      search.keys = trace(priced.parent, frames - 1);
      search.price = price;
      search.priced = std::move(priced);
      return search;
    }
    if (count > segments && (search.too_many.empty() || price > low)) search.too_many = trace(priced.parent, frames - 1);
    const double cost_here = value - price * static_cast<double>(count);
    if (count > segments) {
      if (price > low || iteration == 0) {
        low = std::max(low, price);
        low_cost = cost_here;
        low_count = count;
      }
    } else if (price <= high) {
      high = price;
      high_cost = cost_here;
      high_count = count;
    }
    if (aimed && high_count >= 0 && low_count - high_count >= count_gap) aiming = false;
    if (crossing) {
      // The set found at the crossing on the other side's line as well: both are best there.
      const double other = count > segments ? high_cost + price * high_count : low_cost + price * low_count;
      if (other <= value + 1e-12 * std::abs(value)) break;
    }
    if (high - low <= 1e-12 * high) break;
  }
  return search;
}

// A feasible set of exactly `key_count` keys from a larger one: drop, one at a time, the interior
// key whose removal adds the least cost (joining its two segments). Only an upper bound (fact 1):
// when no price gives exactly K keys, the set just above K is close to the optimum, and a close
// bound lets the Lagrangian filter below drop most segments.
// Forced keys are never dropped (the result may then keep more than `key_count`).
base::KeySet trimmed_to(const SegmentCost& cost, base::KeySet keys, int key_count, const base::KeySet& forced = {}) {
  while (static_cast<int>(keys.size()) > key_count && keys.size() > 2) {
    size_t drop = 0;
    double least = kInfinity;
    for (size_t k = 1; k + 1 < keys.size(); ++k) {
      if (is_forced(forced, keys[k])) continue;
      const double added = cost.segment(keys[k - 1], keys[k + 1]) - cost.segment(keys[k - 1], keys[k]) -
                           cost.segment(keys[k], keys[k + 1]);
      if (added < least) {
        least = added;
        drop = k;
      }
    }
    if (drop == 0) break;  // only forced keys left inside
    keys.erase(keys.begin() + static_cast<long>(drop));
  }
  return keys;
}

// A feasible set for fact 1 under pins: `keys` with the forced keys added, trimmed back to
// `key_count`. Empty when it cannot be brought to that count.
base::KeySet holding_forced(const SegmentCost& cost, const base::KeySet& keys, const base::KeySet& forced,
                            int key_count) {
  base::KeySet merged;
  std::set_union(keys.begin(), keys.end(), forced.begin(), forced.end(), std::back_inserter(merged));
  merged = trimmed_to(cost, std::move(merged), key_count, forced);
  return static_cast<int>(merged.size()) == key_count ? merged : base::KeySet{};
}

// Fact 4 (optimal.hpp): the priced values G of a programme run on segments no longer than `cap`
// are the priced values over every segment when no longer segment (i, j) relaxes them,
// G(i) + c(i, j) + price >= G(j): G then solves the Bellman equations of the whole graph, whose
// solution on a DAG is unique. The starts i <= j - cap - 1 of each end j are searched by
// halving ranges of frames, the first being all of them: for every start i in a range [a, b],
// G(i) >= min G over [a, b] (a sparse table gives it for any range in O(1)) and
// c(i, j) >= A(i, j) >= A(b, j), A the end-anchored bound (for the chord, the least-squares fit
// of the interior by lines through x[j]: at least the interior line fit of fact 2, and about
// twice it on long segments; it never decreases as the start moves back), so a range with
// min G + A(b, j) + price >= G(j) holds no relaxing start and is skipped after one O(D) fit.
// Only ranges that fail it are split, down to single starts, which are tested as before (the
// bound, then the full cost). The segments found are exactly those of a scan over every start;
// the halving only skips starts that the bound proves cannot relax. On 01_03 at 182 keys the
// anchored fit leaves about 5,000 long segments to cost out in full where the free line fit
// over aligned power-of-two ranges left 45,000, and about half the range fits.
struct Segment {
  int start;
  int end;
  double cost;
};

// With pins, only the starts i >= lowest_start(j) are segments of the graph: the others are
// skipped (a range's bound stays valid for the part of it that is left).
std::vector<Segment> long_segments_that_relax(const SegmentCost& cost, const Priced& priced,
                                              double price, int cap, std::int64_t& checked,
                                              const std::vector<int>& lowest = {},
                                              base::WorkerPool* workers = nullptr) {
  const int n = cost.frame_count();
  // Range minima of G: level k holds min G over [t, t + 2^k), so any range is two lookups.
  std::vector<std::vector<double>> range_min(1, priced.value);
  for (int width = 1; 2 * width <= n; width *= 2) {
    const std::vector<double>& below = range_min.back();
    std::vector<double> level(static_cast<size_t>(n - 2 * width + 1));
    for (size_t t = 0; t < level.size(); ++t) level[t] = std::min(below[t], below[t + static_cast<size_t>(width)]);
    range_min.push_back(std::move(level));
  }
  const auto min_over = [&](int lo, int hi) {  // min G over [lo, hi]
    int k = 0;
    while ((2 << k) <= hi - lo + 1) ++k;
    return std::min(range_min[static_cast<size_t>(k)][static_cast<size_t>(lo)],
                    range_min[static_cast<size_t>(k)][static_cast<size_t>(hi - (1 << k) + 1)]);
  };

  // A range's bounds at (hi, j), once computed: the right half of a split range has the same
  // hi, so its bounds are its parent's (the same values, not computed again). NaN: not yet.
  struct Range {
    int lo, hi;
    double quick = std::numeric_limits<double>::quiet_NaN();
    double anchored = std::numeric_limits<double>::quiet_NaN();
  };
  // Each end's search is independent of the others': ends in chunks, on the workers when there
  // are some, each chunk's segments kept apart and joined in the order of the ends.
  struct Found {
    std::vector<Segment> relaxing;
    std::int64_t checked = 0;
  };
  const int ends = std::max(0, n - (cap + 1));
  const int chunks = std::min(ends, workers == nullptr || workers->threads() == 1 ? 1 : 8 * workers->threads());
  std::vector<Found> found(static_cast<size_t>(chunks));
  base::for_each_block(workers, static_cast<size_t>(chunks), 1, [&](size_t chunk_begin, size_t chunk_end) {
    std::vector<Range> stack;
    for (size_t chunk = chunk_begin; chunk < chunk_end; ++chunk) {
      Found& out = found[chunk];
      const int j_begin = cap + 1 + static_cast<int>(static_cast<std::int64_t>(ends) * static_cast<std::int64_t>(chunk) / chunks);
      const int j_end = cap + 1 + static_cast<int>(static_cast<std::int64_t>(ends) * static_cast<std::int64_t>(chunk + 1) / chunks);
      for (int j = j_begin; j < j_end; ++j) {
        const double target = priced.value[j];
        const double tolerance = 1e-9 * std::max(1.0, std::abs(target));
        const int last_start = j - cap - 1;  // starts first_start .. last_start
        const int first_start = lowest_start(lowest, j);
        if (first_start > last_start) continue;
        stack.assign(1, Range{first_start, last_start});
        while (!stack.empty()) {
          Range range = stack.back();
          stack.pop_back();
          const auto quick = [&] {
            if (std::isnan(range.quick)) range.quick = cost.quick_lower_bound(range.hi, j);
            return range.quick;
          };
          const auto anchored = [&] {
            if (std::isnan(range.anchored)) range.anchored = cost.end_anchored_lower_bound(range.hi, j);
            return range.anchored;
          };
          if (range.lo == range.hi) {  // one start: the test of a plain scan
            const int i = range.lo;
            if (priced.value[i] + quick() + price >= target) continue;
            if (priced.value[i] + anchored() + price >= target) continue;
            ++out.checked;
            const double c = cost.segment(i, j);
            if (priced.value[i] + c + price < target - tolerance) out.relaxing.push_back({i, j, c});
            continue;
          }
          // Skip the range when a bound proves no start in it relaxes: the quick one first.
          const double lowest_value = min_over(range.lo, range.hi);
          if (lowest_value + quick() + price >= target) continue;
          if (lowest_value + anchored() + price >= target) continue;
          const int mid = (range.lo + range.hi) / 2;
          stack.push_back({range.lo, mid});
          stack.push_back({mid + 1, range.hi, range.quick, range.anchored});
        }
      }
    }
  });
  std::vector<Segment> relaxing;
  for (const Found& chunk : found) {
    relaxing.insert(relaxing.end(), chunk.relaxing.begin(), chunk.relaxing.end());
    checked += chunk.checked;
  }
  return relaxing;
}

// The set with more segments added (each end's starts kept in increasing order).
SegmentSet with_segments(const SegmentSet& set, std::vector<Segment> extra) {
  std::sort(extra.begin(), extra.end(),
            [](const Segment& a, const Segment& b) { return a.end != b.end ? a.end < b.end : a.start < b.start; });
  const int n = static_cast<int>(set.offset.size()) - 1;
  SegmentSet merged;
  merged.offset.assign(set.offset.size(), 0);
  merged.start.reserve(set.start.size() + extra.size());
  merged.cost.reserve(set.cost.size() + extra.size());
  size_t next = 0;
  for (int j = 0; j < n; ++j) {
    merged.offset[j] = merged.size();
    // Extra segments are longer than the cap, so their starts come before the set's own.
    for (; next < extra.size() && extra[next].end == j; ++next) {
      merged.start.push_back(extra[next].start);
      merged.cost.push_back(extra[next].cost);
    }
    for (std::int64_t e = set.offset[j]; e < set.offset[j + 1]; ++e) {
      merged.start.push_back(set.start[e]);
      merged.cost.push_back(set.cost[e]);
    }
  }
  merged.offset[n] = merged.size();
  return merged;
}

base::KeySet trace(const std::vector<int>& parent, int last) {
  base::KeySet keys;
  for (int j = last; j >= 0; j = parent[j]) keys.push_back(j);
  std::reverse(keys.begin(), keys.end());
  return keys;
}

// The plain layered programme over a segment set: exactly `key_count` keys.
base::KeySet layered(const SegmentSet& set, int frames, int key_count) {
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
  base::KeySet keys(key_count);
  int j = n - 1;
  for (int k = key_count; k >= 1; --k) {
    if (j < 0) return {};  // no path through the set (a pruned set can lose them all): caller decides
    keys[k - 1] = j;
    if (k > 1) j = parent[static_cast<size_t>(k - 1) * n + j];
  }
  return keys;
}

}  // namespace

base::KeySet forced_keys(const base::KeySet& pinned, int frames) {
  base::KeySet forced;
  if (frames <= 0) return forced;
  forced.push_back(0);
  for (const int p : pinned)
    if (p > 0 && p < frames) forced.push_back(p);
  forced.push_back(frames - 1);
  std::sort(forced.begin(), forced.end());
  forced.erase(std::unique(forced.begin(), forced.end()), forced.end());
  return forced;
}

OptimalResult optimal_keys_plain(const SegmentCost& cost, int key_count, const base::KeySet& pinned) {
  const int n = cost.frame_count();
  OptimalResult result;
  const base::KeySet forced = forced_keys(pinned, n);
  key_count = clamp_count(key_count, n, static_cast<int>(forced.size()));
  if (n <= 2 || key_count == n) {
    for (int f = 0; f < n && static_cast<int>(result.keys.size()) < key_count; ++f)
      result.keys.push_back(f);
    result.cost = 0.0;
    return result;
  }
  // Every segment that jumps over no forced key, no pruning.
  const std::vector<int> lowest = lowest_starts(forced, n);
  SegmentSet all;
  all.offset.assign(static_cast<size_t>(n) + 1, 0);
  for (int j = 0; j < n; ++j) {
    all.offset[j] = all.size();
    for (int i = j > 0 ? lowest_start(lowest, j) : 0; i < j; ++i) {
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

OptimalResult optimal_keys(const SegmentCost& cost, int key_count, const OptimalOptions& options) {
  const int n = cost.frame_count();
  OptimalResult result;
  const base::KeySet forced = forced_keys(options.pinned, n);
  key_count = clamp_count(key_count, n, static_cast<int>(forced.size()));
  if (n <= 2 || key_count == n) return optimal_keys_plain(cost, key_count, options.pinned);
  if (key_count == static_cast<int>(forced.size())) {  // the pins leave nothing to choose
    result.keys = forced;
    result.cost = cost.key_set(result.keys);
    return result;
  }
  const int segments = key_count - 1;
  // Pins: the graph of segments that jump over none (optimal.hpp), empty without pins.
  const std::vector<int> lowest = lowest_starts(forced, n);
  const bool pinned = !lowest.empty();

  // Fact 1: a feasible key set bounds the optimum (with pins: one that holds them): the evenly
  // spaced set. The priced programme's first set below tightens the bound at once, so a closer
  // first set does not pay for itself: curve simplification's took 7% of the chord optimum's time
  // on 01_03, and the keys found on the CMU and corpus clips are the same.
  base::KeySet best = evenly_spaced(n, key_count);
  if (pinned) best = holding_forced(cost, best, forced, key_count);
  if (best.empty()) return optimal_keys_plain(cost, key_count, options.pinned);  // never: K >= the forced count
  double upper = cost.key_set(best);
  // A closer bound from the same programme on short segments only (any key set it finds is
  // feasible for the whole problem): the full segment set below shrinks with the bound.
  // Fact 4 makes it the answer when no longer segment would improve it at the same price.
  // The price of the best Lagrangian bound on the short segments when no price gave K keys there
  // (-1: none). Any price gives a valid bound below, so the full graph reuses it rather than
  // searching again for a price that, at a gap, does not exist either.
  double gap_price = -1.0;
  if (options.lagrangian) {
    const int cap = std::max(8, 4 * (n - 1) / segments);
    SegmentSet graph = segments_within(cost, kInfinity, cap, lowest, options.workers);
    double hint = -1.0;
    gap_price = -1.0;
    for (int round = 0; round < 20; ++round) {
      const PriceSearch search = search_price(graph, n, segments, upper, hint);
      hint = search.price;
      result.stats.lagrangian_iterations += search.iterations;
      if (search.keys.empty()) {
        // A duality gap at this count: the full programme decides, with the closest bound the
        // priced sets give.
        if (!search.too_many.empty())
          if (const base::KeySet trimmed = trimmed_to(cost, search.too_many, key_count, forced);
              static_cast<int>(trimmed.size()) == key_count && cost.key_set(trimmed) < upper) {
            upper = cost.key_set(trimmed);
            best = trimmed;
          }
        gap_price = search.best_price;
        break;
      }
      if (const double c = cost.key_set(search.keys); c < upper) {
        upper = c;
        best = search.keys;
      }
      // Fact 4's check reads the priced values of the pass that found the keys.
      std::vector<Segment> relaxing =
          long_segments_that_relax(cost, search.priced, search.price, cap, result.stats.verified_segments, lowest,
                                   options.workers);
      if (relaxing.empty()) {
        result.keys = search.keys;
        result.cost = cost.key_set(result.keys);
        result.stats.upper_bound = upper;
        result.stats.candidate_segments = graph.size();
        result.stats.certified_by_lagrangian = true;
        result.stats.segment_cap = cap;
        result.stats.repair_rounds = round;
        return result;
      }
      // Column generation: add the segments that would improve the priced values and solve again.
      graph = with_segments(graph, std::move(relaxing));
    }
  }
  result.stats.upper_bound = upper;
  // A hair of slack so that rounding in the O(D) formulas never drops a segment of the optimum.
  const double slack = 1e-9 * upper + 1e-12;
  const SegmentSet candidates = segments_within(cost, upper + slack, 0, lowest, options.workers);
  result.stats.candidate_segments = candidates.size();

  SegmentSet filtered;
  const SegmentSet* kept = &candidates;
  if (options.lagrangian) {
    PriceSearch search;
    if (gap_price >= 0.0) {
      search.best_price = gap_price;
    } else {
      search = search_price(candidates, n, segments, upper);
    }
    result.stats.lagrangian_iterations += search.iterations;
    if (!search.keys.empty()) {
      result.keys = std::move(search.keys);
      result.cost = cost.key_set(result.keys);
      result.stats.certified_by_lagrangian = true;
      return result;
    }
    const double best_price = search.best_price;
    Priced priced;
    // No price gives exactly K keys: keep only segments that the Lagrangian bound at the best
    // price does not rule out, G(i) + c + price + H(j) <= UB + price (K-1).
    priced_forward(candidates, n, best_price, priced);
    const std::vector<double> backward = priced_backward(candidates, n, best_price);
    const double limit = upper + best_price * segments;
    const double limit_slack = 1e-9 * limit + 1e-12;
    SegmentSet& kept_set = filtered;
    kept_set.offset.assign(static_cast<size_t>(n) + 1, 0);
    for (int j = 0; j < n; ++j) {
      kept_set.offset[j] = kept_set.size();
      if (j == 0) continue;
      for (std::int64_t e = candidates.offset[j]; e < candidates.offset[j + 1]; ++e) {
        const int i = candidates.start[e];
        if (priced.value[i] + candidates.cost[e] + best_price + backward[j] <= limit + limit_slack) {
          kept_set.start.push_back(i);
          kept_set.cost.push_back(candidates.cost[e]);
        }
      }
    }
    kept_set.offset[n] = kept_set.size();
    kept = &filtered;
  }
  result.stats.layered_segments = kept->size();
  result.keys = layered(*kept, n, key_count);
  if (result.keys.empty()) {
    // Rounding in the pruning bound (values of large magnitude) removed every path, even the
    // optimum's: the unpruned programme is exact (fuzz_extract found a key set with frame -1 here).
    OptimalResult plain = optimal_keys_plain(cost, key_count, options.pinned);
    plain.stats = result.stats;
    return plain;
  }
  result.cost = cost.key_set(result.keys);
  if (upper < result.cost) {  // never, by fact 1; kept as a guard against rounding
    result.keys = best;
    result.cost = upper;
  }
  return result;
}

}  // namespace keyscope::extract
