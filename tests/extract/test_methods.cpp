// The methods beyond the paper: the chord cost, the exact optimum (against brute force and the
// plain dynamic programme), curve simplification, minimax, the error budget and k-means.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <tuple>

#include "keyscope/extract/chord_cost.hpp"
#include "keyscope/extract/kmeans.hpp"
#include "keyscope/extract/max_error.hpp"
#include "keyscope/extract/optimal.hpp"
#include "keyscope/extract/simplify.hpp"

namespace kb = keyscope::base;
namespace ke = keyscope::extract;

namespace {

// A smooth random motion: each column a sum of a few sines plus a slow random walk, in a range
// like joint angles in degrees. Seeded, so every run sees the same clip.
kb::ChannelMatrix random_motion(int frames, int columns, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  kb::ChannelMatrix m(frames, columns);
  for (int c = 0; c < columns; ++c) {
    const double a1 = 40 * unit(rng), f1 = 0.01 + 0.05 * unit(rng), p1 = 6.28 * unit(rng);
    const double a2 = 10 * unit(rng), f2 = 0.05 + 0.2 * unit(rng), p2 = 6.28 * unit(rng);
    double walk = 0.0;
    for (int t = 0; t < frames; ++t) {
      walk += unit(rng) - 0.5;
      m(t, c) = a1 * std::sin(f1 * t + p1) + a2 * std::sin(f2 * t + p2) + walk;
    }
  }
  return m;
}

// Piecewise linear columns with corners at `corners` (and the ends): a clip with a known answer.
kb::ChannelMatrix piecewise_linear(int frames, int columns, const std::vector<int>& corners,
                                   unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> value(-90.0, 90.0);
  std::vector<int> knots{0};
  knots.insert(knots.end(), corners.begin(), corners.end());
  knots.push_back(frames - 1);
  kb::ChannelMatrix m(frames, columns);
  for (int c = 0; c < columns; ++c) {
    std::vector<double> at;
    for (size_t k = 0; k < knots.size(); ++k) at.push_back(value(rng));
    for (size_t k = 1; k < knots.size(); ++k)
      for (int t = knots[k - 1]; t <= knots[k]; ++t) {
        const double s = static_cast<double>(t - knots[k - 1]) / (knots[k] - knots[k - 1]);
        m(t, c) = (1 - s) * at[k - 1] + s * at[k];
      }
  }
  return m;
}

void expect_valid_key_set(const kb::KeySet& keys, int frames, int count) {
  ASSERT_EQ(static_cast<int>(keys.size()), count);
  EXPECT_EQ(keys.front(), 0);
  EXPECT_EQ(keys.back(), frames - 1);
  for (size_t k = 1; k < keys.size(); ++k) EXPECT_LT(keys[k - 1], keys[k]);
}

// The best key set by trying every one: C(N-2, K-2) sets.
double brute_force_optimum(const ke::ChordCost& cost, int key_count) {
  const int n = cost.frame_count();
  std::vector<int> choose(n - 2, 0);
  std::fill(choose.begin(), choose.begin() + (key_count - 2), 1);
  double best = std::numeric_limits<double>::infinity();
  do {
    kb::KeySet keys{0};
    for (int t = 0; t < n - 2; ++t)
      if (choose[t]) keys.push_back(t + 1);
    keys.push_back(n - 1);
    best = std::min(best, cost.key_set_direct(keys));
  } while (std::prev_permutation(choose.begin(), choose.end()));
  return best;
}

double relative(double a, double b) { return std::abs(a - b) / std::max(1.0, std::abs(b)); }

}  // namespace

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

TEST(Optimal, MatchesBruteForceOnSmallClips) {
  for (unsigned seed = 0; seed < 6; ++seed) {
    const kb::ChannelMatrix m = random_motion(14, 4, 10 + seed);
    const ke::ChordCost cost(m);
    for (int k = 2; k <= 7; ++k) {
      const double brute = brute_force_optimum(cost, k);
      for (bool lagrangian : {true, false}) {
        const ke::OptimalResult fast = ke::optimal_keys(cost, k, {lagrangian});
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
        const ke::OptimalResult fast = ke::optimal_keys(cost, k, {lagrangian});
        expect_valid_key_set(fast.keys, 500, k);
        EXPECT_LE(relative(fast.cost, plain.cost), 1e-9) << "seed " << seed << " k " << k;
        EXPECT_LE(fast.cost, fast.stats.upper_bound * (1 + 1e-12));
        if (lagrangian && fast.stats.certified_by_lagrangian) ++certified;
      }
    }
  }
  EXPECT_GT(certified, 0);  // the certificate path is exercised, not only the fallback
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

TEST(Methods, EveryMethodReturnsTheCountAskedForWithTheEnds) {
  const kb::ChannelMatrix m = random_motion(700, 9, 55);
  const ke::ChordCost cost(m);
  const double optimum_floor = ke::optimal_keys(cost, 30).cost;
  for (int k : {2, 3, 10, 30, 100, 700}) {
    const kb::KeySet simplified = ke::simplify_keys(cost, {k, 0.0});
    expect_valid_key_set(simplified, 700, k);
    const kb::KeySet clustered = ke::kmeans_keys(cost, {k, 50});
    expect_valid_key_set(clustered, 700, k);
    const ke::MinimaxResult minimax = ke::minimax_keys(ke::channel_max_error(cost), 700, k);
    expect_valid_key_set(minimax.keys, 700, k);
    if (k == 30) {
      // The optimum is the floor of every method's squared error.
      EXPECT_GE(cost.key_set(simplified), optimum_floor * (1 - 1e-9));
      EXPECT_GE(cost.key_set(clustered), optimum_floor * (1 - 1e-9));
      EXPECT_GE(cost.key_set(minimax.keys), optimum_floor * (1 - 1e-9));
    }
  }
  // Deterministic: the same input, the same keys.
  EXPECT_EQ(ke::kmeans_keys(cost, {30, 50}), ke::kmeans_keys(cost, {30, 50}));
}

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
