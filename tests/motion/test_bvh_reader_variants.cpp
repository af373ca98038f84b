// Every variant the reader accepts ("accepts what real files do"), each in a small file of its
// own, with what it must read as (docs/bvh-reader.md).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "bvh_test_util.hpp"

namespace keyscope::motion {
namespace {

using testing::kSmallClip;
using testing::read_ok;
using testing::replace_all;

void expect_small_clip(const Clip& clip) {
  ASSERT_EQ(clip.joints.size(), 3u);
  EXPECT_EQ(clip.joints[0].name, "Hips");
  EXPECT_EQ(clip.joints[1].name, "Chest");
  EXPECT_TRUE(clip.joints[2].is_end_site);
  EXPECT_EQ(clip.joints[2].parent, 1);
  EXPECT_EQ(clip.joints[1].offset, Eigen::Vector3d(0, 10, 0));
  EXPECT_EQ(clip.channel_count, 9);
  EXPECT_EQ(clip.frame_count, 2);
  EXPECT_DOUBLE_EQ(clip.frame_time, 0.04);
  ASSERT_EQ(clip.values.size(), 18u);
  EXPECT_EQ(clip.value(0, 8), 60.0);
  EXPECT_EQ(clip.value(1, 0), 4.0);
}

TEST(BvhVariants, PlainFile) { expect_small_clip(read_ok(kSmallClip)); }

TEST(BvhVariants, CrLfLineEndings) {
  const Clip clip = read_ok(replace_all(std::string(kSmallClip), "\n", "\r\n"));
  expect_small_clip(clip);
}

TEST(BvhVariants, CrOnlyLineEndings) {
  expect_small_clip(read_ok(replace_all(std::string(kSmallClip), "\n", "\r")));
}

TEST(BvhVariants, CrOnlyLineEndingsKeepLineNumbers) {
  const std::string text = replace_all(replace_all(std::string(kSmallClip), "\n", "\r"), "4 5 6 0", "4 5 x 0");
  const BvhError error = testing::read_error(text);
  EXPECT_EQ(error.line, 20);
}

TEST(BvhVariants, NoFinalNewline) {
  std::string text(kSmallClip);
  text.pop_back();
  expect_small_clip(read_ok(text));
}

TEST(BvhVariants, SpacesInsteadOfTabsAndRunsOfBlanks) {
  std::string text = replace_all(std::string(kSmallClip), "\t", "    ");
  text = replace_all(text, "1 2 3", "1 \t  2\t\t3   ");
  text = replace_all(text, "OFFSET 0 10 0", "OFFSET\t 0   10 \t0   ");
  expect_small_clip(read_ok(text));
}

TEST(BvhVariants, TrailingBlanksAndBlankLines) {
  std::string text = replace_all(std::string(kSmallClip), "\n", "  \t\n");
  text = replace_all(text, "60  \t\n", "60\n\n   \n");
  text += "\n\n";
  expect_small_clip(read_ok(text));
}

TEST(BvhVariants, KeywordsInAnyCase) {
  std::string text(kSmallClip);
  text = replace_all(text, "HIERARCHY", "hierarchy");
  text = replace_all(text, "ROOT", "Root");
  text = replace_all(text, "JOINT", "joint");
  text = replace_all(text, "End Site", "END SITE");
  text = replace_all(text, "OFFSET", "Offset");
  text = replace_all(text, "CHANNELS", "channels");
  text = replace_all(text, "Zrotation", "ZROTATION");
  text = replace_all(text, "MOTION", "Motion");
  text = replace_all(text, "Frames:", "FRAMES:");
  text = replace_all(text, "Frame Time:", "frame time:");
  expect_small_clip(read_ok(text));
}

TEST(BvhVariants, HeaderLabelSpacing) {
  std::string text = replace_all(std::string(kSmallClip), "Frames: 2", "Frames:2");
  text = replace_all(text, "Frame Time: 0.04", "Frame   Time :\t0.04");
  expect_small_clip(read_ok(text));
}

TEST(BvhVariants, NamesWithPunctuationSpacesAndNonAscii) {
  std::string text = replace_all(std::string(kSmallClip), "ROOT Hips", "ROOT mixamorig:Hips.001");
  text = replace_all(text, "JOINT Chest", "JOINT Bip01 L-Chest (\xC3\xBC)  ");
  const Clip clip = read_ok(text);
  EXPECT_EQ(clip.joints[0].name, "mixamorig:Hips.001");
  EXPECT_EQ(clip.joints[1].name, "Bip01 L-Chest (\xC3\xBC)");
  EXPECT_EQ(clip.column_label(6), "Bip01 L-Chest (\xC3\xBC).Zrotation");
}

TEST(BvhVariants, NamedEndSite) {
  const Clip clip = read_ok(replace_all(std::string(kSmallClip), "End Site", "End Site Chest_end"));
  EXPECT_TRUE(clip.joints[2].is_end_site);
  EXPECT_EQ(clip.joints[2].name, "Chest_end");
}

TEST(BvhVariants, OpenBraceOnTheNameLine) {
  std::string text = replace_all(std::string(kSmallClip), "JOINT Chest\n\t{", "JOINT Chest {");
  text = replace_all(text, "End Site\n\t\t{", "End Site {");
  expect_small_clip(read_ok(text));
}

TEST(BvhVariants, NumberForms) {
  const Clip clip = read_ok(replace_all(std::string(kSmallClip), "1 2 3 10 20 30 40 50 60",
                                        "1e0 2E+0 .3 -.5 5. +7 1.5e-3 4.9e-324 -0"));
  EXPECT_EQ(clip.value(0, 0), 1.0);
  EXPECT_EQ(clip.value(0, 1), 2.0);
  EXPECT_EQ(clip.value(0, 2), 0.3);
  EXPECT_EQ(clip.value(0, 3), -0.5);
  EXPECT_EQ(clip.value(0, 4), 5.0);
  EXPECT_EQ(clip.value(0, 5), 7.0);
  EXPECT_EQ(clip.value(0, 6), 1.5e-3);
  EXPECT_EQ(clip.value(0, 7), std::numeric_limits<double>::denorm_min());
  EXPECT_TRUE(std::signbit(clip.value(0, 8)));
}

TEST(BvhVariants, ExponentsAndLeadingDotsInOffsetsAndFrameTime) {
  std::string text = replace_all(std::string(kSmallClip), "OFFSET 0 10 0", "OFFSET 0e0 1.0E1 -.0");
  text = replace_all(text, "Frame Time: 0.04", "Frame Time: 4e-2");
  expect_small_clip(read_ok(text));
}

constexpr std::string_view kMixedChannels =
    "HIERARCHY\n"
    "ROOT root\n{\n  OFFSET 1 2 3\n  CHANNELS 3 Zposition Xposition Yposition\n"
    "  JOINT six\n  {\n    OFFSET 0 1 0\n    CHANNELS 6 Yrotation Xposition Zrotation Yposition Xrotation Zposition\n"
    "    JOINT none\n    {\n      OFFSET 0 1 0\n      CHANNELS 0\n"
    "      JOINT leaf_without_end_site\n      {\n        OFFSET 0 1 0\n        CHANNELS 1 Xrotation\n      }\n"
    "    }\n  }\n"
    "  JOINT no_channels_line\n  {\n    OFFSET 1 0 0\n  }\n"
    "}\n"
    "MOTION\nFrames: 1\nFrame Time: 0.5\n"
    "1 2 3 4 5 6 7 8 9 10\n";

TEST(BvhVariants, ChannelCountsZeroToSixInAnyOrderOnAnyJoint) {
  const Clip clip = read_ok(kMixedChannels);
  ASSERT_EQ(clip.joints.size(), 5u);
  EXPECT_EQ(clip.channel_count, 10);
  EXPECT_EQ(clip.joints[0].channels,
            (std::vector{ChannelType::Zposition, ChannelType::Xposition, ChannelType::Yposition}));
  EXPECT_EQ(clip.joints[1].channels.size(), 6u);
  EXPECT_EQ(clip.joints[1].first_column, 3);
  EXPECT_EQ(clip.joints[1].channels[1], ChannelType::Xposition);
  EXPECT_TRUE(clip.joints[2].channels.empty());
  EXPECT_EQ(clip.joints[3].first_column, 9);
  EXPECT_EQ(clip.joints[3].parent, 2);
  EXPECT_EQ(clip.joints[4].parent, 0);
  EXPECT_TRUE(clip.joints[4].channels.empty());
  EXPECT_EQ(clip.column_label(4), "six.Xposition");
  EXPECT_EQ(clip.end_site_count(), 0);
  EXPECT_EQ(clip.value(0, 9), 10.0);
}

TEST(BvhVariants, ZeroFrames) {
  std::string text(kSmallClip.substr(0, kSmallClip.find("Frames: 2")));
  text += "Frames: 0\nFrame Time: 0.04\n";
  const Clip clip = read_ok(text);
  EXPECT_EQ(clip.frame_count, 0);
  EXPECT_TRUE(clip.values.empty());
  EXPECT_EQ(clip.motion().rows(), 0);
}

TEST(BvhVariants, MoreRowsThanFramesIsAWarningAndTheHeaderWins) {
  const std::string text = replace_all(std::string(kSmallClip), "Frames: 2", "Frames: 1");
  BvhReadResult result = read_bvh(text, "extra.bvh");
  ASSERT_TRUE(result.ok());
  ASSERT_EQ(result.warnings.size(), 1u);
  EXPECT_EQ(result.warnings[0].code, BvhWarningCode::ExtraFrames);
  EXPECT_EQ(result.warnings[0].line, 20);
  EXPECT_EQ(result.clip->frame_count, 1);
  EXPECT_EQ(result.clip->value(0, 8), 60.0);
}

TEST(BvhVariants, SeveralRootsAreAllReadWithAWarning) {
  std::string text(kSmallClip.substr(0, kSmallClip.find("MOTION")));
  text += "ROOT Prop\n{\n  OFFSET 5 0 0\n  CHANNELS 3 Xposition Yposition Zposition\n}\n";
  text += "MOTION\nFrames: 1\nFrame Time: 0.04\n1 2 3 10 20 30 40 50 60 7 8 9\n";
  BvhReadResult result = read_bvh(text, "two_roots.bvh");
  ASSERT_TRUE(result.ok()) << result.error->to_string();
  ASSERT_EQ(result.warnings.size(), 1u);
  EXPECT_EQ(result.warnings[0].code, BvhWarningCode::MultipleRoots);
  EXPECT_EQ(result.warnings[0].line, 16);
  const Clip& clip = *result.clip;
  EXPECT_EQ(clip.roots(), (std::vector<int>{0, 3}));
  EXPECT_EQ(clip.joints[3].first_column, 9);
  EXPECT_EQ(clip.value(0, 11), 9.0);
}

TEST(BvhVariants, DuplicateJointNamesAreAWarning) {
  const std::string text = replace_all(std::string(kSmallClip), "JOINT Chest", "JOINT Hips");
  BvhReadResult result = read_bvh(text, "dup.bvh");
  ASSERT_TRUE(result.ok());
  ASSERT_EQ(result.warnings.size(), 1u);
  EXPECT_EQ(result.warnings[0].code, BvhWarningCode::DuplicateJointName);
  EXPECT_EQ(result.warnings[0].line, 6);
  EXPECT_EQ(result.clip->find_joint("Hips"), 0);
}

TEST(BvhVariants, OffsetAfterChannels) {
  const std::string text = replace_all(std::string(kSmallClip), "\t\tOFFSET 0 10 0\n\t\tCHANNELS 3 Zrotation Xrotation Yrotation\n",
                                       "\t\tCHANNELS 3 Zrotation Xrotation Yrotation\n\t\tOFFSET 0 10 0\n");
  expect_small_clip(read_ok(text));
}

TEST(BvhVariants, EveryPrefixGivesAClipOrAnErrorWithALocation) {
  const std::string text(kMixedChannels);
  for (std::size_t length = 0; length <= text.size(); ++length) {
    const BvhReadResult result = read_bvh(std::string_view(text).substr(0, length), "prefix.bvh");
    ASSERT_NE(result.ok(), result.error.has_value()) << length;
    if (result.error) {
      EXPECT_GT(result.error->line, 0) << length;
    }
  }
}

}  // namespace
}  // namespace keyscope::motion
