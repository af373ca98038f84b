// The largest error of a reconstruction (extract/max_error.hpp): minimax keys and the error
// budget, the fewest keys within a tolerance.
#include <gtest/gtest.h>

#include <algorithm>

#include "keyscope/extract/chord_cost.hpp"
#include "keyscope/extract/max_error.hpp"
#include "keyscope/extract/optimal.hpp"
#include "keyscope/extract/simplify.hpp"
#include "random_motion.hpp"

namespace kb = keyscope::base;
namespace ke = keyscope::extract;

namespace {

using keyscope::testing::expect_valid_key_set;
using keyscope::testing::random_motion;

TEST(Methods, MinimaxHasTheSmallestLargestErrorAmongTheMethods) {
  const ke::ChordCost cost(random_motion(600, 6, 77));
  const ke::SegmentMaxError error = ke::channel_max_error(cost);
  const ke::MinimaxResult minimax = ke::minimax_keys(error, 600, 25);
  EXPECT_DOUBLE_EQ(minimax.max_error, ke::key_set_max_error(error, minimax.keys));
  EXPECT_LE(minimax.max_error, ke::key_set_max_error(error, ke::optimal_keys(cost, 25).keys));
  EXPECT_LE(minimax.max_error, ke::key_set_max_error(error, ke::simplify_keys(cost, {25, 0.0})));
}

TEST(ErrorBudget, MeetsTheToleranceAndLosesItWithOneKeyFewer) {
  const kb::ChannelMatrix m = random_motion(900, 8, 91);
  const ke::ChordCost cost(m);
  const ke::SegmentMaxError channels = ke::channel_max_error(cost);
  kb::ChannelMatrix positions = random_motion(900, 12, 92);  // 4 points
  const ke::ChordCost position_bounds(positions);
  const ke::SegmentMaxError points = ke::point_max_error(positions);
  struct Budget {
    const ke::SegmentMaxError& error;
    const ke::ChordCost& bounds;
    double tolerance;
  };
  for (const Budget& budget : {Budget{channels, cost, 2.0}, Budget{channels, cost, 0.5},
                               Budget{points, position_bounds, 1.0}, Budget{points, position_bounds, 3.0}}) {
    const ke::SegmentMaxError& error = budget.error;
    const double tolerance = budget.tolerance;
    const kb::KeySet keys = ke::budget_keys(error, budget.bounds, tolerance);
    EXPECT_LE(keys.size(), ke::budget_keys_greedy(error, 900, tolerance).size());
    const int count = static_cast<int>(keys.size());
    expect_valid_key_set(keys, 900, count);
    EXPECT_LE(ke::key_set_max_error(error, keys), tolerance);
    ASSERT_GT(count, 2);
    EXPECT_GT(ke::minimax_keys(error, 900, count - 1).max_error, tolerance);
  }
}

TEST(ErrorBudget, PointErrorIsEuclideanPerPoint) {
  kb::ChannelMatrix positions(3, 3);
  positions << 0, 0, 0, 3, 4, 0, 0, 0, 0;  // the middle frame is 5 away from the chord
  EXPECT_DOUBLE_EQ(ke::point_max_error(positions)(0, 2, 1e9), 5.0);
  const ke::ChordCost bounds(positions);
  EXPECT_EQ(ke::budget_keys(ke::point_max_error(positions), bounds, 4.9), (kb::KeySet{0, 1, 2}));
  EXPECT_EQ(ke::budget_keys(ke::point_max_error(positions), bounds, 5.0), (kb::KeySet{0, 2}));
}

TEST(ErrorBudget, HasTheFewestKeysOfAnySetOnSmallClips) {
  for (unsigned seed = 0; seed < 8; ++seed) {
    const kb::ChannelMatrix m = random_motion(13, 3, 300 + seed);
    const ke::ChordCost cost(m);
    const ke::SegmentMaxError error = ke::channel_max_error(cost);
    for (double tolerance : {0.3, 1.0, 3.0}) {
      // Every subset of the 11 interior frames.
      int fewest = 13;
      for (int mask = 0; mask < (1 << 11); ++mask) {
        kb::KeySet keys{0};
        for (int t = 0; t < 11; ++t)
          if (mask & (1 << t)) keys.push_back(t + 1);
        keys.push_back(12);
        if (ke::key_set_max_error(error, keys) <= tolerance)
          fewest = std::min(fewest, static_cast<int>(keys.size()));
      }
      const kb::KeySet keys = ke::budget_keys(error, cost, tolerance);
      EXPECT_EQ(static_cast<int>(keys.size()), fewest) << "seed " << seed << " tolerance " << tolerance;
      EXPECT_LE(ke::key_set_max_error(error, keys), tolerance);
    }
  }
}

}  // namespace
