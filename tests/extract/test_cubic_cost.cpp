// The cubic segment cost (extract/cubic_cost.hpp): against the direct fit, as a bound, under the
// exact optimum and the error budget (against brute force and the plain programme).
#include <gtest/gtest.h>

#include <Eigen/QR>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "keyscope/extract/cubic.hpp"
#include "keyscope/extract/cubic_cost.hpp"
#include "keyscope/extract/max_error.hpp"
#include "keyscope/extract/optimal.hpp"
#include "keyscope/extract/reconstruct.hpp"
#include "random_motion.hpp"
#include "synthetic.hpp"

namespace kb = keyscope::base;
namespace ke = keyscope::extract;

namespace {

using keyscope::testing::brute_force_optimum;
using keyscope::testing::expect_valid_key_set;
using keyscope::testing::random_motion;
using keyscope::testing::relative;

// Columns that are a cubic Hermite per segment between `knots`, tangents breaking there.
kb::ChannelMatrix piecewise_hermite(int frames, int columns, const std::vector<int>& knots) {
  kb::ChannelMatrix m(frames, columns);
  for (int c = 0; c < columns; ++c)
    for (std::size_t knot = 0; knot + 1 < knots.size(); ++knot) {
      const std::size_t k = knot;
      const double kd = static_cast<double>(knot);
      const double a = 10.0 * std::sin(1.7 * kd + c), b = 10.0 * std::sin(1.7 * (kd + 1) + c);
      const double out = std::cos(0.9 * kd + 2.0 * c), in = -std::sin(1.3 * kd - c);
      for (int f = knots[k]; f <= knots[k + 1]; ++f)
        m(f, c) = ke::hermite_value(a, out, b, in, f - knots[k], knots[k + 1] - knots[k]);
    }
  return m;
}

}  // namespace

TEST(CubicCost, SegmentsMatchTheDirectFitAndTheBlocksMatchTheSegments) {
  // Long enough that prefix sums of t^3 x would have cancelled to nothing on short segments.
  const kb::ChannelMatrix m = random_motion(4600, 6, 3);
  const ke::CubicCost cost(m);
  for (const auto& [i, j] : std::vector<std::pair<int, int>>{
           {0, 3}, {10, 14}, {4500, 4507}, {4200, 4599}, {3000, 3100}, {0, 4599}, {4590, 4598}}) {
    const double direct = cost.key_set_direct({i, j});
    EXPECT_LE(std::abs(cost.segment(i, j) - direct), 1e-10 * std::max(1.0, direct)) << i << " " << j;
  }
  EXPECT_EQ(cost.segment(5, 7), 0.0);  // one interior frame: the tangents fit it
  Eigen::MatrixXd block;
  ke::SegmentCost::BlockWorkspace workspace;
  cost.segment_block(4400, 4450, 4482, block, workspace);
  for (int i = 4400; i < 4481; ++i)
    for (int j = 4450; j < 4482; ++j) {
      const double expected = j <= i + 1 ? 0.0 : cost.segment(i, j);
      if (j - i <= ke::CubicCost::kLongSegment) {
        EXPECT_EQ(block(i - 4400, j - 4450), expected) << i << " " << j;
      } else {  // segment() takes long segments from prefix sums instead
        EXPECT_LE(std::abs(block(i - 4400, j - 4450) - expected), 1e-8 * std::max(1.0, expected)) << i << " " << j;
      }
    }
}

// segment_block evaluates each end and adds its frame to the running sums in one pass, its five
// sums reduced in the order of Eigen's sum() that segment() calls: bit for bit the same values on
// every column count (each D mod 4, one column, many), over consecutive blocks of ends as the
// optimum asks for them (the running sums carried from block to block) and from a fresh
// workspace.
TEST(CubicCost, BlocksMatchTheSegmentsBitForBitOnEveryColumnCount) {
  for (int columns : {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 127}) {
    const ke::CubicCost cost(random_motion(300, columns, 40 + static_cast<unsigned>(columns)));
    ASSERT_EQ(cost.column_count(), columns);
    Eigen::MatrixXd block;
    ke::SegmentCost::BlockWorkspace workspace;
    int compared = 0;
    for (int j0 = 100; j0 < 200; j0 += 32) {
      const int j1 = std::min(200, j0 + 32);
      const int first = std::max(0, j0 - 45);
      cost.segment_block(first, j0, j1, block, workspace);
      for (int i = first; i < j1 - 1; ++i)
        for (int j = std::max(j0, i + 2); j < j1 && j - i <= ke::CubicCost::kLongSegment; ++j, ++compared)
          ASSERT_EQ(block(i - first, j - j0), cost.segment(i, j)) << columns << " columns, " << i << " " << j;
    }
    EXPECT_GT(compared, 3000);
  }
}

