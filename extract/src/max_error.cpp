#include "keyscope/extract/max_error.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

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

// The breadth-first search over key frames that both budgets run (the chord's and the cubic's):
// a key reached from frame 0 in the fewest segments, and the key before it on that path.
struct KeyFrameSearch {
  explicit KeyFrameSearch(int n) : parent(static_cast<size_t>(n), -1), reached(static_cast<size_t>(n), 0), queue{0} {
    reached[0] = 1;
  }
  bool done() const { return reached.back() != 0; }
  // A segment from key i to frame j within the tolerance: j is a key one segment after i.
  void reach(int i, int j) {
    reached[static_cast<size_t>(j)] = 1;
    parent[static_cast<size_t>(j)] = i;
    queue.push_back(j);
  }
  // The path back from the last frame, in order.
  base::KeySet keys() const {
    base::KeySet path;
    for (int j = static_cast<int>(parent.size()) - 1; j >= 0; j = parent[static_cast<size_t>(j)]) path.push_back(j);
    std::reverse(path.begin(), path.end());
    return path;
  }
  std::vector<int> parent;
  std::vector<char> reached;
  std::vector<int> queue;  // keys in the order reached; the search's frontier from `head` on
};

// The breadth-first search of budget_keys with its stopping rule given: first_bad_window[e] is
// the length of a window of frames ending at e that lies in the interior of no segment within
// the tolerance (n + 1: none known). No segment jumps over a pin.
base::KeySet budget_keys_with_windows(const SegmentMaxError& error, int n, const std::vector<int>& first_bad_window,
                                      double tolerance, const base::KeySet& pinned) {
  const std::vector<int> farthest_end = farthest_ends(n, pinned);
  KeyFrameSearch search(n);
  for (size_t head = 0; head < search.queue.size() && !search.done(); ++head) {
    const int i = search.queue[head];
    for (int j = i + 1; j <= farthest_end[static_cast<size_t>(i)]; ++j) {
      // Frame j - 1 just joined the interior (frames i+1 .. j-1): if a window of the interior
      // ending there fits no line within the tolerance, no chord from i to j or beyond does.
      if (j >= i + 2 && first_bad_window[static_cast<size_t>(j - 1)] <= j - 1 - i) break;
      if (search.reached[static_cast<size_t>(j)]) continue;
      if (j == i + 1 || error(i, j, tolerance) <= tolerance) search.reach(i, j);
    }
  }
  return search.keys();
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

namespace {

// The checks of the cubic budget for one start i at a time, on the columns of a CubicCost (a
// column's residual is at most the error measure: the channel measure is the largest column,
// the point measure a Euclidean norm, at least any of its coordinates; the centring CubicCost
// does changes no residual, since a cubic Hermite reproduces constants). Every check is a
// necessary condition for a segment within the tolerance t, so the search that uses them
// measures a subset of the segments the plain search measures and finds the same keys.
//
// Rounding: a check fires only when its computed value exceeds what it bounds by 1e-9 of t
// plus 1e-9 of the size of the terms it was computed from (and 1e-12 of the largest value):
// the values differ from exact ones, and from the error measure's own, by far less (sums of a
// few terms, or of at most N, in double), so a check fires only where the measure would exceed t.
class CubicStartChecks {
 public:
  CubicStartChecks(const CubicCost& values, double tolerance)
      : values_(values), columns_(values.column_count()), tolerance_(tolerance) {
    for (Eigen::ArrayXd* sums : {&z1_, &z2_, &z3_}) sums->setZero(columns_);
    for (int t = 0; t < values.frame_count() && columns_ > 0; ++t)
      value_scale_ = std::max(value_scale_, row(t).abs().maxCoeff());
  }

  void start(int key) {
    key_ = key;
    count_ = 0;
    for (Eigen::ArrayXd* sums : {&z1_, &z2_, &z3_}) sums->setZero();
  }

  // Frame key + count + 1 joins the interior: running sums over w = 1, 2, ... of w^m z with
  // z = x[key + w] - x[key] (m = 1..3), in segment-local time as CubicCost's are.
  void add_frame() {
    ++count_;
    const double w = count_;
    const auto z = row(key_ + count_) - row(key_);
    z1_ += w * z;
    z2_ += (w * w) * z;
    z3_ += (w * w * w) * z;
  }

  // The stopping rule at frame e = key + count (every frame key + 1 .. e is in the interior):
  // true when no segment from the key to an end beyond e is within t.
  //
  // Proof. The fourth divided difference over five frames u_0 < ... < u_4, with weights
  // a_k = 1 / prod_{m != k} (u_k - u_m), vanishes on every cubic polynomial. For a segment
  // (key, j), j > e, within t, each column's fitted Hermite H is a cubic in the frame number
  // with H(key) = x[key] (it interpolates its keys) and |x - H| <= t at every interior frame. So
  // |sum a_k x[u_k]| = |sum a_k (x - H)[u_k]| <= t * sum of |a_k| over the frames that are not
  // the key. If some column breaks that for frames inside key .. e, no such segment exists; and
  // those frames stay inside every later segment, so the start stops (a longer set of frames
  // may satisfy the bound again: the rule needs no monotone fit, only that the frames found stay
  // inside). Two sets are read at each e: the key and four frames spread up to e (the curve is
  // pinned at the key, so its weight is free), and five frames spread over key + 1 .. e. This is
  // the aligned-block rule's reason (no cubic within t of a set of frames) at every length and
  // position the two sets take, with the largest deviation instead of the mean square.
  bool no_segment_beyond() const {
    const int n = count_;
    if (n < 4 || columns_ == 0) return false;  // a cubic through the key fits four more frames
    const int i = key_, e = key_ + n;
    if (difference_exceeds({i, i + n / 4, i + n / 2, i + 3 * n / 4, e}, true, false)) return true;
    if (n < 5) return false;
    const int h = (n - 1) / 4;
    return difference_exceeds({e - 4 * h, e - 3 * h, e - 2 * h, e - h, e}, false, false);
  }

  // Whether segment (key, key + count + 1) (its interior: the summed frames) is certainly not
  // within t, by two checks, each O(columns):
  //  - the fitted Hermite itself at the `probes` frames inside the segment: its tangents from the
  //    running sums (the same least-squares fit cubic.hpp's fit_hermite_tangents makes), its
  //    residual at a probe frame above t in some column is a frame the measure finds above t;
  //  - the divided difference over the two keys and three frames spread between them (the
  //    Hermite interpolates both keys, so only the three interior weights count, as above).
  // The probes are the frames (and columns) where earlier failed segments were worst: a frame the
  // curves cannot follow (a marker's jitter, a sharp turn) stays the worst of the segments over it.
  // A probe is read in its own column first (O(1)), then in every column.
  struct Probe {
    int frame = 0, column = 0;
  };
  bool segment_fails(const std::vector<Probe>& probes) {
    const int length = count_ + 1;
    if (length < 4 || columns_ == 0) return false;  // two tangents fit two interior frames
    for (const Probe& probe : probes)
      if (probe.frame > key_ && probe.frame < key_ + length && column_exceeds(probe.frame - key_, probe.column))
        return true;
    fit_segment();
    for (const Probe& probe : probes)
      if (probe.frame > key_ && probe.frame < key_ + length && residual_exceeds(probe.frame - key_)) return true;
    const int i = key_;
    return difference_exceeds({i, i + length / 4, i + length / 2, i + 3 * length / 4, i + length}, true, true);
  }

  // Whether the fitted Hermite breaks the tolerance at the probe's frame, in any column.
  bool probe_exceeds(const Probe& probe) const { return residual_exceeds(probe.frame - key_); }

  // The frame where the fitted Hermite of segment (key, key + count + 1) is worst (its largest
  // column residual), after segment_fails fitted it.
  Probe worst_frame() const {
    const int length = count_ + 1;
    Probe worst{key_ + 1, 0};
    double largest = -1.0;
    for (int w = 1; w < length; ++w) {
      Eigen::Index column = 0;
      const double r = residual(w).abs().maxCoeff(&column);
      if (r > largest) {
        largest = r;
        worst = {key_ + w, static_cast<int>(column)};
      }
    }
    return worst;
  }

 private:
  using Row = Eigen::Map<const Eigen::ArrayXd>;
  Row row(int t) const { return Row(values_.row(t), columns_); }

  bool difference_exceeds(const std::array<int, 5>& u, bool first_is_key, bool last_is_key) const {
    std::array<double, 5> a{};
    double allowance = 0.0, total = 0.0;
    for (int k = 0; k < 5; ++k) {
      double product = 1.0;
      for (int m = 0; m < 5; ++m)
        if (m != k) product *= static_cast<double>(u[k] - u[m]);
      a[k] = 1.0 / product;
      total += std::abs(a[k]);
      if (!(k == 0 && first_is_key) && !(k == 4 && last_is_key)) allowance += std::abs(a[k]);
    }
    const auto combination =
        a[0] * row(u[0]) + a[1] * row(u[1]) + a[2] * row(u[2]) + a[3] * row(u[3]) + a[4] * row(u[4]);
    return combination.abs().maxCoeff() > allowance * tolerance_ * (1 + 1e-9) + 1e-12 * total * value_scale_;
  }

  // The tangents of segment (key, key + L), L = count + 1, as offsets from the chord's slope
  // (cubic.hpp): with u = L h10(s), v = L h11(s), s = w / L and the chord's residual
  // r = z - w d (d the chord's step per frame), the 2 x 2 normal equations in the sums of u u,
  // u v, v v, and of r u = Z1 - 2 Z2 / L + Z3 / L^2 - d sum w u, r v = Z3 / L^2 - Z2 / L - d sum w v.
  void fit_segment() {
    const int length = count_ + 1;
    const SegmentTerms& t = segment_terms(length);
    const double inverse = 1.0 / length;
    step_ = (row(key_ + length) - row(key_)) * inverse;
    const auto ru = z1_ - (2 * inverse) * z2_ + (inverse * inverse) * z3_ - t.wu * step_;
    const auto rv = (inverse * inverse) * z3_ - inverse * z2_ - t.wv * step_;
    out_ = (t.vv * ru - t.uv * rv) / t.det;
    in_ = (t.uu * rv - t.uv * ru) / t.det;
  }

  // The fitted Hermite's residual at frame key + w, every column.
  const Eigen::ArrayXd& residual(int w) const {
    const int length = count_ + 1;
    const double s = static_cast<double>(w) / length;
    const double u = length * s * (1.0 - s) * (1.0 - s);
    const double v = -length * s * s * (1.0 - s);
    residual_ = row(key_ + w) - row(key_) - static_cast<double>(w) * step_ - u * out_ - v * in_;
    return residual_;
  }

  // residual_exceeds in column c alone, the tangents of that column only (the same operations).
  bool column_exceeds(int w, int c) {
    const int length = count_ + 1;
    const SegmentTerms& t = segment_terms(length);
    const double inverse = 1.0 / length;
    const double* first = values_.row(key_);
    const double step = (values_.row(key_ + length)[c] - first[c]) * inverse;
    const double ru = z1_[c] - (2 * inverse) * z2_[c] + (inverse * inverse) * z3_[c] - t.wu * step;
    const double rv = (inverse * inverse) * z3_[c] - inverse * z2_[c] - t.wv * step;
    const double out = (t.vv * ru - t.uv * rv) / t.det;
    const double in = (t.uu * rv - t.uv * ru) / t.det;
    const double s = static_cast<double>(w) / length;
    const double u = length * s * (1.0 - s) * (1.0 - s);
    const double v = -length * s * s * (1.0 - s);
    const double z = values_.row(key_ + w)[c] - first[c];
    const double r = z - static_cast<double>(w) * step - u * out - v * in;
    const double size = std::abs(z) + w * std::abs(step) + std::abs(u) * std::abs(out) + std::abs(v) * std::abs(in);
    return std::abs(r) - 1e-9 * size > tolerance_ * (1 + 1e-9) + 1e-12 * value_scale_;
  }

  bool residual_exceeds(int w) const {
    const int length = count_ + 1;
    const double s = static_cast<double>(w) / length;
    const double u = length * s * (1.0 - s) * (1.0 - s);
    const double v = -length * s * s * (1.0 - s);
    const auto size = (row(key_ + w) - row(key_)).abs() + static_cast<double>(w) * step_.abs() +
                      std::abs(u) * out_.abs() + std::abs(v) * in_.abs();
    return (residual(w).abs() - 1e-9 * size).maxCoeff() > tolerance_ * (1 + 1e-9) + 1e-12 * value_scale_;
  }

  // For a segment of length L (w = 1 .. L - 1): the sums of u u, u v, v v, w u, w v.
  struct SegmentTerms {
    bool ready = false;
    double uu = 0, uv = 0, vv = 0, det = 0, wu = 0, wv = 0;
  };

  const SegmentTerms& segment_terms(int length) {
    if (static_cast<int>(segment_.size()) <= length) segment_.resize(static_cast<std::size_t>(2 * length));
    SegmentTerms& t = segment_[static_cast<std::size_t>(length)];
    if (!t.ready) {
      for (int w = 1; w < length; ++w) {
        const double s = static_cast<double>(w) / length;
        const double u = length * s * (1.0 - s) * (1.0 - s);
        const double v = -length * s * s * (1.0 - s);
        t.uu += u * u;
        t.uv += u * v;
        t.vv += v * v;
        t.wu += w * u;
        t.wv += w * v;
      }
      t.det = t.uu * t.vv - t.uv * t.uv;
      t.ready = true;
    }
    return t;
  }

  const CubicCost& values_;
  const int columns_;
  const double tolerance_;
  double value_scale_ = 0.0;
  int key_ = 0, count_ = 0;
  Eigen::ArrayXd z1_, z2_, z3_, step_, out_, in_;
  mutable Eigen::ArrayXd residual_;
  std::vector<SegmentTerms> segment_;
};

}  // namespace

base::KeySet budget_keys(const SegmentMaxError& error, const CubicCost& bounds, double tolerance,
                         const base::KeySet& pinned) {
  const int n = bounds.frame_count();
  if (n <= 0) return {};
  if (n == 1) return {0};
  // Two stopping rules: the aligned-block one (an aligned block of frames in which some column
  // fits no cubic within the tolerance lies in the interior of no Hermite segment within it,
  // CubicCost::bad_window_lengths), and CubicStartChecks's differences; and one check that
  // leaves a segment unmeasured. The search is budget_keys_with_windows's, in the same order.
  const std::vector<int> first_bad_window = bounds.bad_window_lengths(tolerance);
  const std::vector<int> farthest_end = farthest_ends(n, pinned);
  CubicStartChecks checks(bounds, tolerance);
  constexpr int kStopEvery = 4;
  constexpr std::size_t kProbes = 4;  // the worst frames of the last segments that failed
  std::vector<CubicStartChecks::Probe> probes;
  KeyFrameSearch search(n);
  for (size_t head = 0; head < search.queue.size() && !search.done(); ++head) {
    const int i = search.queue[head];
    checks.start(i);
    for (int j = i + 1; j <= farthest_end[static_cast<size_t>(i)]; ++j) {
      if (j >= i + 2) {
        if (first_bad_window[static_cast<size_t>(j - 1)] <= j - 1 - i) break;
        checks.add_frame();  // frame j - 1 joins the interior
        // Read every kStopEvery frames: it costs as much as the rest of a frame's work, and a
        // start then runs at most kStopEvery - 1 frames past its first stop.
        if ((j - i) % kStopEvery == 0 && checks.no_segment_beyond()) break;
      }
      if (search.reached[static_cast<size_t>(j)]) continue;
      if (j > i + 1 && checks.segment_fails(probes)) continue;
      // Past the probes: the fitted Hermite's worst frame (a probe for the segments after), and
      // if it breaks the tolerance there beyond rounding, that is the measure's answer too.
      if (j >= i + 4) {
        const CubicStartChecks::Probe worst = checks.worst_frame();
        if (checks.probe_exceeds(worst)) {
          probes.erase(std::remove_if(probes.begin(), probes.end(),
                                      [&](const CubicStartChecks::Probe& p) { return p.frame == worst.frame; }),
                       probes.end());
          probes.insert(probes.begin(), worst);
          if (probes.size() > kProbes) probes.pop_back();
          continue;
        }
      }
      if (j == i + 1 || error(i, j, tolerance) <= tolerance) search.reach(i, j);
    }
  }
  return search.keys();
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
