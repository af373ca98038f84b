// The BVH writer: its round trip on the real clips, chosen frames, odd files, bad frames.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "bvh_test_util.hpp"
#include "keyscope/motion/bvh_writer.hpp"

namespace keyscope::motion {
namespace {

using testing::expect_same_skeleton;
using testing::read_cmu;

class CmuRoundTrip : public ::testing::TestWithParam<const char*> {};

// The writer prints the shortest decimal that reads back to the same double, so the round trip
// is exact (the issue asks for "within printed precision").
TEST_P(CmuRoundTrip, WriteThenReadGivesTheSameClip) {
  const Clip clip = read_cmu(GetParam());
  const BvhReadResult again = read_bvh(write_bvh(clip), "written.bvh");
  ASSERT_TRUE(again.ok()) << again.error->to_string();
  EXPECT_TRUE(again.warnings.empty());
  expect_same_skeleton(clip, *again.clip);
  EXPECT_EQ(again.clip->frame_count, clip.frame_count);
  EXPECT_EQ(again.clip->values, clip.values);
}

TEST_P(CmuRoundTrip, ChosenFramesInTheGivenOrder) {
  const Clip clip = read_cmu(GetParam());
  const std::vector<int> frames{clip.frame_count - 1, 0, 7, 7};
  const BvhReadResult again = read_bvh(write_bvh(clip, frames), "keys.bvh");
  ASSERT_TRUE(again.ok()) << again.error->to_string();
  expect_same_skeleton(clip, *again.clip);
  ASSERT_EQ(again.clip->frame_count, 4);
  for (std::size_t i = 0; i < frames.size(); ++i)
    for (int column = 0; column < clip.channel_count; ++column)
      EXPECT_EQ(again.clip->value(static_cast<int>(i), column), clip.value(frames[i], column));
}

INSTANTIATE_TEST_SUITE_P(RealClips, CmuRoundTrip, ::testing::Values("01_01.bvh", "01_03.bvh", "Boxing_Toes.bvh"),
                         testing::real_clip_test_name);

TEST(BvhWriter, KeepsNamedEndSitesSeveralRootsAndOddNames) {
  const std::string text =
      "HIERARCHY\nROOT a:b c\n{\n  OFFSET 0.1 0.2 0.3\n  CHANNELS 2 Yrotation Xposition\n"
      "  End Site tip\n  {\n    OFFSET 1e-7 0 0\n  }\n}\n"
      "ROOT second\n{\n  OFFSET 1 1 1\n  CHANNELS 0\n}\n"
      "MOTION\nFrames: 1\nFrame Time: 0.0333333\n1.25 -3e-5\n";
  BvhReadResult first = read_bvh(text, "a.bvh");
  ASSERT_TRUE(first.ok());
  const BvhReadResult again = read_bvh(write_bvh(*first.clip), "b.bvh");
  ASSERT_TRUE(again.ok()) << again.error->to_string();
  expect_same_skeleton(*first.clip, *again.clip);
  EXPECT_EQ(again.clip->joints[1].name, "tip");
  EXPECT_EQ(again.clip->values, first.clip->values);
}

TEST(BvhWriter, FrameOutsideTheClipThrows) {
  const Clip clip = testing::read_ok(testing::kSmallClip);
  const std::vector<int> bad{0, 2};
  EXPECT_THROW(write_bvh(clip, bad), std::out_of_range);
  const std::vector<int> negative{-1};
  EXPECT_THROW(write_bvh(clip, negative), std::out_of_range);
}

}  // namespace
}  // namespace keyscope::motion
