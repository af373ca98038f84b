// The chord cost (extract/chord_cost.hpp): Eq. 7's squared error of a segment by prefix sums,
// against the direct sum, for chosen columns, and block by block.
#include <gtest/gtest.h>

#include <random>
#include <stdexcept>
#include <tuple>

#include "keyscope/extract/chord_cost.hpp"
#include "random_motion.hpp"

namespace kb = keyscope::base;
namespace ke = keyscope::extract;

namespace {

using keyscope::testing::random_motion;
using keyscope::testing::relative;

TEST(ChordCost, PrefixSumFormulaMatchesDirectSum) {
  const kb::ChannelMatrix m = random_motion(400, 12, 1);
  const ke::ChordCost cost(m);
  std::mt19937 rng(2);
  for (int trial = 0; trial < 200; ++trial) {
    int i = static_cast<int>(rng() % 400), j = static_cast<int>(rng() % 400);
    if (i > j) std::swap(i, j);
    const double direct = cost.key_set_direct({i, j});
    EXPECT_LE(relative(cost.segment(i, j), direct), 1e-9) << i << " " << j;
  }
}

TEST(ChordCost, ColumnsSelectAndLineFitIsAMonotoneLowerBound) {
  const kb::ChannelMatrix m = random_motion(300, 8, 3);
  const ke::ChordCost some(m, {1, 4, 6});
  kb::ChannelMatrix picked(300, 3);
  picked << m.col(1), m.col(4), m.col(6);
  const ke::ChordCost same(picked);
  EXPECT_LE(relative(some.segment(10, 90), same.segment(10, 90)), 1e-12);
  for (int i = 0; i < 250; i += 7) {
    double previous = 0.0;
    for (int j = i + 1; j < 300; j += 3) {
      const double fit = some.interior_line_fit(i, j);
      EXPECT_LE(fit, some.segment(i, j) * (1 + 1e-9) + 1e-9);
      EXPECT_GE(fit, previous * (1 - 1e-9) - 1e-9);  // never decreases as j grows
      previous = fit;
    }
  }
  EXPECT_THROW(ke::ChordCost(m, {9}), std::invalid_argument);
}

// The bound the optimum's check of long segments prunes with (optimal.cpp, fact 4): the fit of the
// interior by lines through the end frame, against that fit taken directly (per column, the
// least-squares slope through x[j]); below the chord, above the free line fit, and growing as
// the start moves back.
TEST(ChordCost, EndAnchoredFitIsAMonotoneLowerBoundAboveTheLineFit) {
  const kb::ChannelMatrix m = random_motion(260, 6, 21);
  const ke::ChordCost cost(m);
  const double scale = cost.segment(0, 259);
  for (int j : {3, 40, 130, 259}) {
    double previous = 0.0;
    for (int i = j - 2; i >= 0; --i) {
      const double anchored = cost.end_anchored_line_fit(i, j);
      double direct = 0.0;  // the same fit, column by column, on the centred rows
      for (int c = 0; c < cost.column_count(); ++c) {
        double sum_wy = 0.0, sum_ww = 0.0;
        for (int u = i + 1; u < j; ++u) {
          const double w = u - j, y = cost.row(u)[c] - cost.row(j)[c];
          sum_wy += w * y;
          sum_ww += w * w;
        }
        const double slope = sum_wy / sum_ww;
        for (int u = i + 1; u < j; ++u) {
          const double r = cost.row(u)[c] - cost.row(j)[c] - slope * (u - j);
          direct += r * r;
        }
      }
      EXPECT_NEAR(anchored, direct, 1e-10 * scale) << i << " " << j;
      EXPECT_LE(anchored, cost.segment(i, j) + 1e-10 * scale) << i << " " << j;
      EXPECT_GE(anchored, cost.interior_line_fit(i, j) - 1e-10 * scale) << i << " " << j;
      EXPECT_GE(anchored, previous - 1e-10 * scale) << i << " " << j;
      previous = anchored;
    }
  }
}

TEST(ChordCost, BlockFormulaMatchesOnePairAtATime) {
  const kb::ChannelMatrix m = random_motion(300, 7, 12);
  const ke::ChordCost cost(m);
  Eigen::MatrixXd block;
  ke::ChordCost::BlockWorkspace workspace;
  // Both formulas subtract prefix sums of the whole clip: rounding is relative to its scale.
  const double scale = cost.segment(0, 299);
  for (const auto& [first, j0, j1] : {std::tuple{0, 1, 33}, std::tuple{40, 100, 132}, std::tuple{200, 250, 300}}) {
    cost.segment_block(first, j0, j1, block, workspace);
    for (int j = j0; j < j1; ++j)
      for (int i = first; i + 1 < j; ++i)
        EXPECT_NEAR(block(i - first, j - j0), cost.segment(i, j), 1e-12 * scale) << i << " " << j;
  }
}

}  // namespace
