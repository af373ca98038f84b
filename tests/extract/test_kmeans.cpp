// k-means key frames (extract/kmeans.hpp) on clips whose clusters are known: one key per held
// pose plus the ends, the count clamped, evenly spaced keys when no channel moves.
#include <gtest/gtest.h>

#include "keyscope/extract/chord_cost.hpp"
#include "keyscope/extract/kmeans.hpp"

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

}  // namespace
