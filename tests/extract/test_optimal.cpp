// The exact optimum (extract/optimal.hpp) against brute force and the plain dynamic programme.
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <vector>

#include "keyscope/base/parallel.hpp"
#include "keyscope/extract/chord_cost.hpp"
#include "keyscope/extract/cubic_cost.hpp"
#include "keyscope/extract/max_error.hpp"
#include "keyscope/extract/optimal.hpp"
#include "keyscope/extract/simplify.hpp"
#include "random_motion.hpp"

namespace kb = keyscope::base;
namespace ke = keyscope::extract;

namespace {

using keyscope::testing::brute_force_optimum;
using keyscope::testing::expect_valid_key_set;
using keyscope::testing::piecewise_linear;
using keyscope::testing::random_motion;
using keyscope::testing::relative;

TEST(Optimal, MatchesBruteForceOnSmallClips) {
  for (unsigned seed = 0; seed < 6; ++seed) {
    const kb::ChannelMatrix m = random_motion(14, 4, 10 + seed);
    const ke::ChordCost cost(m);
    for (int k = 2; k <= 7; ++k) {
      const double brute = brute_force_optimum(cost, k);
      for (bool lagrangian : {true, false}) {
        const ke::OptimalResult fast = ke::optimal_keys(cost, k, {lagrangian, {}});
        expect_valid_key_set(fast.keys, 14, k);
        EXPECT_LE(relative(fast.cost, brute), 1e-9) << "seed " << seed << " k " << k;
      }
      const ke::OptimalResult plain = ke::optimal_keys_plain(cost, k);
      expect_valid_key_set(plain.keys, 14, k);
      EXPECT_LE(relative(plain.cost, brute), 1e-9);
    }
  }
}

TEST(Optimal, MatchesThePlainProgrammeOnLargerClips) {
  int certified = 0;
  for (unsigned seed = 0; seed < 4; ++seed) {
    const kb::ChannelMatrix m = random_motion(500, 10, 100 + seed);
    const ke::ChordCost cost(m);
    for (int k : {3, 8, 22, 40, 90}) {
      const ke::OptimalResult plain = ke::optimal_keys_plain(cost, k);
      for (bool lagrangian : {true, false}) {
        const ke::OptimalResult fast = ke::optimal_keys(cost, k, {lagrangian, {}});
        expect_valid_key_set(fast.keys, 500, k);
        EXPECT_LE(relative(fast.cost, plain.cost), 1e-9) << "seed " << seed << " k " << k;
        EXPECT_LE(fast.cost, fast.stats.upper_bound * (1 + 1e-12));
        if (lagrangian && fast.stats.certified_by_lagrangian) ++certified;
      }
    }
  }
  EXPECT_GT(certified, 0);  // the certificate path is exercised, not only the fallback
}

// The segment costs and the check of long segments run on the workers when there are some; the
// answer, its cost and every statistic are the same bit for bit as on the calling thread alone,
// for the chord and the cubic cost, on the certificate path and the layered one, with pins.
TEST(Optimal, TheSameAnswerOnAnyThreadCount) {
  const kb::ChannelMatrix m = random_motion(1600, 6, 77);
  const ke::ChordCost chord(m);
  const ke::CubicCost cubic(m);
  kb::WorkerPool two(2), three(3);
  int certified = 0, layered = 0;
  for (const ke::SegmentCost* cost : {static_cast<const ke::SegmentCost*>(&chord), static_cast<const ke::SegmentCost*>(&cubic)})
    for (int k : {12, 71, 205})
      for (bool lagrangian : {true, false})
        for (const kb::KeySet& pinned : {kb::KeySet{}, kb::KeySet{7, 900, 1201}}) {
          if (!lagrangian && k != 71) continue;  // the layered programme is the slow one
          ke::OptimalOptions options{lagrangian, pinned};
          const ke::OptimalResult alone = ke::optimal_keys(*cost, k, options);
          for (kb::WorkerPool* workers : {&two, &three}) {
            options.workers = workers;
            const ke::OptimalResult shared = ke::optimal_keys(*cost, k, options);
            EXPECT_EQ(shared.keys, alone.keys) << k << " " << workers->threads();
            EXPECT_EQ(shared.cost, alone.cost);
            EXPECT_EQ(shared.stats.candidate_segments, alone.stats.candidate_segments);
            EXPECT_EQ(shared.stats.layered_segments, alone.stats.layered_segments);
            EXPECT_EQ(shared.stats.verified_segments, alone.stats.verified_segments);
            EXPECT_EQ(shared.stats.repair_rounds, alone.stats.repair_rounds);
            EXPECT_EQ(shared.stats.segment_cap, alone.stats.segment_cap);
          }
          certified += alone.stats.certified_by_lagrangian ? 1 : 0;
          layered += alone.stats.layered_segments > 0 ? 1 : 0;
        }
  EXPECT_GT(certified, 0);  // both paths are exercised
  EXPECT_GT(layered, 0);
}

TEST(Optimal, FindsTheCornersOfAPiecewiseLinearClip) {
  const std::vector<int> corners{17, 40, 41, 90, 133};
  const ke::ChordCost cost(piecewise_linear(160, 5, corners, 7));
  const ke::OptimalResult best = ke::optimal_keys(cost, 7);
  EXPECT_EQ(best.keys, (kb::KeySet{0, 17, 40, 41, 90, 133, 159}));
  EXPECT_LE(best.cost, 1e-6);
  // With one key fewer no set is exact.
  EXPECT_GT(ke::optimal_keys(cost, 6).cost, 1e-3);
  EXPECT_EQ(ke::simplify_keys(cost, {7, 0.0}), best.keys);
  EXPECT_EQ(ke::budget_keys(ke::channel_max_error(cost), cost, 1e-6), best.keys);
}

TEST(Optimal, ClampsTheCountAndHandlesTinyClips) {
  const ke::ChordCost cost(random_motion(5, 3, 4));
  EXPECT_EQ(ke::optimal_keys(cost, 1).keys, (kb::KeySet{0, 4}));
  EXPECT_EQ(ke::optimal_keys(cost, 99).keys, (kb::KeySet{0, 1, 2, 3, 4}));
  const ke::ChordCost one(random_motion(1, 3, 4));
  EXPECT_EQ(ke::optimal_keys(one, 5).keys, (kb::KeySet{0}));
  const ke::ChordCost none(kb::ChannelMatrix(0, 3));
  EXPECT_TRUE(ke::optimal_keys(none, 5).keys.empty());
}

}  // namespace
