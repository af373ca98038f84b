#pragma once
// The segment cost of the cubic reconstruction (cubic.hpp), for the exact optimum and the error
// budget: the squared residual, over the frames strictly between two keys and over a set of
// columns, of the cubic Hermite through the two keys whose two tangents are fitted to those
// frames by least squares, per column. This is the fitted cost the optimum minimises under
// `--interp cubic` (docs/cubic.md says what the columns are and how they are weighted).
//
// Precision: the fit needs sums of t^m x over the segment (m up to 3). Prefix sums of t^3 x over
// thousands of frames would cancel to nothing for short segments, so every sum here is taken in
// segment-local time: per start, running sums over k = 1, 2, ... of k^m (x[i+k] - x[i]), and for
// the lower bound, moments of aligned blocks about their own first frame, merged pairwise.

#include <array>
#include <vector>

#include "keyscope/extract/segment_cost.hpp"

namespace keyscope::base {
class WorkerPool;
}

namespace keyscope::extract {

// The weight of each joint's components in the cubic cost: the squared residual of each of its
// quaternion's four components is multiplied by rotation[j], that of each position channel by
// translation[j]. An empty vector means 1 for every joint.
struct CubicWeights {
  std::vector<double> rotation;
  std::vector<double> translation;
};

// The columns the cubic reconstruction fits (cubic.hpp), frames x columns: for each joint with a
// rotation curve its sign-continuous quaternion (x, y, z, w), then for each joint its position
// channels (x, y, z order, the ones it has), each scaled by the square root of its weight.
// `workers`: the quaternions' joints on its threads, the same values.
base::ChannelMatrix cubic_cost_values(const base::MotionData& motion, const CubicWeights& weights = {},
                                      base::WorkerPool* workers = nullptr);

// Weights under which the cost tracks the squared world position error of the skeleton's points
// (joints and end sites): a small rotation error of angle e at a joint moves a point at distance
// r below it by about r e, and e is about twice the quaternion's change, so each quaternion
// component of joint j weighs 4 sum_q r_q^2 over the points q strictly below it (r_q averaged
// over the frames), and each position channel the number of points it moves (the joint's and
// those below). `positions`: frames x 3P world positions; `point_parents` the parent point of each
// point (-1 for a root), `point_joint` the MotionData joint of each point (-1 for an end site).
CubicWeights subtree_weights(const base::MotionData& motion, const base::ChannelMatrix& positions,
                             const std::vector<int>& point_parents, const std::vector<int>& point_joint);

class CubicCost : public SegmentCost {
 public:
  // Every column of `values` (frames x columns, already weighted: the cost is the plain sum of
  // the columns' residuals); constant columns are dropped (every curve fits them).
  explicit CubicCost(const base::ChannelMatrix& values);

  int frame_count() const override { return frames_; }
  int column_count() const { return columns_; }

  // Up to kLongSegment frames, O((j - i) D): the running sums of one start, as segment_block
  // takes them (the same values). Longer, O((L / kChunk + 1) D): the same sums from the moments
  // of the chunks of kChunk frames the interior covers, each about its own first frame, shifted
  // to the interior's (no prefix sums over the clip, so nothing cancels with the clip's length).
  static constexpr int kLongSegment = 48;
  double segment(int i, int j) const override;
  void segment_block(int first, int j0, int j1, Eigen::MatrixXd& out, BlockWorkspace& workspace) const override;

  // The least-squares cubic polynomial residual of the interior frames (i, j), summed over the
  // columns, less a rounding margin fixed for the clip. A lower bound: the fitted Hermite is one
  // cubic on the interior. It never decreases as the segment grows: the best cubic of a larger
  // frame set is one cubic on the smaller. O(D), from sums of u^m x[u] (m <= 3) about the first
  // frame of each chunk of kChunk frames and over whole chunks, shifted to the interior's first
  // frame; the margin is far above what that shift loses.
  double segment_lower_bound(int i, int j) const override;
  // The least-squares residual of the interior frames (i, j) by cubics through x[j] (summed over
  // the columns, less a rounding margin), at least segment_lower_bound but for rounding: a lower bound, since
  // the fitted Hermite is such a cubic, that never decreases as the start moves back (more frames
  // under the same constraint). O(D), from the same chunk moments. What the optimum's check of
  // long segments prunes ranges of starts with (optimal.hpp, fact 4).
  double end_anchored_lower_bound(int i, int j) const override;
  // The sum, over the largest aligned power-of-two blocks of frames that tile the interior
  // (i, j), of each block's least-squares cubic residual (over the columns): another lower bound
  // (the best cubic of the whole is at least the sum of the best cubics of disjoint parts) that
  // never decreases as the segment grows (each block of the smaller tiling lies inside one of
  // the larger). Weak on long segments (it misses the fit across block edges); O(log N), exact
  // sums in block-local time. The budget's stopping rule reads the same blocks.
  double block_lower_bound(int i, int j) const;
  double quick_lower_bound(int i, int j) const override { return block_lower_bound(i, j); }


