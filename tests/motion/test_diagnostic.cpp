// The reader's diagnostics (keyscope/motion/diagnostic.hpp): a name per code, and the one line a
// message is printed as, with and without its parts.
#include <gtest/gtest.h>

#include <set>
#include <string_view>

#include "keyscope/motion/diagnostic.hpp"

namespace keyscope::motion {
namespace {

TEST(BvhErrors, EveryCodeHasItsOwnName) {
  std::set<std::string_view> names;
  for (int code = 0; code <= static_cast<int>(BvhErrorCode::TooFewFrames); ++code)
    EXPECT_TRUE(names.insert(error_code_name(static_cast<BvhErrorCode>(code))).second) << code;
  EXPECT_EQ(names.count("unknown"), 0u);
}

TEST(Diagnostic, EveryWarningHasItsOwnName) {
  std::set<std::string_view> names;
  for (int code = 0; code <= static_cast<int>(BvhWarningCode::MultipleRoots); ++code)
    EXPECT_TRUE(names.insert(warning_code_name(static_cast<BvhWarningCode>(code))).second) << code;
  EXPECT_EQ(names.count("unknown"), 0u);
  EXPECT_EQ(warning_code_name(BvhWarningCode::ExtraFrames), "extra_frames");
}

TEST(Diagnostic, OneLineWithLocationSeverityFrameAndChannel) {
  Diagnostic diagnostic;
  diagnostic.file = "01_03.bvh";
  diagnostic.line = 1390;
  diagnostic.column = 412;
  diagnostic.frame = 1203;
  diagnostic.channel = "LeftForeArm.Zrotation";
  diagnostic.message = "expected a number, found \"0.0-7.5\"";
  EXPECT_EQ(diagnostic.to_string(),
            "01_03.bvh:1390:412: frame 1203, LeftForeArm.Zrotation: expected a number, found \"0.0-7.5\"");
  EXPECT_EQ(diagnostic.to_string("error"),
            "01_03.bvh:1390:412: error: frame 1203, LeftForeArm.Zrotation: expected a number, found \"0.0-7.5\"");
}

TEST(Diagnostic, PartsThatAreNotKnownAreLeftOut) {
  Diagnostic diagnostic;
  diagnostic.file = "clip.bvh";
  diagnostic.message = "cannot read the file: no such file";
  EXPECT_EQ(diagnostic.to_string("error"), "clip.bvh: error: cannot read the file: no such file");
  diagnostic.line = 7;  // a line without a column
  EXPECT_EQ(diagnostic.to_string(), "clip.bvh:7: cannot read the file: no such file");
  diagnostic.frame = 0;  // frame 0 is a frame
  EXPECT_EQ(diagnostic.to_string(), "clip.bvh:7: frame 0, cannot read the file: no such file");
}

}  // namespace
}  // namespace keyscope::motion
