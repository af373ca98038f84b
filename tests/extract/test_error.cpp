// Eq. 7's error over the rotation channels and the position error of a reconstruction
// (extract/error.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "keyscope/extract/error.hpp"
#include "synthetic.hpp"

namespace kb = keyscope::base;
namespace ke = keyscope::extract;

TEST(Error, Eq7SumsSquaredRotationDifferencesOverFrames) {
  kb::MotionData motion = ke::synthetic::chain_skeleton(1, 4);
  kb::ChannelMatrix other = motion.channels;
  other(1, 3) = 2.0;   // rotation: counts
  other(2, 4) = -1.0;  // rotation: counts
  other(3, 0) = 50.0;  // root position: not in Eq. 7 over rotations
  const ke::ChannelError error = ke::rotation_channel_error(motion, other);
  EXPECT_DOUBLE_EQ(error.sum_squared, 5.0);
  EXPECT_DOUBLE_EQ(error.eq7, std::log10(5.0 / 4.0));
  ASSERT_EQ(error.per_frame.size(), 4u);
  EXPECT_DOUBLE_EQ(error.per_frame[1], 4.0);
  EXPECT_DOUBLE_EQ(error.per_frame[2], 1.0);
  EXPECT_DOUBLE_EQ(error.per_frame[3], 0.0);
  EXPECT_THROW(ke::rotation_channel_error(motion, other.leftCols(3)), std::invalid_argument);
}

TEST(Error, PositionErrorMeanMaxPerFrameAndJointInUnitsAndCm) {
  kb::ChannelMatrix a = kb::ChannelMatrix::Zero(2, 6);
  kb::ChannelMatrix b = a;
  b(0, 0) = 3.0;  // frame 0, point 0: 3
  b(1, 4) = 4.0;  // frame 1, point 1: 4
  b(1, 5) = 3.0;  //                    -> 5
  const ke::PositionError error = ke::position_error(a, b, 2.54);
  EXPECT_DOUBLE_EQ(error.mean, 2.0);
  EXPECT_DOUBLE_EQ(error.max, 5.0);
  EXPECT_DOUBLE_EQ(error.max_cm(), 12.7);
  EXPECT_EQ(error.per_frame_mean, (std::vector<double>{1.5, 2.5}));
  EXPECT_EQ(error.per_frame_max, (std::vector<double>{3.0, 5.0}));
  EXPECT_EQ(error.per_joint_mean, (std::vector<double>{1.5, 2.5}));
  EXPECT_EQ(error.per_joint_max, (std::vector<double>{3.0, 5.0}));
  EXPECT_THROW(ke::position_error(a, b.leftCols(3)), std::invalid_argument);
  EXPECT_THROW(ke::position_error(a.leftCols(4), b.leftCols(4)), std::invalid_argument);
}
