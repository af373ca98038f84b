// The reader's stated limits (keyscope/motion/bvh_limits.hpp): at each limit a file reads, one
// past it is the limit's own error at the right line, for the default limits and for lowered
// ones. Large inputs are built in memory, never kept in the corpus.

#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "keyscope/motion/bvh_limits.hpp"
#include "keyscope/motion/bvh_reader.hpp"
#include "keyscope/motion/bvh_writer.hpp"

namespace keyscope::motion {
namespace {

// HIERARCHY + a chain of `joints` nested joints with 3 channels each, the last with an End Site,
// and `frames` rows of zeros. The k-th joint (0-based) sits on line 2 + 4k.
std::string chain(int joints, int frames = 1) {
  std::string text = "HIERARCHY\n";
  for (int j = 0; j < joints; ++j) {
    text += (j == 0 ? "ROOT J0\n" : "JOINT J" + std::to_string(j) + "\n");
    text += "{\nOFFSET 0 1 0\nCHANNELS 3 Zrotation Xrotation Yrotation\n";
  }
  text += "End Site\n{\nOFFSET 0 1 0\n}\n";
  for (int j = 0; j < joints; ++j) text += "}\n";
  text += "MOTION\nFrames: " + std::to_string(frames) + "\nFrame Time: 0.01\n";
  std::string row;
  for (int c = 0; c < 3 * joints; ++c) row += c ? " 0" : "0";
  for (int f = 0; f < frames; ++f) text += row + "\n";
  return text;
}

// A root with `children` childless joints (no channels, no end sites): 1 + children joints.
// Child k (0-based) sits on line 6 + 4k.
std::string flat(int children) {
  std::string text = "HIERARCHY\nROOT Hips\n{\nOFFSET 0 0 0\nCHANNELS 1 Yrotation\n";
  for (int k = 0; k < children; ++k) {
    text += "JOINT C" + std::to_string(k) + "\n{\nOFFSET 1 0 0\n}\n";
  }
  text += "}\nMOTION\nFrames: 1\nFrame Time: 0.01\n0\n";
  return text;
}

void expect_error(const BvhReadResult& result, BvhErrorCode code, int line) {
  ASSERT_TRUE(result.error.has_value()) << "read fine";
  EXPECT_EQ(error_code_name(result.error->code), error_code_name(code)) << result.error->to_string();
  EXPECT_EQ(result.error->line, line) << result.error->to_string();
  EXPECT_FALSE(result.error->message.empty());
}

// Depth counts the open blocks, End Sites included: max_depth nested levels read.
TEST(Limits, DepthAtTheLimitReadsOnePastIsNestingTooDeep) {
  const BvhLimits defaults;
  const int joints_at_limit = defaults.max_depth - 1;  // + the End Site = max_depth levels
  const BvhReadResult at = read_bvh(chain(joints_at_limit), "at");
  ASSERT_TRUE(at.ok()) << at.error->to_string();
  EXPECT_EQ(at.clip->joint_count(), joints_at_limit);
  // One more joint: the End Site is the level too many (it sits right after the last joint).
  expect_error(read_bvh(chain(joints_at_limit + 1), "past"), BvhErrorCode::NestingTooDeep,
               2 + 4 * (joints_at_limit + 1));

  BvhLimits low;
  low.max_depth = 4;
  ASSERT_TRUE(read_bvh(chain(3), "low", low).ok());
  expect_error(read_bvh(chain(5), "low", low), BvhErrorCode::NestingTooDeep, 2 + 4 * 4);
}

// max_joints counts joints and end sites.
TEST(Limits, JointsAtTheLimitReadOnePastIsTooManyJoints) {
  const BvhLimits defaults;
  const BvhReadResult at = read_bvh(flat(defaults.max_joints - 1), "at");
  ASSERT_TRUE(at.ok()) << at.error->to_string();
  EXPECT_EQ(at.clip->joint_count(), defaults.max_joints);
  expect_error(read_bvh(flat(defaults.max_joints), "past"), BvhErrorCode::TooManyJoints,
               6 + 4 * (defaults.max_joints - 1));

  BvhLimits low;
  low.max_joints = 10;
  ASSERT_TRUE(read_bvh(flat(9), "low", low).ok());
  expect_error(read_bvh(flat(10), "low", low), BvhErrorCode::TooManyJoints, 6 + 4 * 9);
  // End sites count too: a chain of 4 joints + End Site is 5.
  low.max_joints = 5;
  ASSERT_TRUE(read_bvh(chain(4), "low", low).ok());
  low.max_joints = 4;
  expect_error(read_bvh(chain(4), "low", low), BvhErrorCode::TooManyJoints, 2 + 4 * 4);
}

TEST(Limits, SixChannelsPerJointReadSevenIsInvalidChannelCount) {
  ASSERT_EQ(kMaxChannelsPerJoint, 6);
  const std::string six =
      "HIERARCHY\nROOT Hips\n{\nOFFSET 0 0 0\n"
      "CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
      "End Site\n{\nOFFSET 0 1 0\n}\n}\nMOTION\nFrames: 1\nFrame Time: 0.01\n1 2 3 4 5 6\n";
  const BvhReadResult at = read_bvh(six, "six");
  ASSERT_TRUE(at.ok()) << at.error->to_string();
  EXPECT_EQ(at.clip->channel_count, 6);
  std::string seven = six;
  seven.replace(seven.find("CHANNELS 6"), 10, "CHANNELS 7");
  seven.replace(seven.find("Yrotation\n"), 10, "Yrotation Xrotation\n");
  seven.replace(seven.find("1 2 3 4 5 6"), 11, "1 2 3 4 5 6 7");
  expect_error(read_bvh(seven, "seven"), BvhErrorCode::InvalidChannelCount, 5);
}

TEST(Limits, NameAtTheLimitReadsOneByteMoreIsNameTooLong) {
  const BvhLimits defaults;
  auto with_name = [](std::size_t length) {
    return "HIERARCHY\nROOT " + std::string(length, 'n') +
           "\n{\nOFFSET 0 0 0\nCHANNELS 1 Xrotation\n}\nMOTION\nFrames: 1\nFrame Time: 0.01\n5\n";
  };
  const BvhReadResult at = read_bvh(with_name(defaults.max_name_length), "at");
  ASSERT_TRUE(at.ok()) << at.error->to_string();
  EXPECT_EQ(at.clip->joints[0].name.size(), defaults.max_name_length);
  expect_error(read_bvh(with_name(defaults.max_name_length + 1), "past"), BvhErrorCode::NameTooLong, 2);

  BvhLimits low;
  low.max_name_length = 8;
  ASSERT_TRUE(read_bvh(with_name(8), "low", low).ok());
  expect_error(read_bvh(with_name(9), "low", low), BvhErrorCode::NameTooLong, 2);
}

TEST(Limits, InputBytesAtTheLimitReadOneMoreIsInputTooLarge) {
  const std::string text = chain(2);
  BvhLimits limits;
  limits.max_input_bytes = text.size();
  ASSERT_TRUE(read_bvh(text, "at", limits).ok());
  limits.max_input_bytes = text.size() - 1;
  const BvhReadResult past = read_bvh(text, "past", limits);
  ASSERT_TRUE(past.error.has_value());
  EXPECT_EQ(past.error->code, BvhErrorCode::InputTooLarge);
  EXPECT_NE(past.error->message.find(std::to_string(text.size())), std::string::npos)
      << past.error->message;
}

TEST(Limits, FileLargerThanTheLimitIsRefusedBeforeReading) {
  BvhLimits limits;
  limits.max_input_bytes = 16;
  const auto path = std::filesystem::path(KEYSCOPE_SOURCE_DIR) / "tests/corpus/valid/cmu_style_zyx.bvh";
  const BvhReadResult result = read_bvh_file(path, limits);
  ASSERT_TRUE(result.error.has_value());
  EXPECT_EQ(result.error->code, BvhErrorCode::InputTooLarge);
  EXPECT_EQ(result.error->file, path.string());
}

// Frames: up to max_frames is a count (too few rows then), one more is InvalidFrameCount.
TEST(Limits, FrameCountAtTheLimitIsACountOnePastIsInvalid) {
  const BvhLimits defaults;
  auto with_frames = [](std::int64_t frames) {
    return "HIERARCHY\nROOT Hips\n{\nOFFSET 0 0 0\nCHANNELS 1 Xrotation\n}\nMOTION\nFrames: " +
           std::to_string(frames) + "\nFrame Time: 0.01\n5\n6\n";
  };
  ASSERT_LE(defaults.max_frames, defaults.max_motion_values);  // one channel: only Frames: counts
  const BvhReadResult at = read_bvh(with_frames(defaults.max_frames), "at");
  ASSERT_TRUE(at.error.has_value());
  EXPECT_EQ(at.error->code, BvhErrorCode::TooFewFrames) << at.error->to_string();
  expect_error(read_bvh(with_frames(defaults.max_frames + 1), "past"),
               BvhErrorCode::InvalidFrameCount, 8);
  BvhLimits low;
  low.max_frames = 2;
  ASSERT_TRUE(read_bvh(with_frames(2), "low", low).ok());
  expect_error(read_bvh(with_frames(3), "low", low), BvhErrorCode::InvalidFrameCount, 8);
}

// frames x channels beyond max_motion_values: MotionTooLarge, from the header or from the rows.
TEST(Limits, MotionValuesAtTheLimitReadOnePastIsMotionTooLarge) {
  BvhLimits limits;
  limits.max_motion_values = 3 * 4;  // chain(1) has 3 channels: 4 frames fit
  ASSERT_TRUE(read_bvh(chain(1, 4), "at", limits).ok());
  const BvhReadResult past = read_bvh(chain(1, 5), "past", limits);
  ASSERT_TRUE(past.error.has_value());
  EXPECT_EQ(past.error->code, BvhErrorCode::MotionTooLarge) << past.error->to_string();
  // The default: 2^28 values; a header asking for more is refused before any row is read.
  const BvhLimits defaults;
  std::string text = chain(10, 1);  // 30 channels: one value past the limit within max_frames
  const std::int64_t frames = defaults.max_motion_values / 30 + 1;
  ASSERT_LE(frames, defaults.max_frames);
  text.replace(text.find("Frames: 1"), 9, "Frames: " + std::to_string(frames));
  const BvhReadResult header = read_bvh(text, "header");
  ASSERT_TRUE(header.error.has_value());
  EXPECT_EQ(header.error->code, BvhErrorCode::MotionTooLarge) << header.error->to_string();
  EXPECT_GE(header.error->column, 1);
}

// A clip without channels may have max_frames frames from a tiny file; writing it must stay
// tiny too (rows of nothing are not written) and read back with the same frame count.
TEST(Limits, ClipWithoutChannelsWritesNoRows) {
  const BvhLimits defaults;
  const std::string text = "HIERARCHY\nROOT Hips\n{\nOFFSET 0 0 0\nCHANNELS 0\n}\nMOTION\nFrames: " +
                           std::to_string(defaults.max_frames) + "\nFrame Time: 0.01\n";
  const BvhReadResult read = read_bvh(text, "empty-rows");
  ASSERT_TRUE(read.ok()) << read.error->to_string();
  EXPECT_EQ(read.clip->frame_count, defaults.max_frames);
  EXPECT_TRUE(read.clip->values.empty());
  const std::string written = write_bvh(*read.clip);
  EXPECT_LT(written.size(), 256u);
  const BvhReadResult again = read_bvh(written, "written");
  ASSERT_TRUE(again.ok()) << again.error->to_string();
  EXPECT_EQ(again.clip->frame_count, defaults.max_frames);
  const std::vector<int> frames = {0, 5, 5};
  const BvhReadResult chosen = read_bvh(write_bvh(*read.clip, frames), "chosen");
  ASSERT_TRUE(chosen.ok());
  EXPECT_EQ(chosen.clip->frame_count, 3);
}

}  // namespace
}  // namespace keyscope::motion
