// Nothing lost: keyscope::io::write_file_atomic (every JSON, CSV, BVH and PNG output goes
// through it) leaves the old file, or none, when a write fails, and never a temporary behind.
// Failures are real ones: a missing folder, a folder that is a file, a target that is a folder,
// a read-only folder (as root: written from a child dropped to nobody), and a write cut short by
// RLIMIT_FSIZE (EFBIG, works as root too), which is what a full disk looks like to the writer.

#include <gtest/gtest.h>
#include <grp.h>
#include <pwd.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <filesystem>
#include <string>
#include <vector>

#include "corpus.hpp"
#include "keyscope/io/atomic_file.hpp"
#include "keyscope/motion/bvh_reader.hpp"
#include "keyscope/motion/bvh_writer.hpp"

namespace keyscope::io {
namespace {

namespace fs = std::filesystem;

// A fresh, empty folder per test under the build tree, removed afterwards.
class NothingLost : public testing::Test {
 protected:
  void SetUp() override {
    const auto* info = testing::UnitTest::GetInstance()->current_test_info();
    folder_ = fs::path(KEYSCOPE_BINARY_DIR) / "nothing_lost" / info->name();
    fs::remove_all(folder_);
    fs::create_directories(folder_);
  }
  void TearDown() override {
    fs::permissions(folder_, fs::perms::owner_all, fs::perm_options::add);
    fs::remove_all(folder_);
  }
  // Every entry of the folder, by name: what a failed write may have left.
  std::vector<std::string> entries() const {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(folder_)) {
      names.push_back(entry.path().filename().string());
    }
    std::sort(names.begin(), names.end());
    return names;
  }
  fs::path folder_;
};

// Caps the size of any file this process writes; restores the old cap when it goes.
class FileSizeCap {
 public:
  explicit FileSizeCap(rlim_t bytes) {
    getrlimit(RLIMIT_FSIZE, &old_);
    old_handler_ = std::signal(SIGXFSZ, SIG_IGN);  // write() then fails with EFBIG
    rlimit cap = old_;
    cap.rlim_cur = bytes;
    setrlimit(RLIMIT_FSIZE, &cap);
  }
  ~FileSizeCap() {
    setrlimit(RLIMIT_FSIZE, &old_);
    std::signal(SIGXFSZ, old_handler_);
  }

