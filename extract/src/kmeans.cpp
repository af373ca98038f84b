#include "keyscope/extract/kmeans.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <utility>
#include <vector>

namespace keyscope::extract {

namespace {

using Matrix = Eigen::MatrixXd;

// Lloyd's iterations with Hamerly's bounds: each frame keeps an upper bound on its distance to
// its own centre and a lower bound on its distance to every other centre, both moved by how far
// the centres moved. A frame whose bounds are apart cannot change centre, so its distances are
// not computed; the others are measured against the centres near enough to their own. The assignment is the plain Lloyd iteration's: a
// frame is skipped only when the gap between its squared bounds exceeds kSkipMargin of the
// squared norms involved, ~1e5 times the rounding of the distance formula, so rounding cannot
// make the plain iteration choose another centre for it.
constexpr double kSkipMargin = 1e-9;

// The nearest and second-nearest centre of one row of squared distances (first index on ties,
// as Eigen's minCoeff).
struct Nearest {
  Eigen::Index index = 0;
  double first = std::numeric_limits<double>::infinity();
  double second = std::numeric_limits<double>::infinity();
};
template <typename Row>
Nearest nearest_of(const Row& row) {
  Nearest n;
  for (Eigen::Index c = 0; c < row.size(); ++c) {
    const double v = row[c];
    if (v < n.first) {
      n.second = n.first;
      n.first = v;
      n.index = c;
    } else if (v < n.second) {
      n.second = v;
    }
  }
  return n;
}

double root(double squared) { return std::sqrt(std::max(0.0, squared)); }

}  // namespace

base::KeySet kmeans_keys(const ChordCost& values, const KMeansOptions& options) {
  const int n = values.frame_count();
  if (n == 0) return {};
  if (n == 1) return {0};
  const int key_count = std::clamp(options.key_count, 2, n);
  const int k = key_count - 2;  // centres; the end frames are keys in any case
  base::KeySet keys{0, n - 1};
  if (k == 0) return keys;

  const int d = values.column_count();
  if (d == 0) {
    // No feature columns (every channel constant, or none): all frames are one point and every
    // key set costs the same, so the seeding's evenly spaced interior frames are the keys. (The
    // general path would also take rows of an n x 0 matrix: offsets on a null pointer, UB.)
    for (int c = 0; c < k; ++c)
      keys.push_back(static_cast<int>(std::lround((c + 1.0) * (n - 1.0) / (k + 1.0))));
    std::sort(keys.begin(), keys.end());
    return keys;
  }
  Matrix points(n, d);
  for (int t = 0; t < n; ++t) points.row(t) = Eigen::Map<const Eigen::RowVectorXd>(values.row(t), d);
  const Eigen::VectorXd point_norms = points.rowwise().squaredNorm();

  // Deterministic seeding: centres at evenly spaced interior frames.
  Matrix centres(k, d);
  for (int c = 0; c < k; ++c)
    centres.row(c) = points.row(static_cast<int>(std::lround((c + 1.0) * (n - 1.0) / (k + 1.0))));

  std::vector<int> assignment(n, -1);
  Matrix distances(n, k);
  auto compute_distances = [&] {
    // |x - c|^2 = |x|^2 + |c|^2 - 2 x.c, all pairs in one matrix product.
    distances.noalias() = -2.0 * points * centres.transpose();
    distances.colwise() += point_norms;
    distances.rowwise() += centres.rowwise().squaredNorm().transpose();
  };

  // Hamerly's bounds (distances, not squared): upper[t] >= |x_t - c_a(t)|, lower[t] <= |x_t - c|
  // for every other centre c. Valid from the end of an iteration that scanned every frame.
  std::vector<double> upper(n), lower(n);
  bool bounds_valid = false;
  // Row-major copies for the per-frame work (a frame's or a centre's numbers contiguous); the
  // matrix products above keep the column-major originals.
  using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  const RowMatrix point_rows = points;
  RowMatrix centre_rows(k, d), sums(k, d);
  Matrix old_centres, centre_gaps(k, k);
  std::vector<std::vector<std::pair<double, int>>> neighbours(k);  // (distance, centre)
  Eigen::VectorXd half_gap(k), moved(k);

  for (int iteration = 0; iteration < std::max(1, options.max_iterations); ++iteration) {
    bool changed = false;
    std::vector<int> sizes(k, 0);
    if (!bounds_valid) {
      compute_distances();
      for (int t = 0; t < n; ++t) {
        const Nearest nearest = nearest_of(distances.row(t));
        if (assignment[t] != static_cast<int>(nearest.index)) changed = true;
        assignment[t] = static_cast<int>(nearest.index);
        upper[t] = root(nearest.first);
        lower[t] = root(nearest.second);
        ++sizes[nearest.index];
      }
    } else {
      // Every centre's distance to every other (directly, no cancellation), and each centre's
      // others nearest first: a frame at distance u from its own centre a can only be nearer to
      // a centre c with |c_a - c| < 2u (the triangle inequality), so only those are measured.
      centre_rows = centres;
      for (int c = 0; c < k; ++c) {
        centre_gaps(c, c) = 0.0;
        for (int other = c + 1; other < k; ++other)
          centre_gaps(c, other) = centre_gaps(other, c) = root((centre_rows.row(c) - centre_rows.row(other)).squaredNorm());
      }
      for (int c = 0; c < k; ++c) {
        std::vector<std::pair<double, int>>& order = neighbours[c];
        order.clear();
        for (int other = 0; other < k; ++other)
          if (other != c) order.emplace_back(centre_gaps(other, c), other);
        std::sort(order.begin(), order.end());  // by distance, then index
        half_gap[c] = order.empty() ? std::numeric_limits<double>::infinity() : 0.5 * order.front().first;
      }
      double largest_centre_norm = 0.0;
      for (int c = 0; c < k; ++c) largest_centre_norm = std::max(largest_centre_norm, centre_rows.row(c).squaredNorm());
      const auto stays = [&](int t) {
        const double far = std::max(lower[t], 2.0 * half_gap[assignment[t]] - upper[t]);
        return far > upper[t] &&
               far * far - upper[t] * upper[t] > kSkipMargin * (point_norms[t] + largest_centre_norm) + 1e-300;
      };
      const auto squared_distance = [&](int t, int c) { return (point_rows.row(t) - centre_rows.row(c)).squaredNorm(); };
      for (int t = 0; t < n; ++t) {
        if (stays(t)) continue;
        // Tighten the upper bound to the distance itself.
        const int own = assignment[t];
        double best_distance = squared_distance(t, own);
        const double own_distance = root(best_distance);
        upper[t] = own_distance * (1.0 + 1e-12);
        if (stays(t)) continue;
        // The nearest centre among those that can be nearer than the own one; ties go to the
        // lower index, as the plain iteration's minCoeff. The ones not measured are at least
        // |c_a - c| - u away: the lower bound for them.
        int best = own;
        double second = std::numeric_limits<double>::infinity();
        double unmeasured = std::numeric_limits<double>::infinity();
        const double reach = 2.0 * own_distance * (1.0 + 1e-9) + 1e-300;
        for (const auto& [gap, other] : neighbours[own]) {
          if (gap >= reach) {
            unmeasured = gap - own_distance;
            break;
          }
          const double distance = squared_distance(t, other);
          if (distance < best_distance || (distance == best_distance && other < best)) {
            second = best_distance;
            best_distance = distance;
            best = other;
          } else if (distance < second) {
            second = distance;
          }
        }
        if (best != own) changed = true;
        assignment[t] = best;
        upper[t] = root(best_distance) * (1.0 + 1e-12);
        lower[t] = std::min(root(second), unmeasured) * (1.0 - 1e-12);
      }
      for (int t = 0; t < n; ++t) ++sizes[assignment[t]];
    }
    if (!changed && iteration > 0) break;
    const bool some_empty = std::find(sizes.begin(), sizes.end(), 0) != sizes.end();
    if (some_empty && bounds_valid) {
      // The restart below picks the frame farthest from its centre among all frames: it needs
      // every frame's distance, as a plain iteration has them.
      compute_distances();
      std::fill(sizes.begin(), sizes.end(), 0);
      for (int t = 0; t < n; ++t) {
        Eigen::Index nearest = 0;
        distances.row(t).minCoeff(&nearest);
        assignment[t] = static_cast<int>(nearest);
        ++sizes[nearest];
      }
    }
    old_centres = centres;
    // Each centre's sum in frame order, as the plain iteration adds them (the same numbers).
    sums.setZero();
    for (int t = 0; t < n; ++t) sums.row(assignment[t]) += point_rows.row(t);
    centres = sums;
    for (int c = 0; c < k; ++c) {
      if (sizes[c] > 0) {
        centres.row(c) /= static_cast<double>(sizes[c]);
      } else {
        // An empty cluster restarts at the frame farthest from its own centre.
        int farthest = 0;
        double farthest_distance = -1.0;
        for (int t = 0; t < n; ++t)
          if (distances(t, assignment[t]) > farthest_distance) {
            farthest_distance = distances(t, assignment[t]);
            farthest = t;
          }
        centres.row(c) = points.row(farthest);
      }
    }
    if (some_empty) {
      bounds_valid = false;  // rare: the next iteration scans every frame
      continue;
    }
    // Move the bounds with the centres: a frame's own centre moved at most moved[a] away, any
    // other at most the largest move of the others towards it.
    for (int c = 0; c < k; ++c) moved[c] = root((centres.row(c) - old_centres.row(c)).squaredNorm()) * (1.0 + 1e-12);
    Eigen::Index fastest = 0;
    const double largest_move = moved.maxCoeff(&fastest);
    double second_move = 0.0;
    for (int c = 0; c < k; ++c)
      if (c != fastest) second_move = std::max(second_move, moved[c]);
    for (int t = 0; t < n; ++t) {
      upper[t] += moved[assignment[t]];
      lower[t] -= assignment[t] == static_cast<int>(fastest) ? second_move : largest_move;
    }
    bounds_valid = true;
  }
  compute_distances();
  // The frame nearest each centre; when that frame is taken already (two centres share it, or
  // it is an end frame), the nearest free one, so the count asked for is the count returned.
  // Frames are ordered by (distance, index); the first free one in that order is found by
  // repeated minimum searches that skip the frames already passed over (at most c + 2 of them).
  std::set<int> chosen{0, n - 1};
  std::vector<int> passed;
  for (int c = 0; c < k; ++c) {
    passed.clear();
    const auto column = distances.col(c);
    while (true) {
      int best = -1;
      for (int t = 0; t < n; ++t) {
        if (std::find(passed.begin(), passed.end(), t) != passed.end()) continue;
        if (best < 0 || column[t] < column[best]) best = t;  // ties keep the lower index
      }
      if (best < 0) break;
      if (chosen.insert(best).second) break;
      passed.push_back(best);
    }
  }
  return base::KeySet(chosen.begin(), chosen.end());
}

}  // namespace keyscope::extract
