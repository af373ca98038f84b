#pragma once
// The cost of one reconstruction segment in O(D): the squared error of linear interpolation (the
// chord) between two key frames, summed over the frames strictly between them and over a chosen
// set of columns. This is the numerator of the paper's Eq. 7 (docs/paper-readings.md §8) split by
// segment, so the Eq. 7 sum of a key set is the sum of its segments' costs. Every method of the
// "beyond the paper" family (optimal, minimax, simplify, error budget) is built on it.

#include <vector>

#include "keyscope/base/motion_data.hpp"
#include "keyscope/extract/segment_cost.hpp"

namespace keyscope::extract {

class ChordCost : public SegmentCost {
 public:
  // `values` is frames x columns-in-use: pass MotionData::channels with rotation_columns() for
  // the Eq. 7 objective, or a positions matrix (frames x 3P) with every column for world joint
  // positions. Constant columns are dropped (they add 0 everywhere). Each column is centred on its mean first: the chord residual does not change under
  // a per-column shift, and the prefix sums lose less to cancellation.
  ChordCost(const base::ChannelMatrix& values, const std::vector<int>& columns);
  // Every column of `values`.
  explicit ChordCost(const base::ChannelMatrix& values);

  int frame_count() const override { return frames_; }
  int column_count() const { return columns_; }

  // Sum over frames t in (i, j) and columns c of (x[t][c] - chord_ij(t)[c])^2, where chord_ij is
  // the straight line from x[i] to x[j]. 0 when j <= i + 1. O(D) from prefix sums of x, t*x and
  // |x|^2; clamped at 0 against rounding.
  double segment(int i, int j) const override;

  // segment(i, j) for every start i in [first, j1 - 1) and end j in [j0, j1): out(i - first,
  // j - j0), 0 where j <= i + 1. The same values in matrix products, several times faster than
  // one call per pair.
  // `workspace` keeps the buffers between calls (no allocation per block).
  void segment_block(int first, int j0, int j1, Eigen::MatrixXd& out, BlockWorkspace& workspace) const override;

  // A lower bound of segment(i, j) that never decreases as the segment grows (i down or j up):
  // the least-squares line fit of the interior frames (i, j), per column. The chord is one line
  // through those frames, so its residual is at least the best line's; and the best line for a
  // larger frame set, restricted to a subset, is one line for that subset. O(D).
  double interior_line_fit(int i, int j) const;
  // The optimum's pruning bound (segment_cost.hpp): the interior line fit.
  double segment_lower_bound(int i, int j) const override { return interior_line_fit(i, j); }

  // A lower bound of segment(i, j) that never decreases as the start moves back (i down, j
  // fixed): the least-squares fit of the interior frames (i, j) by a line through x[j], per
  // column. The chord is one such line; the best one for more frames, restricted to fewer, is
  // another. At least the interior line fit (a line constrained to pass through x[j]), and on
  // long segments about twice it. O(D).
  double end_anchored_line_fit(int i, int j) const;
  double end_anchored_lower_bound(int i, int j) const override { return end_anchored_line_fit(i, j); }

  // The largest, over columns, of one column's least-squares line fit residual over frames
  // [first, last]. If some line is within tau of every frame of a column (as a chord within a
  // max-error tolerance is), this is <= (last - first + 1) tau^2 for every such window. O(D).
  double largest_column_line_fit(int first, int last) const;
  // An upper bound on the rounding error of the prefix-sum formulas (they subtract sums over the
  // whole clip): 1e-10 of the clip's total squared deviation, far above N * epsilon of it.
  double rounding() const { return 1e-10 * (sum_xx_.empty() ? 0.0 : sum_xx_.back()) + 1e-300; }

  // The squared error of the whole clip reconstructed linearly from `keys` (which must hold the
  // first and last frame): the sum of its segments.
  double key_set(const base::KeySet& keys) const override;

  // The same sum computed directly, frame by frame (O(N D)): the reference the prefix-sum
  // formula is tested against.
  double key_set_direct(const base::KeySet& keys) const;

  // Row t of the centred values (for per-frame error measures).
  const double* row(int t) const { return centred_.data() + static_cast<long>(t) * columns_; }

 private:
  void build();

  int frames_ = 0;
  int columns_ = 0;
  base::ChannelMatrix centred_;        // frames x columns
  base::ChannelMatrix sum_x_;          // (frames+1) x columns: sum over u < t of x[u]
  base::ChannelMatrix sum_tx_;         // (frames+1) x columns: sum over u < t of u * x[u]
  std::vector<double> sum_xx_;         // frames+1: sum over u < t of |x[u]|^2
  base::ChannelMatrix sum_xx_column_;  // (frames+1) x columns: sum over u < t of x[u]^2 per column
  Eigen::VectorXd own_sx_;      // x[t] . sum_x_[t+1]
  Eigen::VectorXd own_stx_;     // x[t] . sum_tx_[t+1]
  Eigen::VectorXd own_xx_;      // |x[t]|^2
};

}  // namespace keyscope::extract
