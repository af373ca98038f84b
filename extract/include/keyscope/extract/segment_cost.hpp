#pragma once
// The cost of one reconstruction segment, as the exact optimum (optimal.hpp) reads it: the
// squared error of the frames strictly between two keys when they are reconstructed from those
// two keys alone. Each segment's cost depends on its two keys only, so the total of a key set is
// the sum of its segments' and one dynamic programme finds the optimum for any such cost.
// Two costs: the chord (linear interpolation, Eq. 7's numerator: chord_cost.hpp) and the fitted
// cubic Hermite (cubic_cost.hpp).

#include <Eigen/Core>

#include <vector>

#include "keyscope/base/motion_data.hpp"

namespace keyscope::extract {

class SegmentCost {
 public:
  virtual ~SegmentCost() = default;

  virtual int frame_count() const = 0;

  // The squared error over the frames t in (i, j); 0 when j <= i + 1.
  virtual double segment(int i, int j) const = 0;

  // segment(i, j) for every start i in [first, j1 - 1) and end j in [j0, j1): out(i - first,
  // j - j0), 0 where j <= i + 1. `workspace` keeps the buffers between calls.
  struct BlockWorkspace {
    base::ChannelMatrix ends, prefixes;
    Eigen::MatrixXd start_end, prefix_end;
    // A cost that sums per start (the cubic) keeps each start's sums here between blocks of
    // increasing ends: running.row(slot) for start running_start[slot], over running_count[slot]
    // interior frames; on AVX-512 in `lanes`, eight starts per group, with running_start and
    // running_count per lane (src/cubic_block.hpp).
    base::ChannelMatrix running;
    std::vector<int> running_start, running_count;
    std::vector<double> lanes;
    std::vector<double> chord_weight;  // the chord's weight of |x_j - x_i|^2 by segment length
    std::vector<double> packed;        // the chord's products' packed rows (src/row_products.hpp)
  };
  virtual void segment_block(int first, int j0, int j1, Eigen::MatrixXd& out, BlockWorkspace& workspace) const = 0;

  // A lower bound of segment(i, j) that never decreases as the segment grows (i down or j up):
  // the pruning facts of optimal.hpp rest on it.
  virtual double segment_lower_bound(int i, int j) const = 0;
  // A lower bound of segment(i, j) that never decreases as the start moves back (i down, j
  // fixed), at least segment_lower_bound(i, j): what the optimum's check of long segments (fact 4
  // of optimal.hpp) prunes ranges of starts with. By default segment_lower_bound itself.
  virtual double end_anchored_lower_bound(int i, int j) const { return segment_lower_bound(i, j); }
  // A cheaper lower bound with the same property (never decreases as the start moves back), in
  // O(log N) rather than O(D): the check tries it before end_anchored_lower_bound. By default 0.
  virtual double quick_lower_bound(int /*i*/, int /*j*/) const { return 0.0; }

  // The error of the whole clip reconstructed from `keys` (first and last frame included): the
  // sum of its segments.
  virtual double key_set(const base::KeySet& keys) const {
    double total = 0.0;
    for (std::size_t k = 1; k < keys.size(); ++k) total += segment(keys[k - 1], keys[k]);
    return total;
  }
};

}  // namespace keyscope::extract
