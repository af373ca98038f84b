// A cluster's members and its statistics (isodata_detail.hpp, Cluster and ClusterStatistics):
// the sums, centre and spread that §5's split rule (1) and merge rule (2) read.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "isodata_detail.hpp"

namespace keyscope::extract::detail {
namespace {

using Vector = Eigen::Map<Eigen::VectorXd>;
using ConstVector = Eigen::Map<const Eigen::VectorXd>;

}  // namespace

void Cluster::add_members(const Cluster& other) {
  if (is_run() && other.is_run() && last == other.first) {
    last = other.last;
    return;
  }
  std::vector<int> merged;
  merged.reserve(static_cast<std::size_t>(size() + other.size()));
  for_each_frame([&](int f) { merged.push_back(f); });
  const std::size_t middle = merged.size();
  other.for_each_frame([&](int f) { merged.push_back(f); });
  std::inplace_merge(merged.begin(), merged.begin() + static_cast<std::ptrdiff_t>(middle), merged.end());
  assign(std::move(merged));
}

ClusterStatistics::ClusterStatistics(const FrameDistance& distance, int frames)
    : distance_(distance), dims_(distance.dimension()),
      pool_(3 * dims_, static_cast<std::size_t>(frames / (kImplicitFrames + 1) + 2)) {}

void ClusterStatistics::place(Cluster& cluster) {
  if (cluster.size() <= kImplicitFrames) release(cluster);
  else if (cluster.slot < 0) cluster.slot = pool_.acquire();
}

void ClusterStatistics::recompute(Cluster& cluster, double* scratch) const {
  invalidate(cluster);
  if (cluster.slot < 0 && cluster.size() == 1) return;  // no row to fill (most initial classes)
  fill_row(cluster, cluster.slot >= 0 ? pool_.row(cluster.slot) : scratch);
}

// The spread is computed only when §5 rule (1) asks for it (split_step: of the clusters it
// could split), not at every recompute and merge: in the merge steps of 01_01 (903 initial
// classes, some 800 merges) it was a tenth of ISODATA's time. The row it reads is the one the
// eager spread read (every change of a row invalidates it), so the same max_std and widest.
void ClusterStatistics::ensure_spread(Cluster& cluster, double* scratch) const {
  if (cluster.spread_valid) return;
  if (cluster.slot < 0 && cluster.size() == 1) {
    // What spread gives one frame, whatever its values: each variance x^2 / 1 - x * x is 0 (or
    // NaN, which max(0, .) makes 0), so no spread.
    cluster.max_std = 0.0;
    cluster.widest = 0;
  } else {
    spread(cluster, stats(cluster, scratch));
  }
  cluster.spread_valid = true;
}

void ClusterStatistics::release(Cluster& cluster) {
  if (cluster.slot >= 0) pool_.release(cluster.slot);
  cluster.slot = -1;
}

void ClusterStatistics::merge(Cluster& into, const Cluster& from, int size, double* scratch) {
  invalidate(into);
  if (size <= kImplicitFrames) return;
  if (into.slot < 0) {  // its row becomes a stored one
    const int slot = pool_.acquire();
    fill_row(into, pool_.row(slot));
    into.slot = slot;
  }
  const double* from_row = stats(from, scratch);
  double* row = pool_.row(into.slot);
  Vector(row, dims_) += ConstVector(from_row, dims_);
  Vector(row + dims_, dims_) += ConstVector(from_row + dims_, dims_);
  Vector(row + 2 * dims_, dims_) = Vector(row, dims_) / static_cast<double>(size);
}

void ClusterStatistics::fill_row(const Cluster& cluster, double* row) const {
  Vector s(row, dims_), s2(row + dims_, dims_), mean(row + 2 * dims_, dims_);
  s.setZero();
  s2.setZero();
  cluster.for_each_frame([&](int f) {
    const ConstVector x(distance_.row(f), dims_);
    s += x;
    s2 += x.cwiseAbs2();
  });
  mean = s / static_cast<double>(cluster.size());
}

const double* ClusterStatistics::single_frame_centre(int frame, double* centre) const {
  const double* x = distance_.row(frame);
  // fill_row's sum over one member, 0 + x, over a count of 1 (exact): never -0.
  for (int k = 0; k < dims_; ++k) centre[k] = 0.0 + x[k];
  return centre;
}

void ClusterStatistics::spread(Cluster& cluster, const double* row) const {
  const auto n = static_cast<double>(cluster.size());
  cluster.max_std = 0.0;
  cluster.widest = 0;
  // The square root only where the variance grows past the largest seen so far: sqrt is
  // correctly rounded, so monotonic, and a variance no larger than that one cannot have a
  // larger root. The same max_std and widest (first feature of the largest root) as taking
  // every root, with a few roots per cluster instead of R (this runs at every merge).
  double largest_variance = 0.0;
  for (int k = 0; k < dims_; ++k) {
    const double mean = row[2 * dims_ + k];
    const double variance = std::max(0.0, row[dims_ + k] / n - mean * mean);
    if (!(variance > largest_variance)) continue;
    largest_variance = variance;
    const double sd = std::sqrt(variance);
    if (sd > cluster.max_std) {
      cluster.max_std = sd;
      cluster.widest = k;
    }
  }
}

// The features are time-unwrapped (FrameDistance), so plain means (the centres) are right
// across +-180. (Eq. 1, rotation reading: the features are sign-continuous quaternions and the
// centre is their plain mean, which the distance reads as the normalised mean: no renormalising
// here.)
double ClusterStatistics::mean_distance(const Cluster& cluster, double* scratch) const {
  double total = 0.0;
  const double* c = centre(cluster, scratch);
  cluster.for_each_frame([&](int f) { total += distance_(distance_.row(f), c); });
  return total / static_cast<double>(cluster.size());
}

}  // namespace keyscope::extract::detail
