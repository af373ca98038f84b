// Curve simplification (extract/simplify.hpp) on a clip whose chords are exact: the worst frame
// first, the stops at the count and at the tolerance, and the longest gaps filled when more keys
// are asked for than frames lie off their chords.
#include <gtest/gtest.h>

#include "keyscope/extract/chord_cost.hpp"
#include "keyscope/extract/simplify.hpp"

namespace kb = keyscope::base;
namespace ke = keyscope::extract;

namespace {

// Nine frames, two columns rising linearly to frame 4 and falling back: 27 and 36 at the peak,
// so the peak is 45 from the chord of the ends (27^2 + 36^2 = 45^2), and every other frame lies
// exactly on the chord of its side (the values and their means are exact in binary).
ke::ChordCost tent() {
  kb::ChannelMatrix values(9, 2);
  for (int f = 0; f < 9; ++f) {
    const double rise = f <= 4 ? f : 8 - f;
    values(f, 0) = 6.75 * rise;
    values(f, 1) = 9.0 * rise;
  }
  return ke::ChordCost(values);
}

TEST(Simplify, KeysTheFramesOffTheirChordsWorstFirst) {
  const ke::ChordCost cost = tent();
  EXPECT_EQ(ke::simplify_keys(cost, {0, 0.0}), (kb::KeySet{0, 4, 8}));  // no limit: every frame off its chord
  EXPECT_EQ(ke::simplify_keys(cost, {3, 0.0}), (kb::KeySet{0, 4, 8}));
  EXPECT_EQ(ke::simplify_keys(cost, {2, 0.0}), (kb::KeySet{0, 8}));
  EXPECT_EQ(ke::simplify_keys(cost, {1, 0.0}), (kb::KeySet{0, 8}));  // at least the two ends
}

TEST(Simplify, StopsAtTheToleranceEuclideanOverTheColumns) {
  const ke::ChordCost cost = tent();
  EXPECT_EQ(ke::simplify_keys(cost, {0, 45.0}), (kb::KeySet{0, 8}));  // the peak is within 45
  EXPECT_EQ(ke::simplify_keys(cost, {0, 44.9}), (kb::KeySet{0, 4, 8}));
  EXPECT_EQ(ke::simplify_keys(cost, {5, 44.9}), (kb::KeySet{0, 4, 8}));  // a tolerance: no filling
}

TEST(Simplify, MoreKeysThanFramesOffTheirChordsFillTheLongestGaps) {
  EXPECT_EQ(ke::simplify_keys(tent(), {5, 0.0}), (kb::KeySet{0, 2, 4, 6, 8}));
  EXPECT_EQ(ke::simplify_keys(tent(), {99, 0.0}), (kb::KeySet{0, 1, 2, 3, 4, 5, 6, 7, 8}));  // at most N
}

TEST(Simplify, TinyClips) {
  EXPECT_TRUE(ke::simplify_keys(ke::ChordCost(kb::ChannelMatrix(0, 2)), {5, 0.0}).empty());
  EXPECT_EQ(ke::simplify_keys(ke::ChordCost(kb::ChannelMatrix::Zero(1, 2)), {5, 0.0}), (kb::KeySet{0}));
  EXPECT_EQ(ke::simplify_keys(ke::ChordCost(kb::ChannelMatrix::Zero(2, 2)), {5, 0.0}), (kb::KeySet{0, 1}));
}

}  // namespace