// The running sums kept between blocks are started afresh when a block comes back to earlier
// ends (another run of blocks on the same workspace) or to starts it has not seen, and a block's
// starts need not begin at a group of eight (the AVX-512 blocks keep them per group).
TEST(CubicCost, BlocksThatGoBackStartTheirSumsAfresh) {
  const ke::CubicCost cost(random_motion(400, 9, 71));
  Eigen::MatrixXd block;
  ke::SegmentCost::BlockWorkspace workspace;
  int compared = 0;
  const std::vector<std::array<int, 3>> blocks = {{101, 150, 182}, {137, 182, 214}, {99, 130, 162},  // back
                                                  {130, 162, 190}, {3, 20, 52},     {250, 300, 301},
                                                  {251, 300, 333}, {333, 334, 340}};
  for (const auto& [first, j0, j1] : blocks) {
    cost.segment_block(first, j0, j1, block, workspace);
    for (int i = first; i < j1 - 1; ++i)
      for (int j = std::max(j0, i + 2); j < j1 && j - i <= ke::CubicCost::kLongSegment; ++j, ++compared)
        ASSERT_EQ(block(i - first, j - j0), cost.segment(i, j)) << first << " " << j0 << " " << j1 << ": " << i << " " << j;
  }
  EXPECT_GT(compared, 1500);
}

TEST(CubicCost, BothLowerBoundsAreBelowTheCostAndNeverShrinkAsTheSegmentGrows) {
  // Far from frame 0 too, where prefix sums of u^3 x would lose the most.
  const kb::ChannelMatrix m = random_motion(4600, 5, 11);
  const ke::CubicCost cost(m);
  int positive = 0, tighter = 0;
  for (int j = 2; j < 4600; j += 37)
    for (int i = j - 2; i >= std::max(0, j - 900); i -= 13) {
      const double fit = cost.segment_lower_bound(i, j);
      const double blocks = cost.block_lower_bound(i, j);
      const double segment = cost.segment(i, j);
      EXPECT_LE(fit, segment * (1 + 1e-12)) << i << " " << j;
      EXPECT_LE(blocks, segment * (1 + 1e-12)) << i << " " << j;
      EXPECT_LE(blocks, fit * (1 + 1e-9) + 1e-9) << i << " " << j;  // the whole fits no better than its parts
      if (i >= 13) {
        EXPECT_LE(fit, cost.segment_lower_bound(i - 13, j) * (1 + 1e-12)) << i << " " << j;
        EXPECT_LE(blocks, cost.block_lower_bound(i - 13, j) * (1 + 1e-12)) << i << " " << j;
      }
      if (j + 5 < 4600) {
        EXPECT_LE(fit, cost.segment_lower_bound(i, j + 5) * (1 + 1e-12)) << i << " " << j;
        EXPECT_LE(blocks, cost.block_lower_bound(i, j + 5) * (1 + 1e-12)) << i << " " << j;
      }
      positive += blocks > 0.0 ? 1 : 0;
      tighter += fit > 0.5 * segment ? 1 : 0;
    }
  EXPECT_GT(positive, 1000);  // not bounds that are always 0
  EXPECT_GT(tighter, 1000);   // and the fit is close to the cost on long segments
}

