// k-means key frames (extract/kmeans.hpp) on clips whose clusters are known: one key per held
// pose plus the ends, the count clamped, evenly spaced keys when no channel moves; and on random
// walks, with clusters that empty and restart, exactly the keys of plain Lloyd iterations (the
// skipping by Hamerly's bounds changes no assignment).
#include <gtest/gtest.h>

#include <random>

#include "keyscope/extract/chord_cost.hpp"
#include "keyscope/extract/kmeans.hpp"
#include "kmeans_reference.hpp"

namespace kb = keyscope::base;
namespace ke = keyscope::extract;

namespace {

// Four held poses of ten frames each: 0, 100, 200 and 300 degrees on one channel.
ke::ChordCost four_poses() {
  kb::ChannelMatrix values(40, 1);
  for (int f = 0; f < 40; ++f) values(f, 0) = 100.0 * (f / 10);
  return ke::ChordCost(values);
}

TEST(KMeans, OneKeyPerHeldPoseAndTheEnds) {
  // Four centres, one on each pose; each takes its pose's first frame free of the end frames
  // (ties: the earlier frame), the first pose's frame 0 being a key already.
  EXPECT_EQ(ke::kmeans_keys(four_poses(), {6, 50}), (kb::KeySet{0, 1, 10, 20, 30, 39}));
}

TEST(KMeans, TheCountIsClampedToTheEndsAndTheFrames) {
  EXPECT_EQ(ke::kmeans_keys(four_poses(), {2, 50}), (kb::KeySet{0, 39}));
  EXPECT_EQ(ke::kmeans_keys(four_poses(), {0, 50}), (kb::KeySet{0, 39}));
  EXPECT_EQ(ke::kmeans_keys(four_poses(), {99, 50}).size(), 40u);
  EXPECT_TRUE(ke::kmeans_keys(ke::ChordCost(kb::ChannelMatrix(0, 1)), {5, 50}).empty());
  EXPECT_EQ(ke::kmeans_keys(ke::ChordCost(kb::ChannelMatrix::Zero(1, 1)), {5, 50}), (kb::KeySet{0}));
}

TEST(KMeans, NoMovingChannelGivesEvenlySpacedKeys) {
  const ke::ChordCost still(kb::ChannelMatrix::Constant(11, 3, 42.0));
  ASSERT_EQ(still.column_count(), 0);
  EXPECT_EQ(ke::kmeans_keys(still, {4, 50}), (kb::KeySet{0, 3, 7, 10}));
}

// A random walk on `columns` channels with held stretches: the shape of motion capture (smooth,
// with pauses), where clusters are uneven and some empty during the iterations.
kb::ChannelMatrix random_walk(int frames, int columns, unsigned seed) {
  std::mt19937 random(seed);
  std::normal_distribution<double> step(0.0, 1.0);
  std::uniform_int_distribution<int> hold(0, 9);
  kb::ChannelMatrix values(frames, columns);
  values.row(0).setZero();
  for (int f = 1; f < frames; ++f) {
    values.row(f) = values.row(f - 1);
    if (hold(random) < 3) continue;
    for (int c = 0; c < columns; ++c) values(f, c) += step(random);
  }
  return values;
}

TEST(KMeans, TheSameKeysAsPlainLloydIterations) {
  int cases = 0;
  for (const unsigned seed : {1u, 2u, 3u, 4u}) {
    for (const int columns : {1, 3, 24}) {
      const ke::ChordCost cost(random_walk(700, columns, seed));
      for (const int keys : {3, 10, 40, 120, 400}) {
        for (const int iterations : {1, 2, 50}) {
          const ke::KMeansOptions options{keys, iterations};
          EXPECT_EQ(ke::kmeans_keys(cost, options), ke::testing::plain_lloyd_kmeans_keys(cost, options))
              << "seed " << seed << ", " << columns << " columns, " << keys << " keys, " << iterations
              << " iterations";
          ++cases;
        }
      }
    }
  }
  EXPECT_EQ(cases, 4 * 3 * 5 * 3);
}

TEST(KMeans, RepeatedPosesEmptyClustersAndStillMatchPlainLloyd) {
  // Few distinct poses and many centres: seeding puts several centres on one pose, all but one
  // of them lose every frame and restart at the farthest frame.
  kb::ChannelMatrix values(200, 2);
  for (int f = 0; f < 200; ++f) values.row(f) << (f / 50) * 10.0, (f / 25 % 2) * 3.0;
  const ke::ChordCost cost(values);
  for (const int keys : {6, 12, 30}) {
    const ke::KMeansOptions options{keys, 50};
    EXPECT_EQ(ke::kmeans_keys(cost, options), ke::testing::plain_lloyd_kmeans_keys(cost, options)) << keys;
  }
}

}  // namespace
