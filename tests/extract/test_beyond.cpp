// The methods beyond the paper as registry entries (extract/beyond.hpp): they read the clip's
// rotation channels only, and take the paper's count floor(N/25) + 2 when none is asked for.
#include <gtest/gtest.h>

#include <cmath>

#include "keyscope/extract/beyond.hpp"
#include "synthetic.hpp"

namespace kb = keyscope::base;
namespace ke = keyscope::extract;

namespace {

// 101 frames of one joint: its Z rotation piecewise linear with corners at frames 30 and 70,
// its root X position jumping about wildly (a position channel: none of these methods reads it).
kb::MotionData corners_under_noise() {
  kb::MotionData motion = ke::synthetic::chain_skeleton(1, 101);
  for (int f = 0; f < 101; ++f) {
    double z = f;
    if (f > 30) z = 30.0 - 2.0 * (f - 30);
    if (f > 70) z = -50.0 + 1.5 * (f - 70);
    motion.channels(f, 3) = z;
    motion.channels(f, 0) = 500.0 * std::sin(1.7 * f * f);
  }
  return motion;
}

TEST(Beyond, TheRotationChannelsDecideNotThePositions) {
  const kb::MotionData motion = corners_under_noise();
  EXPECT_EQ(ke::optimal_method(motion, {}, 4), (kb::KeySet{0, 30, 70, 100}));
  EXPECT_EQ(ke::simplify_method(motion, {}, 4), (kb::KeySet{0, 30, 70, 100}));
  EXPECT_EQ(ke::minimax_method(motion, {}, 4), (kb::KeySet{0, 30, 70, 100}));
}

TEST(Beyond, WithoutACountEachTakesThePapersCount) {
  const kb::MotionData motion = corners_under_noise();
  const std::size_t paper = 101 / 25 + 2;
  for (const auto method : {ke::optimal_method, ke::minimax_method, ke::simplify_method, ke::kmeans_method}) {
    EXPECT_EQ(method(motion, {}, 0).size(), paper);
    EXPECT_EQ(method(motion, {}, 9).size(), 9u);
  }
}

}  // namespace
