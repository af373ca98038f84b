// The writer's round trip on the real clips, the extraction input built from a clip, the units
// guess and T-pose detection, and the atomic file writer.
#include <gtest/gtest.h>

#include <fast_float/fast_float.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "bvh_test_util.hpp"
#include "keyscope/io/atomic_file.hpp"
#include "keyscope/motion/bvh_writer.hpp"
#include "keyscope/motion/clip_analysis.hpp"

namespace keyscope::motion {
namespace {

using testing::expect_same_skeleton;

std::string cmu_path(const std::string& name) { return std::string(KEYSCOPE_CMU_DIR) + "/" + name; }

std::string file_text(const std::filesystem::path& path) {
  std::ifstream file(path, std::ios::binary);
  std::ostringstream bytes;
  bytes << file.rdbuf();
  return bytes.str();
}

Clip read_cmu(const std::string& name) {
  BvhReadResult result = read_bvh_file(cmu_path(name));
  EXPECT_TRUE(result.ok()) << (result.error ? result.error->to_string() : "");
  return result.ok() ? std::move(*result.clip) : Clip{};
}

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

// The reader's own decimal fast path must give the same doubles as fast_float on every value
// of the real files (the round trip above would not notice if both sides agreed on a wrong one).
TEST_P(CmuRoundTrip, ReaderValuesEqualFastFloatOnEveryToken) {
  const std::string text = file_text(cmu_path(GetParam()));
  const Clip clip = read_cmu(GetParam());
  std::size_t at = text.find("Frame Time:");
  at = text.find('\n', at) + 1;
  std::size_t index = 0;
  const char* cursor = text.data() + at;
  const char* end = text.data() + text.size();
  while (cursor < end && index < clip.values.size()) {
    while (cursor < end && std::isspace(static_cast<unsigned char>(*cursor))) ++cursor;
    if (cursor == end) break;
    double expected = 0;
    const auto parsed = fast_float::from_chars(cursor, end, expected);
    ASSERT_EQ(parsed.ec, std::errc());
    ASSERT_EQ(clip.values[index], expected) << "value " << index << ": " << std::string(cursor, parsed.ptr);
    ASSERT_EQ(std::signbit(clip.values[index]), std::signbit(expected));
    cursor = parsed.ptr;
    ++index;
  }
  EXPECT_EQ(index, clip.values.size());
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

TEST(ClipAnalysis, UnitsGuessOnTheRealClips) {
  const UnitsGuess cmu = guess_units(read_cmu("01_01.bvh"));
  EXPECT_EQ(cmu.unit, LengthUnit::CmuUnits);
  EXPECT_NEAR(cmu.skeleton_height, 26.07, 0.01);  // the T-pose's arm span, in 1/0.45 inch
  EXPECT_NEAR(cmu.height_in_meters, 1.47, 0.01);
  const UnitsGuess boxing = guess_units(read_cmu("Boxing_Toes.bvh"));
  EXPECT_EQ(boxing.unit, LengthUnit::Centimeters);
  EXPECT_NEAR(boxing.height_in_meters, 1.73, 0.01);
}

TEST(ClipAnalysis, UnitsGuessOnScaledSkeletons) {
  const auto skeleton_of_height = [](double height) {
    return testing::read_ok("HIERARCHY\nROOT r\n{\n  OFFSET 0 0 0\n  CHANNELS 0\n  End Site\n  {\n    OFFSET 0 " +
                            std::to_string(height) + " 0\n  }\n}\nMOTION\nFrames: 0\nFrame Time: 0.1\n");
  };
  EXPECT_EQ(guess_units(skeleton_of_height(1.8)).unit, LengthUnit::Meters);
  EXPECT_EQ(guess_units(skeleton_of_height(180)).unit, LengthUnit::Centimeters);
  EXPECT_EQ(guess_units(skeleton_of_height(1750)).unit, LengthUnit::Millimeters);
  EXPECT_EQ(guess_units(skeleton_of_height(68)).unit, LengthUnit::Inches);
  EXPECT_EQ(guess_units(skeleton_of_height(30)).unit, LengthUnit::CmuUnits);
  EXPECT_DOUBLE_EQ(guess_units(skeleton_of_height(30)).skeleton_height, 30.0);
}

TEST(ClipAnalysis, CgspeedTPoseFrame) {
  EXPECT_TRUE(first_frame_is_tpose(read_cmu("01_01.bvh")));
  EXPECT_TRUE(first_frame_is_tpose(read_cmu("01_03.bvh")));
  EXPECT_FALSE(first_frame_is_tpose(read_cmu("Boxing_Toes.bvh")));
  // The same clip without its first frame has no T-pose.
  Clip clip = read_cmu("01_01.bvh");
  clip.values.erase(clip.values.begin(), clip.values.begin() + clip.channel_count);
  --clip.frame_count;
  EXPECT_FALSE(first_frame_is_tpose(clip));
}

class AtomicFile : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = std::filesystem::path(KEYSCOPE_BINARY_DIR) / "test_atomic_file" /
              ::testing::UnitTest::GetInstance()->current_test_info()->name();
    std::filesystem::remove_all(folder_);
    std::filesystem::create_directories(folder_);
  }
  std::size_t entries() const {
    return static_cast<std::size_t>(std::distance(std::filesystem::directory_iterator(folder_), {}));
  }
  std::filesystem::path folder_;
};

TEST_F(AtomicFile, CreatesAndReplacesWithNoTemporaryLeft) {
  const std::filesystem::path path = folder_ / "out.bvh";
  io::write_file_atomic(path, "first");
  EXPECT_EQ(file_text(path), "first");
  io::write_file_atomic(path, "second, longer");
  EXPECT_EQ(file_text(path), "second, longer");
  EXPECT_EQ(entries(), 1u);
}

TEST_F(AtomicFile, FailureNamesThePathAndLeavesTheOldFile) {
  const std::filesystem::path missing_folder = folder_ / "no" / "such" / "out.json";
  try {
    io::write_file_atomic(missing_folder, "x");
    FAIL() << "no error";
  } catch (const io::FileWriteError& error) {
    EXPECT_EQ(error.path(), missing_folder);
    EXPECT_NE(std::string(error.what()).find(missing_folder.string()), std::string::npos);
  }
  // A folder in the way of the rename: the write fails and nothing is left behind.
  std::filesystem::create_directories(folder_ / "taken");
  std::filesystem::create_directories(folder_ / "taken" / "inside");
  EXPECT_THROW(io::write_file_atomic(folder_ / "taken", "x"), io::FileWriteError);
  EXPECT_TRUE(std::filesystem::is_directory(folder_ / "taken"));
  EXPECT_EQ(entries(), 1u);
}

TEST_F(AtomicFile, WriteBvhFileReadsBack) {
  const Clip clip = testing::read_ok(testing::kSmallClip);
  write_bvh_file(folder_ / "clip.bvh", clip);
  const BvhReadResult again = read_bvh_file(folder_ / "clip.bvh");
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(again.clip->values, clip.values);
  const std::vector<int> frames{1};
  write_bvh_file(folder_ / "clip.bvh", clip, frames);
  EXPECT_EQ(read_bvh_file(folder_ / "clip.bvh").clip->frame_count, 1);
}

}  // namespace
}  // namespace keyscope::motion
