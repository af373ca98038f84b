#pragma once
// Channel matrices for the tests of the methods beyond the paper: smooth random motion and
// piecewise linear motion with known corners (seeded: every run sees the same clips), and the
// checks those tests share.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "keyscope/base/motion_data.hpp"

namespace keyscope::testing {

// A smooth random motion: each column a sum of a few sines plus a slow random walk, in a range
// like joint angles in degrees. Seeded, so every run sees the same clip.
inline base::ChannelMatrix random_motion(int frames, int columns, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  base::ChannelMatrix m(frames, columns);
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
inline base::ChannelMatrix piecewise_linear(int frames, int columns, const std::vector<int>& corners,
                                   unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> value(-90.0, 90.0);
  std::vector<int> knots{0};
  knots.insert(knots.end(), corners.begin(), corners.end());
  knots.push_back(frames - 1);
  base::ChannelMatrix m(frames, columns);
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

inline void expect_valid_key_set(const base::KeySet& keys, int frames, int count) {
  ASSERT_EQ(static_cast<int>(keys.size()), count);
  EXPECT_EQ(keys.front(), 0);
  EXPECT_EQ(keys.back(), frames - 1);
  for (size_t k = 1; k < keys.size(); ++k) EXPECT_LT(keys[k - 1], keys[k]);
}

inline double relative(double a, double b) { return std::abs(a - b) / std::max(1.0, std::abs(b)); }

// The smallest total cost of a key set of `key_count` keys (the ends included), by trying every
// one of the C(N-2, K-2) sets: the oracle of the optimum under any segment cost (ChordCost,
// CubicCost) that has key_set_direct.
template <typename Cost>
double brute_force_optimum(const Cost& cost, int key_count) {
  const int n = cost.frame_count();
  std::vector<int> choose(n - 2, 0);
  std::fill(choose.begin(), choose.begin() + (key_count - 2), 1);
  double best = std::numeric_limits<double>::infinity();
  do {
    base::KeySet keys{0};
    for (int t = 0; t < n - 2; ++t)
      if (choose[t]) keys.push_back(t + 1);
    keys.push_back(n - 1);
    best = std::min(best, cost.key_set_direct(keys));
  } while (std::prev_permutation(choose.begin(), choose.end()));
  return best;
}

}  // namespace keyscope::testing