// The bound the optimum's check of long segments prunes with (optimal.cpp, fact 4): the fit of the
// interior by cubics through the end frame, against that fit taken directly (per column, least
// squares on (u - j), (u - j)^2, (u - j)^3 by a QR solve); below the cost, above the free cubic
// fit, and growing as the start moves back. Far from frame 0 too, where the chunk moments shift
// the most.
TEST(CubicCost, EndAnchoredFitIsAMonotoneLowerBoundAboveTheFreeFit) {
  const kb::ChannelMatrix m = random_motion(4600, 4, 29);
  const ke::CubicCost cost(m);
  const double scale = cost.segment(0, 4599);
  int above_free = 0;
  for (int j : {8, 70, 300, 2100, 4599}) {
    double previous = 0.0;
    for (int i = j - 2; i >= std::max(0, j - 700); i -= (j - i < 40 ? 1 : 7)) {
      const double anchored = cost.end_anchored_lower_bound(i, j);
      double direct = 0.0;
      const int n = j - i - 1;
      if (n >= 5)
        for (int c = 0; c < cost.column_count(); ++c) {
          Eigen::MatrixXd basis(n, 3);
          Eigen::VectorXd y(n);
          for (int u = i + 1; u < j; ++u) {
            const double t = static_cast<double>(u - j) / n;
            basis.row(u - i - 1) << t, t * t, t * t * t;
            y(u - i - 1) = cost.row(u)[c] - cost.row(j)[c];
          }
          const Eigen::VectorXd a = basis.colPivHouseholderQr().solve(y);
          direct += (y - basis * a).squaredNorm();
        }
      EXPECT_NEAR(anchored, direct, 1e-9 * scale) << i << " " << j;
      EXPECT_LE(anchored, cost.segment(i, j) * (1 + 1e-12)) << i << " " << j;
      EXPECT_GE(anchored, cost.segment_lower_bound(i, j) - 1e-12 * scale) << i << " " << j;
      EXPECT_GE(anchored, previous - 1e-12 * scale) << i << " " << j;
      above_free += anchored > 1.01 * cost.segment_lower_bound(i, j) ? 1 : 0;
      previous = anchored;
    }
  }
  EXPECT_GT(above_free, 200);  // a tighter bound than the free fit, not the same one
}

TEST(CubicCost, OptimumMatchesBruteForceOnSmallClips) {
  for (unsigned seed = 0; seed < 5; ++seed) {
    const kb::ChannelMatrix m = random_motion(15, 4, 40 + seed);
    const ke::CubicCost cost(m);
    for (int k = 2; k <= 6; ++k) {
      const double brute = brute_force_optimum(cost, k);
      for (bool lagrangian : {true, false}) {
        const ke::OptimalResult fast = ke::optimal_keys(cost, k, {.lagrangian = lagrangian, .pinned = {}});
        expect_valid_key_set(fast.keys, 15, k);
        EXPECT_LE(relative(fast.cost, brute), 1e-9) << "seed " << seed << " k " << k;
      }
      EXPECT_LE(relative(ke::optimal_keys_plain(cost, k).cost, brute), 1e-9);
    }
  }
}

TEST(CubicCost, OptimumMatchesThePlainProgrammeOnLargerClips) {
  int certified = 0;
  for (unsigned seed = 0; seed < 3; ++seed) {
    const kb::ChannelMatrix m = random_motion(260, 8, 200 + seed);
    const ke::CubicCost cost(m);
    for (int k : {3, 9, 25, 50}) {
      const ke::OptimalResult plain = ke::optimal_keys_plain(cost, k);
      for (bool lagrangian : {true, false}) {
        const ke::OptimalResult fast = ke::optimal_keys(cost, k, {.lagrangian = lagrangian, .pinned = {}});
        expect_valid_key_set(fast.keys, 260, k);
        EXPECT_LE(relative(fast.cost, plain.cost), 1e-9) << "seed " << seed << " k " << k;
        if (lagrangian && fast.stats.certified_by_lagrangian) ++certified;
      }
    }
  }
  EXPECT_GT(certified, 0);
}

TEST(CubicCost, PinnedOptimumMatchesThePlainProgrammeAndHoldsThePins) {
  // Forced keys under the cubic cost: the same pruned graph (no segment jumps over a pin).
  const kb::KeySet pins{37, 150, 151};
  for (unsigned seed = 0; seed < 3; ++seed) {
    const ke::CubicCost cost(random_motion(260, 8, 300 + seed));
    for (int k : {9, 25, 50}) {
      const ke::OptimalResult plain = ke::optimal_keys_plain(cost, k, pins);
      for (bool lagrangian : {true, false}) {
        const ke::OptimalResult fast = ke::optimal_keys(cost, k, {.lagrangian = lagrangian, .pinned = pins});
        expect_valid_key_set(fast.keys, 260, k);
        for (const int pin : pins)
          EXPECT_TRUE(std::binary_search(fast.keys.begin(), fast.keys.end(), pin)) << pin << " seed " << seed;
        EXPECT_LE(relative(fast.cost, plain.cost), 1e-9) << "seed " << seed << " k " << k;
      }
      EXPECT_GE(plain.cost, ke::optimal_keys_plain(cost, k).cost * (1 - 1e-12));  // pins never help
    }
  }
}

