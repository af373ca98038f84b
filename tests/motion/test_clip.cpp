// The motion model's Clip (clip.hpp): the extraction input built from a clip, and the words of
// the position-channel readings.
#include <gtest/gtest.h>

#include <array>

#include "bvh_test_util.hpp"
#include "keyscope/motion/clip.hpp"

namespace keyscope::motion {
namespace {

using testing::read_cmu;

TEST(ToMotionData, CmuLayout) {
  const Clip clip = read_cmu("01_01.bvh");
  const base::MotionData data = to_motion_data(clip);
  EXPECT_EQ(data.frame_count(), 2752);
  EXPECT_EQ(data.channel_count(), 96);
  EXPECT_DOUBLE_EQ(data.frame_time, 0.0083333);
  ASSERT_EQ(data.joints.size(), 31u);  // end sites excluded
  const base::JointChannels& hips = data.joints[0];
  EXPECT_EQ(hips.name, "Hips");
  EXPECT_EQ(hips.parent, -1);
  EXPECT_EQ(hips.position_column, (std::array<int, 3>{0, 1, 2}));
  EXPECT_EQ(hips.rotation_column, (std::array<int, 3>{5, 4, 3}));  // Z Y X listed at 3, 4, 5
  EXPECT_EQ(hips.rotation_count, 3);
  EXPECT_EQ(hips.rotation_order, (std::array{base::Axis::Z, base::Axis::Y, base::Axis::X}));
  // Parents re-indexed to the list without end sites.
  for (std::size_t i = 1; i < data.joints.size(); ++i) {
    ASSERT_GE(data.joints[i].parent, 0);
    ASSERT_LT(data.joints[i].parent, static_cast<int>(i));
    const int in_clip = clip.find_joint(data.joints[i].name);
    EXPECT_EQ(data.joints[data.joints[i].parent].name, clip.joints[clip.joints[in_clip].parent].name);
  }
  EXPECT_EQ(data.rotation_columns().size(), 93u);
  EXPECT_EQ(data.channels(2751, 95), clip.value(2751, 95));
  EXPECT_EQ(data.channels(100, 3), clip.value(100, 3));
}

TEST(ToMotionData, BoxingOrderAndPartialChannels) {
  const base::MotionData boxing = to_motion_data(read_cmu("Boxing_Toes.bvh"));
  EXPECT_EQ(boxing.joints[1].rotation_order, (std::array{base::Axis::Z, base::Axis::X, base::Axis::Y}));
  const Clip clip = testing::read_ok(
      "HIERARCHY\nROOT r\n{\n  OFFSET 0 0 0\n  CHANNELS 2 Zposition Xrotation\n  End Site\n  {\n    OFFSET 0 1 0\n  }\n}\n"
      "MOTION\nFrames: 1\nFrame Time: 0.1\n4 5\n");
  const base::MotionData data = to_motion_data(clip);
  ASSERT_EQ(data.joints.size(), 1u);
  EXPECT_EQ(data.joints[0].position_column, (std::array<int, 3>{-1, -1, 0}));
  EXPECT_EQ(data.joints[0].rotation_column, (std::array<int, 3>{1, -1, -1}));
  EXPECT_EQ(data.joints[0].rotation_count, 1);
  EXPECT_EQ(data.joints[0].rotation_order[0], base::Axis::X);
}

TEST(PositionChannels, NamesAndParsing) {
  EXPECT_EQ(to_string(PositionChannels::Replace), "replace");
  EXPECT_EQ(to_string(PositionChannels::Add), "add");
  PositionChannels reading = PositionChannels::Replace;
  EXPECT_TRUE(parse_position_channels("add", reading));
  EXPECT_EQ(reading, PositionChannels::Add);
  EXPECT_TRUE(parse_position_channels("replace", reading));
  EXPECT_EQ(reading, PositionChannels::Replace);
  EXPECT_FALSE(parse_position_channels("Add", reading));
  EXPECT_FALSE(parse_position_channels("", reading));
  EXPECT_EQ(reading, PositionChannels::Replace);  // unchanged by a word it refused
  EXPECT_EQ(Clip{}.position_channels, PositionChannels::Replace);
}

}  // namespace
}  // namespace keyscope::motion
