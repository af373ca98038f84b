// Every error the reader gives, each from a small file, with its code, line and column, and
// inside MOTION the frame and channel. (tests/corpus/ holds the larger corpus.)
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "bvh_test_util.hpp"

namespace keyscope::motion {
namespace {

using testing::kSmallClip;
using testing::read_error;
using testing::replace_all;

std::string small_with(std::string_view from, std::string_view to) {
  const std::string text = replace_all(std::string(kSmallClip), from, to);
  EXPECT_NE(text, kSmallClip) << "replacement not found: " << from;
  return text;
}

void expect_error(const BvhError& error, BvhErrorCode code, int line, int column = 0) {
  EXPECT_EQ(error_code_name(error.code), error_code_name(code)) << error.to_string();
  EXPECT_EQ(error.line, line) << error.to_string();
  if (column > 0) {
    EXPECT_EQ(error.column, column) << error.to_string();
  }
  EXPECT_EQ(error.file, "bad.bvh");
  EXPECT_FALSE(error.message.empty());
}

TEST(BvhErrors, NumberNotWholeTokenInARowNamesFrameAndChannel) {
  const BvhError error = read_error(small_with("4 5 6 0 0 0 0 0 0", "4 5 6 0 0 0 0.0-7.5 0 0"));
  expect_error(error, BvhErrorCode::ExpectedNumber, 20, 13);
  EXPECT_EQ(error.frame, 1);
  EXPECT_EQ(error.channel, "Chest.Zrotation");
  EXPECT_EQ(error.to_string(), "bad.bvh:20:13: frame 1, Chest.Zrotation: expected a number, found \"0.0-7.5\"");
}

TEST(BvhErrors, TheIssueExampleOnARealClip) {
  std::ifstream file(std::string(KEYSCOPE_CMU_DIR) + "/01_03.bvh", std::ios::binary);
  ASSERT_TRUE(file) << "missing 01_03.bvh";
  std::string text((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  const Clip clip = *read_bvh(text, "01_03.bvh").clip;
  const int column = clip.joints[clip.find_joint("LeftForeArm")].first_column;  // Zrotation first
  // Frame 1203 is line 188 + 1203; replace its value of that column.
  std::size_t at = 0;
  for (int line = 1; line < 188 + 1203; ++line) at = text.find('\n', at) + 1;
  for (int value = 0; value < column; ++value) at = text.find(' ', at) + 1;
  const std::size_t stop = text.find(' ', at);
  text.replace(at, stop - at, "0.0-7.5");
  const BvhReadResult result = read_bvh(text, "01_03.bvh");
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.error->code, BvhErrorCode::ExpectedNumber);
  EXPECT_EQ(result.error->line, 1391);
  EXPECT_NE(result.error->to_string().find(": frame 1203, LeftForeArm.Zrotation: expected a number, found \"0.0-7.5\""),
            std::string::npos)
      << result.error->to_string();
}

TEST(BvhErrors, EmptyAndWhitespaceOnly) {
  expect_error(read_error(""), BvhErrorCode::EmptyInput, 1);
  expect_error(read_error(" \n\t\r\n"), BvhErrorCode::EmptyInput, 3);
}

TEST(BvhErrors, ByteOrderMark) {
  expect_error(read_error("\xEF\xBB\xBF" + std::string(kSmallClip)), BvhErrorCode::ByteOrderMark, 1, 1);
}

TEST(BvhErrors, NulAndControlBytes) {
  expect_error(read_error(small_with("JOINT Chest", std::string("JOINT Ch\0est", 12))), BvhErrorCode::InvalidByte, 6, 10);
  expect_error(read_error(small_with("4 5 6", std::string("4 \0 6", 5))), BvhErrorCode::InvalidByte, 20, 3);
  expect_error(read_error("\x01\x02\xff garbage"), BvhErrorCode::InvalidByte, 1, 1);
}

TEST(BvhErrors, MissingHierarchy) {
  expect_error(read_error(small_with("HIERARCHY", "HIERARCH")), BvhErrorCode::MissingHierarchy, 1, 1);
  expect_error(read_error("ROOT Hips\n"), BvhErrorCode::MissingHierarchy, 1, 1);
}

TEST(BvhErrors, MissingRoot) {
  expect_error(read_error(small_with("ROOT Hips", "JOINT Hips")), BvhErrorCode::MissingRoot, 2, 1);
  expect_error(read_error("HIERARCHY\n"), BvhErrorCode::MissingRoot, 2);
}

TEST(BvhErrors, MissingName) {
  expect_error(read_error(small_with("JOINT Chest", "JOINT  ")), BvhErrorCode::MissingName, 6, 2);
  expect_error(read_error(small_with("ROOT Hips\n{", "ROOT {")), BvhErrorCode::MissingName, 2, 1);
}

TEST(BvhErrors, NameTooLong) {
  BvhLimits limits;
  limits.max_name_length = 4;
  expect_error(read_error(kSmallClip, limits), BvhErrorCode::NameTooLong, 6, 8);
}

TEST(BvhErrors, MissingOpenBrace) {
  expect_error(read_error(small_with("\tJOINT Chest\n\t{", "\tJOINT Chest\n\tOFFSET")), BvhErrorCode::MissingOpenBrace, 7, 2);
}

TEST(BvhErrors, UnclosedBraceAtEndOfFileOrMotion) {
  const std::string cut(kSmallClip.substr(0, kSmallClip.find("\t}\n}\n")));
  expect_error(read_error(cut), BvhErrorCode::UnclosedBrace, 14);
  expect_error(read_error(small_with("\t}\n}\nMOTION", "\t}\nMOTION")), BvhErrorCode::UnclosedBrace, 15, 1);
}

TEST(BvhErrors, UnmatchedCloseBrace) {
  expect_error(read_error(small_with("}\nMOTION", "}\n}\nMOTION")), BvhErrorCode::UnmatchedCloseBrace, 16, 1);
}

TEST(BvhErrors, MissingOffset) {
  expect_error(read_error(small_with("\t\t\tOFFSET 0 5 0\n", "")), BvhErrorCode::MissingOffset, 12, 3);
}

TEST(BvhErrors, DuplicateOffsetAndChannels) {
  expect_error(read_error(small_with("\t\tOFFSET 0 10 0\n", "\t\tOFFSET 0 10 0\n\t\tOFFSET 0 10 0\n")), BvhErrorCode::DuplicateOffset, 9, 3);
  expect_error(read_error(small_with("\t\tCHANNELS 3 Zrotation Xrotation Yrotation\n",
                                     "\t\tCHANNELS 3 Zrotation Xrotation Yrotation\n\t\tCHANNELS 0\n")),
               BvhErrorCode::DuplicateChannels, 10, 3);
}

TEST(BvhErrors, DefinitionAfterChild) {
  expect_error(read_error(small_with("\t\tCHANNELS 3 Zrotation Xrotation Yrotation\n\t\tEnd Site\n\t\t{\n\t\t\tOFFSET 0 5 0\n\t\t}\n",
                                     "\t\tEnd Site\n\t\t{\n\t\t\tOFFSET 0 5 0\n\t\t}\n\t\tCHANNELS 3 Zrotation Xrotation Yrotation\n")),
               BvhErrorCode::DefinitionAfterChild, 13, 3);
}

TEST(BvhErrors, ExpectedNumberInOffset) {
  expect_error(read_error(small_with("OFFSET 0 10 0", "OFFSET 0 1O 0")), BvhErrorCode::ExpectedNumber, 8, 12);
  expect_error(read_error(small_with("OFFSET 0 10 0", "OFFSET 0 10")), BvhErrorCode::ExpectedNumber, 9, 3);
  expect_error(read_error(small_with("OFFSET 0 10 0", "OFFSET 0 0x1p3 0")), BvhErrorCode::ExpectedNumber, 8, 12);
}

TEST(BvhErrors, NonFiniteNumbers) {
  expect_error(read_error(small_with("OFFSET 0 10 0", "OFFSET 0 nan 0")), BvhErrorCode::NonFiniteNumber, 8, 12);
  const BvhError in_row = read_error(small_with("4 5 6 0", "4 5 inf 0"));
  expect_error(in_row, BvhErrorCode::NonFiniteNumber, 20, 5);
  EXPECT_EQ(in_row.channel, "Hips.Zposition");
  expect_error(read_error(small_with("4 5 6 0", "4 5 1e999 0")), BvhErrorCode::NonFiniteNumber, 20, 5);
  expect_error(read_error(small_with("4 5 6 0", "4 5 -NaN 0")), BvhErrorCode::NonFiniteNumber, 20, 5);
}

TEST(BvhErrors, InvalidChannelCount) {
  expect_error(read_error(small_with("CHANNELS 3 Z", "CHANNELS 7 Z")), BvhErrorCode::InvalidChannelCount, 9, 12);
  expect_error(read_error(small_with("CHANNELS 3 Z", "CHANNELS -1 Z")), BvhErrorCode::InvalidChannelCount, 9, 12);
  expect_error(read_error(small_with("CHANNELS 3 Z", "CHANNELS 3.0 Z")), BvhErrorCode::InvalidChannelCount, 9, 12);
}

TEST(BvhErrors, ChannelCountMismatch) {
  expect_error(read_error(small_with("CHANNELS 3 Zrotation Xrotation Yrotation", "CHANNELS 3 Zrotation Xrotation")),
               BvhErrorCode::ChannelCountMismatch, 9, 12);
  expect_error(read_error(small_with("CHANNELS 3 Zrotation Xrotation Yrotation", "CHANNELS 2 Zrotation Xrotation Yrotation")),
               BvhErrorCode::ChannelCountMismatch, 9, 34);
}

TEST(BvhErrors, UnknownChannel) {
  expect_error(read_error(small_with("Xrotation Yrotation\n\t\tEnd", "Xrotation Wrotation\n\t\tEnd")),
               BvhErrorCode::UnknownChannel, 9, 34);
}

TEST(BvhErrors, DuplicateChannel) {
  expect_error(read_error(small_with("Xrotation Yrotation\n\t\tEnd", "Xrotation Xrotation\n\t\tEnd")),
               BvhErrorCode::DuplicateChannel, 9, 34);
}

TEST(BvhErrors, InvalidEndSite) {
  expect_error(read_error(small_with("\t\t\tOFFSET 0 5 0\n", "\t\t\tOFFSET 0 5 0\n\t\t\tCHANNELS 0\n")), BvhErrorCode::InvalidEndSite, 13, 4);
  expect_error(read_error(small_with("\t\t\tOFFSET 0 5 0\n", "\t\t\tOFFSET 0 5 0\n\t\t\tJOINT x\n")), BvhErrorCode::InvalidEndSite, 13, 4);
}

TEST(BvhErrors, UnexpectedToken) {
  expect_error(read_error(small_with("\t\tOFFSET 0 10 0", "\t\tOFSET 0 10 0")), BvhErrorCode::UnexpectedToken, 8, 3);
  expect_error(read_error(small_with("}\nMOTION", "}\nJUNK\nMOTION")), BvhErrorCode::UnexpectedToken, 16, 1);
  expect_error(read_error(small_with("End Site", "End Sight")), BvhErrorCode::UnexpectedToken, 10, 7);
  expect_error(read_error(small_with("Frame Time: 0.04\n", "Frame Time: 0.04 12\n")), BvhErrorCode::UnexpectedToken, 18, 18);
}

TEST(BvhErrors, NestingTooDeep) {
  BvhLimits limits;
  limits.max_depth = 2;
  expect_error(read_error(kSmallClip, limits), BvhErrorCode::NestingTooDeep, 10, 3);
}

TEST(BvhErrors, DeepNestingNeedsNoStack) {
  // 100000 nested joints: past the default depth limit, an error, not a stack overflow.
  std::string text = "HIERARCHY\nROOT r\n{\nOFFSET 0 0 0\n";
  for (int i = 0; i < 100000; ++i) text += "JOINT j\n{\nOFFSET 0 0 0\n";
  const BvhError error = read_error(text);
  EXPECT_EQ(error.code, BvhErrorCode::NestingTooDeep);
  EXPECT_EQ(error.line, 5 + 3 * (BvhLimits{}.max_depth - 1));
}

TEST(BvhErrors, TooManyJoints) {
  BvhLimits limits;
  limits.max_joints = 2;
  expect_error(read_error(kSmallClip, limits), BvhErrorCode::TooManyJoints, 10, 3);
}

TEST(BvhErrors, InputTooLarge) {
  BvhLimits limits;
  limits.max_input_bytes = 100;
  EXPECT_EQ(read_error(kSmallClip, limits).code, BvhErrorCode::InputTooLarge);
}

TEST(BvhErrors, MissingMotion) {
  expect_error(read_error(kSmallClip.substr(0, kSmallClip.find("MOTION"))), BvhErrorCode::MissingMotion, 16, 1);
}

TEST(BvhErrors, MissingFrameCount) {
  expect_error(read_error(small_with("Frames: 2", "Frame: 2")), BvhErrorCode::MissingFrameCount, 17, 1);
  expect_error(read_error(small_with("Frames: 2", "Frames 2")), BvhErrorCode::MissingFrameCount, 17, 1);
}

TEST(BvhErrors, InvalidFrameCount) {
  expect_error(read_error(small_with("Frames: 2", "Frames: -2")), BvhErrorCode::InvalidFrameCount, 17, 9);
  expect_error(read_error(small_with("Frames: 2", "Frames: 2.5")), BvhErrorCode::InvalidFrameCount, 17, 9);
  expect_error(read_error(small_with("Frames: 2", "Frames: 99999999999999999999")), BvhErrorCode::InvalidFrameCount, 17, 9);
  expect_error(read_error(small_with("Frames: 2", "Frames:x")), BvhErrorCode::InvalidFrameCount, 17, 8);
}

TEST(BvhErrors, MissingFrameTime) {
  expect_error(read_error(small_with("Frame Time: 0.04", "FrameTime: 0.04")), BvhErrorCode::MissingFrameTime, 18, 1);
  expect_error(read_error(small_with("Frame Time: 0.04", "Frame Rate: 0.04")), BvhErrorCode::MissingFrameTime, 18, 7);
}

TEST(BvhErrors, InvalidFrameTime) {
  expect_error(read_error(small_with("Frame Time: 0.04", "Frame Time: 0")), BvhErrorCode::InvalidFrameTime, 18, 13);
  expect_error(read_error(small_with("Frame Time: 0.04", "Frame Time: -0.04")), BvhErrorCode::InvalidFrameTime, 18, 13);
  expect_error(read_error(small_with("Frame Time: 0.04", "Frame Time: nan")), BvhErrorCode::InvalidFrameTime, 18, 13);
  expect_error(read_error(small_with("Frame Time: 0.04", "Frame Time: fast")), BvhErrorCode::InvalidFrameTime, 18, 13);
}

TEST(BvhErrors, MotionTooLargeFromTheHeaderOrTheRows) {
  BvhLimits limits;
  limits.max_motion_values = 10;
  expect_error(read_error(kSmallClip, limits), BvhErrorCode::MotionTooLarge, 17);
}

TEST(BvhErrors, HugeFrameCountsAreRefusedOrNotBelieved) {
  // 100 million frames is past the stated frame limit (BvhLimits::max_frames, 10 million):
  // refused from the header (frames x channels past its limit: test_limits, motion_too_large.bvh).
  expect_error(read_error(small_with("Frames: 2", "Frames: 100000000")), BvhErrorCode::InvalidFrameCount, 17);
  // 9 million x 9 is within both limits, but the file has 2 rows: memory is sized from what the
  // bytes can hold, not from the header (which would ask for 650 MB), and the shortfall is an error.
  expect_error(read_error(small_with("Frames: 2", "Frames: 9000000")), BvhErrorCode::TooFewFrames, 21, 1);
}

TEST(BvhErrors, RowTooShort) {
  const BvhError error = read_error(small_with("4 5 6 0 0 0 0 0 0", "4 5 6 0 0 0 0 0"));
  expect_error(error, BvhErrorCode::RowTooShort, 20, 16);
  EXPECT_EQ(error.frame, 1);
  EXPECT_EQ(error.channel, "Chest.Yrotation");
  std::string truncated(kSmallClip.substr(0, kSmallClip.size() - 4));
  expect_error(read_error(truncated), BvhErrorCode::RowTooShort, 20, 15);
}

TEST(BvhErrors, RowTooLong) {
  const BvhError error = read_error(small_with("4 5 6 0 0 0 0 0 0", "4 5 6 0 0 0 0 0 0 7"));
  expect_error(error, BvhErrorCode::RowTooLong, 20, 19);
  EXPECT_EQ(error.frame, 1);
}

TEST(BvhErrors, TooFewFrames) {
  expect_error(read_error(small_with("Frames: 2", "Frames: 3")), BvhErrorCode::TooFewFrames, 21, 1);
}

TEST(BvhErrors, FileUnreadable) {
  const BvhReadResult missing = read_bvh_file("/nonexistent/folder/clip.bvh");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error->code, BvhErrorCode::FileUnreadable);
  EXPECT_EQ(missing.error->file, "/nonexistent/folder/clip.bvh");
  const BvhReadResult folder = read_bvh_file(std::filesystem::temp_directory_path());
  ASSERT_FALSE(folder.ok());
  EXPECT_EQ(folder.error->code, BvhErrorCode::FileUnreadable);
}

}  // namespace
}  // namespace keyscope::motion
