#include <gtest/gtest.h>

#include <limits>
#include <vector>

#include "keyscope/extract/tpose.hpp"
#include "synthetic.hpp"
#include "words_round_trip.hpp"

namespace kb = keyscope::base;
namespace ke = keyscope::extract;

// The one T-pose test (extract::first_frame_is_tpose, behind `--tpose auto` and `keyscope info`)
// on hand-made matrices: each condition of its rule, failing alone.
TEST(TPose, EveryConditionOfTheRule) {
  kb::ChannelMatrix channels(4, 3);
  channels << 0, 0, 90,   // whole degrees, two of three 0
              30, 5, 10,  // step 0->1: (30 + 5 + 80) / 3 = 38.3
              31, 6, 12,  // later steps: 1.3 and 2.3
              32, 8, 13;
  const std::vector<int> rotations{0, 1, 2};
  EXPECT_TRUE(ke::first_frame_is_tpose(channels, rotations));
  EXPECT_FALSE(ke::first_frame_is_tpose(channels.topRows(2), rotations));  // fewer than 3 frames
  EXPECT_FALSE(ke::first_frame_is_tpose(channels, {}));
  EXPECT_FALSE(ke::first_frame_is_tpose(channels, {7}));  // no such column
  kb::ChannelMatrix fraction = channels;
  fraction(0, 2) = 90.5;
  EXPECT_FALSE(ke::first_frame_is_tpose(fraction, rotations));
  kb::ChannelMatrix not_a_number = channels;
  not_a_number(0, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(ke::first_frame_is_tpose(not_a_number, rotations));
  kb::ChannelMatrix few_zeros = channels;
  few_zeros(0, 1) = 1.0;  // one 0 of three
  EXPECT_FALSE(ke::first_frame_is_tpose(few_zeros, rotations));
  kb::ChannelMatrix large_later_step = channels;
  large_later_step(3, 0) = 92.0;  // a later step of (60 + 2 + 1) / 3 = 21, more than half of 38.3
  EXPECT_FALSE(ke::first_frame_is_tpose(large_later_step, rotations));
  // A later angle wrapping from 179 to -179 is a 2-degree step, not 358.
  kb::ChannelMatrix wrapping = channels;
  wrapping.col(1) << 0, 179, 180, -179;
  EXPECT_TRUE(ke::first_frame_is_tpose(wrapping, rotations));
  // Only the rotation columns count: a position column (here column 1) is not looked at.
  kb::ChannelMatrix position = few_zeros;
  EXPECT_TRUE(ke::first_frame_is_tpose(position, {0, 2}));
}

// `--tpose auto|keep|skip` as Settings::skip_leading_frames, and its words.
TEST(TPose, EachHandlingGivesItsLeadingFrames) {
  ke::testing::expect_words_round_trip({ke::LeadingTPose::Auto, ke::LeadingTPose::Keep, ke::LeadingTPose::Skip});
  ke::synthetic::PoseClip tpose = ke::synthetic::pose_clip(4, 50, 20);
  tpose.motion.channels.row(0).setZero();
  tpose.motion.channels(0, 3) = 90.0;  // whole degrees, mostly 0, far from frame 1
  const kb::MotionData plain = ke::synthetic::pose_clip(4, 50, 20).motion;
  EXPECT_EQ(ke::leading_frames_to_skip(tpose.motion, ke::LeadingTPose::Auto), 1);
  EXPECT_EQ(ke::leading_frames_to_skip(plain, ke::LeadingTPose::Auto), 0);
  EXPECT_EQ(ke::leading_frames_to_skip(tpose.motion, ke::LeadingTPose::Keep), 0);
  EXPECT_EQ(ke::leading_frames_to_skip(plain, ke::LeadingTPose::Skip), 1);
  EXPECT_EQ(ke::leading_frames_to_skip(ke::synthetic::chain_skeleton(2, 1), ke::LeadingTPose::Skip), 0);
}
