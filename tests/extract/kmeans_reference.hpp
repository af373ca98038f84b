#pragma once
// The oracle of the k-means tests: plain Lloyd iterations, every distance of every frame in every
// iteration, as kmeans_keys ran before it skipped frames by Hamerly's bounds. kmeans_keys must
// give exactly its keys.

#include <algorithm>
#include <cmath>
#include <set>
#include <vector>

#include "keyscope/extract/chord_cost.hpp"
#include "keyscope/extract/kmeans.hpp"

namespace keyscope::extract::testing {

inline base::KeySet plain_lloyd_kmeans_keys(const ChordCost& values, const KMeansOptions& options) {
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
  Eigen::MatrixXd points(n, d);
  for (int t = 0; t < n; ++t) points.row(t) = Eigen::Map<const Eigen::RowVectorXd>(values.row(t), d);
  const Eigen::VectorXd point_norms = points.rowwise().squaredNorm();

  // Deterministic seeding: centres at evenly spaced interior frames.
  Eigen::MatrixXd centres(k, d);
  for (int c = 0; c < k; ++c)
    centres.row(c) = points.row(static_cast<int>(std::lround((c + 1.0) * (n - 1.0) / (k + 1.0))));

  std::vector<int> assignment(n, -1);
  Eigen::MatrixXd distances(n, k);
  auto compute_distances = [&] {
    // |x - c|^2 = |x|^2 + |c|^2 - 2 x.c, all pairs in one matrix product.
    distances.noalias() = -2.0 * points * centres.transpose();
    distances.colwise() += point_norms;
    distances.rowwise() += centres.rowwise().squaredNorm().transpose();
  };
  for (int iteration = 0; iteration < std::max(1, options.max_iterations); ++iteration) {
    compute_distances();
    bool changed = false;
    std::vector<int> sizes(k, 0);
    for (int t = 0; t < n; ++t) {
      Eigen::Index nearest = 0;
      distances.row(t).minCoeff(&nearest);
      if (assignment[t] != static_cast<int>(nearest)) changed = true;
      assignment[t] = static_cast<int>(nearest);
      ++sizes[nearest];
    }
    if (!changed && iteration > 0) break;
    centres.setZero();
    for (int t = 0; t < n; ++t) centres.row(assignment[t]) += points.row(t);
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
  }
  compute_distances();
  // The frame nearest each centre; when that frame is taken already (two centres share it, or
  // it is an end frame), the nearest free one, so the count asked for is the count returned.
  std::set<int> chosen{0, n - 1};
  std::vector<int> order(n);
  for (int c = 0; c < k; ++c) {
    for (int t = 0; t < n; ++t) order[t] = t;
    std::partial_sort(order.begin(), order.begin() + std::min(n, k + 2), order.end(),
                      [&](int a, int b) {
                        return distances(a, c) < distances(b, c) ||
                               (distances(a, c) == distances(b, c) && a < b);
                      });
    for (int r = 0; r < std::min(n, k + 2); ++r)
      if (chosen.insert(order[r]).second) break;
  }
  return base::KeySet(chosen.begin(), chosen.end());
}

}  // namespace keyscope::extract::testing
