#include <gtest/gtest.h>

#include "keyscope/base/motion_data.hpp"

using keyscope::base::MotionData;

TEST(MotionData, RotationColumnsAreSortedAndSkipPositions) {
  MotionData motion;
  motion.channels.resize(2, 9);
  motion.joints.resize(2);
  motion.joints[0].position_column = {0, 1, 2};
  motion.joints[0].rotation_column = {4, 5, 3};  // file order Z X Y at columns 3,4,5
  motion.joints[0].rotation_count = 3;
  motion.joints[1].parent = 0;
  motion.joints[1].rotation_column = {7, 8, 6};
  motion.joints[1].rotation_count = 3;
  EXPECT_EQ(motion.rotation_columns(), (std::vector<int>{3, 4, 5, 6, 7, 8}));
  EXPECT_EQ(motion.frame_count(), 2);
  EXPECT_EQ(motion.channel_count(), 9);
}