 private:
  rlimit old_{};
  void (*old_handler_)(int) = nullptr;
};

TEST_F(NothingLost, WritesNewFileWithExactBytesAndNoTemporary) {
  const auto target = folder_ / "out.json";
  const std::string bytes = std::string("{\"keys\": [0, 5, 9]}\n") + '\0' + "binary tail";
  write_file_atomic(target, bytes);
  EXPECT_EQ(corpus::read_bytes(target), bytes);
  EXPECT_EQ(entries(), std::vector<std::string>{"out.json"});
}

TEST_F(NothingLost, ReplacesOldFileAndKeepsItsMode) {
  const auto target = folder_ / "keys.csv";
  write_file_atomic(target, "old\n");
  fs::permissions(target, fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
  write_file_atomic(target, "new content\n");
  EXPECT_EQ(corpus::read_bytes(target), "new content\n");
  EXPECT_EQ(fs::status(target).permissions() & fs::perms::all,
            fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
  EXPECT_EQ(entries(), std::vector<std::string>{"keys.csv"});
}

TEST_F(NothingLost, MissingFolderThrowsNamingThePathAndCreatesNothing) {
  const auto target = folder_ / "no" / "such" / "folder" / "out.bvh";
  try {
    write_file_atomic(target, "data");
    FAIL() << "wrote into a folder that does not exist";
  } catch (const FileWriteError& error) {
    EXPECT_EQ(error.path(), target);
    EXPECT_NE(std::string(error.what()).find(target.string()), std::string::npos) << error.what();
  }
  EXPECT_TRUE(entries().empty());
}

TEST_F(NothingLost, FolderThatIsAFileThrowsAndLeavesItAlone) {
  const auto not_a_folder = folder_ / "plain";
  write_file_atomic(not_a_folder, "I am a file\n");
  EXPECT_THROW(write_file_atomic(not_a_folder / "out.png", "png"), FileWriteError);
  EXPECT_EQ(corpus::read_bytes(not_a_folder), "I am a file\n");
  EXPECT_EQ(entries(), std::vector<std::string>{"plain"});
}

TEST_F(NothingLost, TargetThatIsAFolderThrowsAndLeavesNoTemporary) {
  fs::create_directory(folder_ / "taken");
  fs::create_directory(folder_ / "taken" / "inside");
  EXPECT_THROW(write_file_atomic(folder_ / "taken", "data"), FileWriteError);
  EXPECT_TRUE(fs::is_directory(folder_ / "taken" / "inside"));
  EXPECT_EQ(entries(), std::vector<std::string>{"taken"});
}

// Root writes into any folder, so as root the write runs in a forked child that has dropped to
// `nobody`. Nobody owns the folder (read-only to it) and the old file (writable to it): an
// implementation writing in place, or one that swallowed the error, would get through and fail.
TEST_F(NothingLost, ReadOnlyFolderKeepsTheOldFile) {
  const auto target = folder_ / "out.csv";
  write_file_atomic(target, "old\n");
  if (geteuid() != 0) {
    fs::permissions(folder_, fs::perms::owner_read | fs::perms::owner_exec);
    EXPECT_THROW(write_file_atomic(target, "new\n"), FileWriteError);
  } else {
    const passwd* nobody = getpwnam("nobody");
    const uid_t uid = nobody != nullptr ? nobody->pw_uid : 65534;
    const gid_t gid = nobody != nullptr ? nobody->pw_gid : 65534;
    ASSERT_EQ(chown(folder_.c_str(), uid, gid), 0);
    ASSERT_EQ(chown(target.c_str(), uid, gid), 0);
    fs::permissions(folder_, fs::perms::owner_read | fs::perms::owner_exec);
    fs::permissions(target, fs::perms::owner_read | fs::perms::owner_write);
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      int code = 3;  // could not drop privileges
      if (setgroups(0, nullptr) == 0 && setgid(gid) == 0 && setuid(uid) == 0 && geteuid() == uid) {
        try {
          write_file_atomic(target, "new\n");
          code = 1;  // wrote although the folder is read-only
        } catch (const FileWriteError&) {
          code = 0;
        } catch (...) {
          code = 2;  // failed, but not with FileWriteError
        }
      }
      _exit(code);  // not exit(): no gtest or sanitizer teardown in the child
    }
    int status = 0;
    ASSERT_EQ(waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 0)
        << "1: wrote into the read-only folder, 2: not a FileWriteError, 3: could not become nobody";
  }
  fs::permissions(folder_, fs::perms::owner_all, fs::perm_options::add);
  EXPECT_EQ(corpus::read_bytes(target), "old\n");
  EXPECT_EQ(entries(), std::vector<std::string>{"out.csv"});
}

// A write that fails half-way (the file-size cap stands in for a full disk) leaves the old file
// exactly as it was and removes the half-written temporary.
TEST_F(NothingLost, WriteCutShortKeepsTheOldFileWhole) {
  const auto target = folder_ / "result.json";
  const std::string old_bytes = "{\"old\": true}\n";
  write_file_atomic(target, old_bytes);
  const std::string big(1 << 20, 'x');
  {
    const FileSizeCap cap(4096);
    EXPECT_THROW(write_file_atomic(target, big), FileWriteError);
  }
  EXPECT_EQ(corpus::read_bytes(target), old_bytes);
  EXPECT_EQ(entries(), std::vector<std::string>{"result.json"});
}

TEST_F(NothingLost, WriteCutShortWithNoOldFileLeavesNone) {
  const auto target = folder_ / "fresh.png";
  {
    const FileSizeCap cap(100);
    EXPECT_THROW(write_file_atomic(target, std::string(10000, 'p')), FileWriteError);
  }
  EXPECT_FALSE(fs::exists(target));
  EXPECT_TRUE(entries().empty());
}

// The BVH writer goes through the same path: a failed write_bvh_file keeps the old clip file,
// which still reads as before.
TEST_F(NothingLost, FailedBvhWriteKeepsTheOldClip) {
  const auto source = corpus::corpus_dir() / "valid" / "mixed_channel_counts.bvh";
  const auto read = motion::read_bvh_file(source);
  ASSERT_TRUE(read.ok());
  const auto target = folder_ / "clip.bvh";
  motion::write_bvh_file(target, *read.clip);
  const std::string old_bytes = corpus::read_bytes(target);
  ASSERT_GT(old_bytes.size(), 64u);

  motion::Clip longer = *read.clip;
  for (int copy = 0; copy < 200; ++copy) {
    longer.values.insert(longer.values.end(), read.clip->values.begin(), read.clip->values.end());
  }
  longer.frame_count = static_cast<int>(longer.values.size()) / longer.channel_count;
  {
    const FileSizeCap cap(old_bytes.size() + 16);
    EXPECT_THROW(motion::write_bvh_file(target, longer), FileWriteError);
  }
  EXPECT_EQ(corpus::read_bytes(target), old_bytes);
  EXPECT_EQ(entries(), std::vector<std::string>{"clip.bvh"});
  const auto again = motion::read_bvh_file(target);
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(again.clip->values, read.clip->values);
}

}  // namespace
}  // namespace keyscope::io
