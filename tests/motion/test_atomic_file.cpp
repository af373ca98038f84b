// The atomic file writer every output goes through (keyscope/io/atomic_file.hpp), and the BVH
// writer's file form on it.
#include <gtest/gtest.h>

#include <filesystem>
#include <iterator>
#include <string>
#include <vector>

#include "bvh_test_util.hpp"
#include "keyscope/io/atomic_file.hpp"
#include "keyscope/motion/bvh_writer.hpp"

namespace keyscope::motion {
namespace {

using testing::file_text;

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
