// Files dropped on the viewer's window (viewer/dropped_files.hpp): what the window's loop does with
// the paths GLFW's drop callback hands over, on the real reader and the CMU clips.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "viewer/dropped_files.hpp"
#include "viewer/library_bridge.hpp"

namespace kv = keyscope::viewer;

namespace {

const std::string kClip0101 = std::string(KEYSCOPE_CMU_DIR) + "/01_01.bvh";
const std::string kClip0103 = std::string(KEYSCOPE_CMU_DIR) + "/01_03.bvh";
const std::string kBoxing = std::string(KEYSCOPE_CMU_DIR) + "/Boxing_Toes.bvh";

std::string write_broken_bvh() {  // one file per test: ctest runs tests in parallel
  const std::filesystem::path path = std::filesystem::temp_directory_path() /
      (std::string("keyscope_dropped_") + ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".bvh");
  std::ofstream(path) << "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0\n  CHANNELS 3 Zrotation Xrotation Yrotation\n}\n";
  return path.string();
}

struct Viewer {
  kv::ViewerState state{kv::load_clip_file, kv::library_extractor()};
  kv::UiState ui;
  kv::DroppedFiles dropped;

  Viewer() {
    EXPECT_TRUE(kv::open_clip(state, ui, kClip0101)) << state.load_error();
    ui.requests.frame_camera = false;  // as after the first UI frame
  }
  // GLFW's drop callback: a count and C strings.
  template <std::size_t N>
  void drop(const char* const (&paths)[N]) {
    dropped.add(static_cast<int>(N), paths);
  }
};

}  // namespace

TEST(DroppedFiles, NothingDroppedDoesNothing) {
  Viewer viewer;
  EXPECT_TRUE(viewer.dropped.empty());
  EXPECT_FALSE(viewer.dropped.open_pending(viewer.state, viewer.ui));
  EXPECT_EQ(viewer.state.clip()->path, kClip0101);
  EXPECT_FALSE(viewer.ui.requests.frame_camera);
}

TEST(DroppedFiles, ADroppedClipOpensAndTheCameraFramesIt) {
  Viewer viewer;
  viewer.drop({kClip0103.c_str()});
  EXPECT_FALSE(viewer.dropped.empty());
  EXPECT_EQ(viewer.state.clip()->path, kClip0101) << "opened before the loop asked";
  EXPECT_TRUE(viewer.dropped.open_pending(viewer.state, viewer.ui));
  EXPECT_TRUE(viewer.dropped.empty());
  EXPECT_EQ(viewer.state.clip()->path, kClip0103);
  EXPECT_EQ(viewer.state.clip()->frame_count(), 4511);
  EXPECT_EQ(viewer.ui.prefs.path_field, kClip0103);
  EXPECT_TRUE(viewer.ui.requests.frame_camera) << "the next frame frames the new clip";
  EXPECT_TRUE(viewer.ui.requests.message.empty());
  // Opened once: the queue is empty afterwards.
  EXPECT_FALSE(viewer.dropped.open_pending(viewer.state, viewer.ui));
}

TEST(DroppedFiles, ABadFileShowsItsErrorAndTheClipStays) {
  Viewer viewer;
  viewer.state.playback().seek(700);
  const auto* before = viewer.state.clip();
  const std::string broken = write_broken_bvh();
  viewer.drop({broken.c_str()});
  EXPECT_FALSE(viewer.dropped.open_pending(viewer.state, viewer.ui));
  EXPECT_EQ(viewer.state.clip(), before);
  EXPECT_EQ(viewer.state.frame(), 700);
  EXPECT_FALSE(viewer.ui.requests.frame_camera);
  EXPECT_EQ(viewer.state.load_error().rfind(broken + ":5:", 0), 0u) << viewer.state.load_error();
  EXPECT_NE(viewer.state.load_error().find("expected"), std::string::npos) << viewer.state.load_error();
  EXPECT_EQ(viewer.ui.prefs.path_field, broken);
}

// The viewer shows one clip: of several files dropped at once it opens the first that loads, in
// the order the system gave them, and says so.
TEST(DroppedFiles, OfSeveralFilesTheFirstThatLoadsOpens) {
  Viewer viewer;
  const std::string broken = write_broken_bvh();
  viewer.drop({broken.c_str(), kBoxing.c_str(), kClip0103.c_str()});
  EXPECT_TRUE(viewer.dropped.open_pending(viewer.state, viewer.ui));
  EXPECT_EQ(viewer.state.clip()->path, kBoxing);
  EXPECT_TRUE(viewer.state.load_error().empty()) << "a clip opened: no error in the status line";
  EXPECT_EQ(viewer.ui.prefs.path_field, kBoxing);
  EXPECT_EQ(viewer.ui.requests.message, "3 files dropped: opened Boxing_Toes.bvh (the viewer shows one clip at a time)");
  EXPECT_FALSE(viewer.ui.requests.message_is_error);
  EXPECT_TRUE(viewer.dropped.empty());
}

TEST(DroppedFiles, WhenNoneOfSeveralLoadsTheClipStaysWithTheLastError) {
  Viewer viewer;
  const std::string broken = write_broken_bvh();
  viewer.drop({"/no/such/first.bvh", broken.c_str()});
  EXPECT_FALSE(viewer.dropped.open_pending(viewer.state, viewer.ui));
  EXPECT_EQ(viewer.state.clip()->path, kClip0101);
  EXPECT_EQ(viewer.state.load_error().rfind(broken + ":5:", 0), 0u) << viewer.state.load_error();
}

// Two drops before the loop runs (two callbacks in one glfwPollEvents) are one batch.
TEST(DroppedFiles, DropsQueuedBeforeTheLoopRunsAreOneBatch) {
  Viewer viewer;
  viewer.drop({kClip0103.c_str()});
  viewer.drop({kBoxing.c_str()});
  EXPECT_TRUE(viewer.dropped.open_pending(viewer.state, viewer.ui));
  EXPECT_EQ(viewer.state.clip()->path, kClip0103);
  EXPECT_NE(viewer.ui.requests.message.find("2 files dropped"), std::string::npos);
}