  // The same sum computed directly: each column's tangents by fit_hermite_tangents, the
  // residual frame by frame (O(N D)): the reference the running sums are tested against.
  double key_set_direct(const base::KeySet& keys) const;

  // For the error budget: per frame e, the length of an aligned block of frames ending at e in
  // which some column has a least-squares cubic residual above length * tolerance^2 (so no cubic,
  // and no Hermite segment, is within the tolerance of all of them); frame_count() + 1: none.
  // The shortest such block is reported.
  std::vector<int> bad_window_lengths(double tolerance) const;

  // Row t of the centred values.
  const double* row(int t) const { return centred_.data() + static_cast<long>(t) * columns_; }

 private:
  struct Level {
    int size = 0;                  // frames per block (a power of two)
    std::vector<double> sum_fit;   // per block: the residual summed over the columns
    std::vector<double> max_fit;   // per block: the largest column's residual
  };
  void build_levels();

  int frames_ = 0;
  int columns_ = 0;
  base::ChannelMatrix centred_;  // frames x columns
  std::vector<Level> levels_;    // block sizes 8, 16, 32, ...
  // Per segment length L: the 2 x 2 normal matrix of the Hermite's tangent terms, inverted, and
  // the coefficients that turn the running sums into the tangent terms' right-hand sides (what
  // long_segment evaluates per column), and the same residual in products over the columns.
  struct LengthTerms {
    double inv_uu = 0.0, inv_uv = 0.0, inv_vv = 0.0;
    double u_z2 = 0.0, u_z3 = 0.0, u_d = 0.0;  // b_u = Z1 + u_z2 Z2 + u_z3 Z3 + u_d d
    double v_z2 = 0.0, v_z3 = 0.0, v_d = 0.0;  // b_v = v_z2 Z2 + v_z3 Z3 + v_d d
    double r_z1 = 0.0, r_d = 0.0;              // |r|^2 = |z|^2 + r_z1 d.Z1 + r_d |d|^2
    // The residual as |z|^2 plus these times (Z1.Z1, Z1.Z2, Z1.Z3, Z2.Z2, Z2.Z3, Z3.Z3, Z1.d,
    // Z2.d, Z3.d, d.d), the products summed over the columns: |r|^2 less the projection on the
    // tangent terms, expanded (what segment_block evaluates).
    std::array<double, 10> gram{};
  };
  std::vector<LengthTerms> terms_;
  // whiten_[n]: the inverse Cholesky factor of the Gram matrix of (1, tau, tau^2, tau^3),
  // tau = w / n, over w = 0 .. n-1 (lower triangle, row-major), for segment_lower_bound.
  std::vector<std::array<double, 10>> whiten_;
  double bound_margin_ = 0.0;
  void build_whitening();
  static constexpr int kChunk = 256;
  base::ChannelMatrix chunk_local_[4], chunk_cumulative_[4], squares_;
  void build_chunks();
  double long_segment(int i, int j) const;
  // segment_block on AVX-512 (src/cubic_block.hpp).
  void lane_block(int first, int j0, int j1, Eigen::MatrixXd& out, BlockWorkspace& workspace) const;
  // The interior (i, j)'s moments sum (u - i - 1)^m x[u] (m = 0..3) and its squares, per column.
  struct InteriorMoments {
    Eigen::ArrayXd m[4];
    Eigen::ArrayXd squares;
  };
  // `chunk_by_chunk`: the whole chunks between, each about its own first frame, rather than from
  // the sums about frame 0 (long_segment's precision, O(D) per chunk rather than O(D)).
  void interior_moments(int i, int j, InteriorMoments& out, bool chunk_by_chunk = false) const;
  double free_fit(const InteriorMoments& moments, int n) const;  // segment_lower_bound's value
  // end_anchored_lower_bound's terms per interior length n: sum over w < n of (w / n)^r
  // (r = 0..3), and the inverse Cholesky factor of the Gram matrix of (t, t^2, t^3) with
  // t = w / n - 1 (lower triangle, row-major); its rounding margin.
  std::vector<std::array<double, 4>> power_sums_;
  std::vector<std::array<double, 6>> anchored_whiten_;
  double anchored_margin_ = 0.0;
  void build_anchored_terms();
};

}  // namespace keyscope::extract
