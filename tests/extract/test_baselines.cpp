#include <gtest/gtest.h>

#include <cmath>

#include "keyscope/extract/baselines.hpp"
#include "keyscope/extract/reconstruct.hpp"
#include "synthetic.hpp"

namespace kb = keyscope::base;
namespace ke = keyscope::extract;

TEST(Uniform, EvenlySpacedExactCountEndsIncluded) {
  EXPECT_EQ(ke::uniform_keys(11, 3), (kb::KeySet{0, 5, 10}));
  EXPECT_EQ(ke::uniform_keys(10, 4), (kb::KeySet{0, 3, 6, 9}));
  EXPECT_EQ(ke::uniform_keys(5, 9), (kb::KeySet{0, 1, 2, 3, 4}));
  EXPECT_EQ(ke::uniform_keys(1, 3), (kb::KeySet{0}));
  EXPECT_TRUE(ke::uniform_keys(0, 3).empty());
  for (int count = 2; count <= 300; count += 7) {
    const kb::KeySet keys = ke::uniform_keys(300, count);
    EXPECT_EQ(static_cast<int>(keys.size()), count);
    EXPECT_NO_THROW(ke::check_key_set(keys, 300));
  }
}

TEST(Saliency, ExactCountSortedUniqueEndsIncluded) {
  const kb::MotionData motion = ke::synthetic::wavy_clip(700, 5);
  for (int count : {2, 3, 10, 30, 100, 400, 699, 700, 900}) {
    const kb::KeySet keys = ke::saliency_keys(motion, {}, count);
    EXPECT_EQ(static_cast<int>(keys.size()), std::min(count, 700)) << count;
    EXPECT_NO_THROW(ke::check_key_set(keys, 700));
    EXPECT_EQ(keys.front(), 0);
    EXPECT_EQ(keys.back(), 699);
  }
  const std::vector<double> saliency = ke::curve_saliency(motion, {});
  for (double s : saliency) EXPECT_TRUE(std::isfinite(s));
}

TEST(Saliency, KeysGoWhereTheCurveBends) {
  // A channel that is straight except for sharp corners at frames 100 and 250.
  kb::MotionData motion = ke::synthetic::chain_skeleton(1, 400);
  for (int f = 0; f < 400; ++f) {
    double v = 0.2 * f;
    if (f > 100) v += 1.5 * (f - 100);
    if (f > 250) v -= 2.5 * (f - 250);
    motion.channels(f, 3) = v;
  }
  const kb::KeySet keys = ke::saliency_keys(motion, {}, 4);
  ASSERT_EQ(keys.size(), 4u);
  EXPECT_NEAR(keys[1], 100, 3);
  EXPECT_NEAR(keys[2], 250, 3);
}
