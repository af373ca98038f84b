// The golden helper: a missing golden is reported as such, a mismatch writes a diff, update
// mode writes the golden.
#include <gtest/gtest.h>

#include <algorithm>

#include "golden.hpp"

namespace keyscope::test {
namespace {

std::filesystem::path scratch(const std::string& name) {
  const auto dir = std::filesystem::path(KEYSCOPE_BINARY_DIR) / "test_scratch" / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

render::Image square(std::uint8_t value) {
  render::Image image(12, 12);
  std::fill(image.rgba.begin(), image.rgba.end(), value);
  return image;
}

TEST(GoldenHelper, MissingGoldenIsReportedAsMissing) {
  const auto dir = scratch("golden_missing");
  const auto result = matches_golden_in(dir / "golden", dir / "out", square(9), "absent", {0, 0.0}, false);
  ASSERT_FALSE(result);
  EXPECT_NE(std::string(result.message()).find("golden missing"), std::string::npos) << result.message();
  EXPECT_NE(std::string(result.message()).find("KEYSCOPE_UPDATE_GOLDENS=1"), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "absent.png"));  // the picture to look at
}

TEST(GoldenHelper, UpdateWritesTheGoldenThenItMatches) {
  const auto dir = scratch("golden_update");
  EXPECT_TRUE(matches_golden_in(dir / "golden", dir / "out", square(40), "pic", {0, 0.0}, true));
  EXPECT_TRUE(std::filesystem::exists(dir / "golden" / "pic.png"));
  EXPECT_TRUE(matches_golden_in(dir / "golden", dir / "out", square(40), "pic", {0, 0.0}, false));
}

TEST(GoldenHelper, MismatchFailsAndWritesADiff) {
  const auto dir = scratch("golden_mismatch");
  ASSERT_TRUE(matches_golden_in(dir / "golden", dir / "out", square(40), "pic", {0, 0.0}, true));
  render::Image changed = square(40);
  changed.pixel(3, 3)[0] = 200;
  const auto result = matches_golden_in(dir / "golden", dir / "out", changed, "pic", {2, 0.0}, false);
  ASSERT_FALSE(result);
  EXPECT_NE(std::string(result.message()).find("1 of 144"), std::string::npos) << result.message();
  ASSERT_TRUE(std::filesystem::exists(dir / "out" / "pic.diff.png"));
  EXPECT_GE(render::read_png(dir / "out" / "pic.diff.png").pixel(3, 3)[0], 200);
  // Within its tolerance the same picture passes, and the stale diff is removed.
  EXPECT_TRUE(matches_golden_in(dir / "golden", dir / "out", changed, "pic", {2, 0.01}, false));
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / "pic.diff.png"));
}

TEST(GoldenHelper, SizeChangeFails) {
  const auto dir = scratch("golden_size");
  ASSERT_TRUE(matches_golden_in(dir / "golden", dir / "out", square(1), "pic", {0, 0.0}, true));
  const auto result = matches_golden_in(dir / "golden", dir / "out", render::Image(5, 5), "pic", {255, 1.0}, false);
  EXPECT_FALSE(result);
  EXPECT_NE(std::string(result.message()).find("size differs"), std::string::npos) << result.message();
}

TEST(GoldenHelper, RejectsNamesThatAreNotPlainFileNames) {
  const auto dir = scratch("golden_names");
  EXPECT_FALSE(matches_golden_in(dir, dir, square(1), "../escape", {0, 0.0}, true));
  EXPECT_FALSE(matches_golden_in(dir, dir, square(1), "", {0, 0.0}, true));
  EXPECT_FALSE(std::filesystem::exists(dir.parent_path() / "escape.png"));
}

TEST(GoldenHelper, GoldensLiveInTheSourceTree) {
  EXPECT_EQ(golden_dir(), std::filesystem::path(KEYSCOPE_SOURCE_DIR) / "tests" / "golden");
}

}  // namespace
}  // namespace keyscope::test