// The knots are the one key set of that size with no residual: each piece is a Hermite, and a
// segment over a knot fits only with at most two interior frames, which would take two keys where
// the knot takes one. (Knots one frame apart, 61 and 62, would tie with 60 and 63, whose segment
// fits its two interior frames exactly: rounding chose between them.)
TEST(CubicCost, OptimumFindsTheKnotsOfAPiecewiseHermiteClip) {
  const std::vector<int> knots{0, 23, 61, 65, 110, 149};
  const kb::ChannelMatrix values = piecewise_hermite(150, 4, knots);
  const ke::CubicCost cost(values);
  const ke::OptimalResult best = ke::optimal_keys(cost, 6);
  EXPECT_EQ(best.keys, kb::KeySet(knots.begin(), knots.end()));
  // Rounding only: the residual comes from products of the running sums over the columns, whose
  // cancellation leaves a few units of 1e-13 of the segments' squares (here about 3e4 in all).
  EXPECT_LT(best.cost, 1e-12 * values.squaredNorm());
}

TEST(CubicCost, ValuesAreTheWeightedQuaternionsAndPositions) {
  kb::MotionData motion = ke::synthetic::chain_skeleton(2, 20);
  for (int f = 0; f < 20; ++f)
    for (int c = 0; c < motion.channel_count(); ++c) motion.channels(f, c) = 3.0 * f + 10 * c;
  const auto quaternions = ke::continuous_quaternions(motion);
  const kb::ChannelMatrix values = ke::cubic_cost_values(motion, {{4.0, 9.0}, {0.25, 7.0}});
  ASSERT_EQ(values.cols(), 4 + 4 + 3);
  EXPECT_LT((values.leftCols<4>() - 2.0 * quaternions[0]).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_LT((values.middleCols<4>(4) - 3.0 * quaternions[1]).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_LT((values.rightCols<3>() - 0.5 * motion.channels.leftCols<3>()).cwiseAbs().maxCoeff(), 1e-15);
}

TEST(CubicCost, TheBudgetHasTheFewestKeysOfTheExhaustiveSearch) {
  for (unsigned seed = 0; seed < 4; ++seed) {
    const kb::ChannelMatrix m = random_motion(90, 3, 500 + seed);
    const ke::CubicCost cost(m);
    const ke::SegmentMaxError error = ke::cubic_channel_max_error(cost);
    for (double tolerance : {0.3, 1.0, 3.0}) {
      // Fewest segments from frame 0 to each frame over every segment within the tolerance.
      std::vector<int> fewest(90, 1 << 20);
      fewest[0] = 0;
      for (int j = 1; j < 90; ++j)
        for (int i = 0; i < j; ++i)
          if (fewest[i] + 1 < fewest[j] && error(i, j, std::numeric_limits<double>::infinity()) <= tolerance)
            fewest[j] = fewest[i] + 1;
      const kb::KeySet keys = ke::budget_keys(error, cost, tolerance);
      EXPECT_EQ(static_cast<int>(keys.size()), fewest[89] + 1) << "seed " << seed << " tolerance " << tolerance;
      EXPECT_LE(ke::key_set_max_error(error, keys), tolerance);
    }
  }
}

TEST(CubicCost, TheCubicErrorIsTheReconstructionsOnPositionChannels) {
  // The root's position channels of the cubic reconstruction against cubic_point_max_error.
  kb::MotionData motion = ke::synthetic::chain_skeleton(1, 50);
  motion.channels.leftCols<3>() = random_motion(50, 3, 9);
  const kb::ChannelMatrix out = ke::reconstruct(motion, {0, 21, 49}, ke::Interpolation::Cubic);
  const kb::ChannelMatrix positions = motion.channels.leftCols<3>();
  const ke::SegmentMaxError error = ke::cubic_point_max_error(positions);
  double worst = 0.0;
  for (int f = 0; f < 21; ++f) worst = std::max(worst, (out.row(f).head<3>() - positions.row(f)).norm());
  EXPECT_NEAR(error(0, 21, std::numeric_limits<double>::infinity()), worst, 1e-9);
}
