// The viewer's input handling, driven through ImGui's input as a user drives it (ui_driver.hpp):
// the playback keys, the toolbar's transport, speed and loop, clicks and drags on the timeline
// and its key markers, the clusters table, the path field, and the mouse over the 3D viewport.
// Each test asserts what the input changed in ViewerState, Playback or the camera. On CMU 01_01
// with the real reader and extraction library. No pixels, no GL, no clock.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <iterator>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "keyscope/extract/isodata.hpp"
#include "panel_text.hpp"
#include "ui_driver.hpp"
#include "viewer/dropped_files.hpp"
#include "viewer/library_bridge.hpp"

namespace kv = keyscope::viewer;
using keyscope::test::UiDriver;

namespace {

const std::string kClip0101 = std::string(KEYSCOPE_CMU_DIR) + "/01_01.bvh";
const std::string kClip0103 = std::string(KEYSCOPE_CMU_DIR) + "/01_03.bvh";

// 01_01 read once for the whole suite (each test gets a state of its own on it).
std::shared_ptr<const kv::LoadedClip> clip_0101() {
  static const std::shared_ptr<const kv::LoadedClip> clip = [] {
    kv::LoadResult loaded = kv::load_clip_file(kClip0101);
    EXPECT_TRUE(loaded.clip) << loaded.error;
    return loaded.clip;
  }();
  return clip;
}

// A BVH file whose OFFSET on line 4 has two numbers: the reader stops on line 5.
std::string write_broken_bvh() {  // one file per test: ctest runs tests in parallel
  const std::filesystem::path path = std::filesystem::temp_directory_path() /
      (std::string("keyscope_input_") + ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".bvh");
  std::ofstream(path) << "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0\n  CHANNELS 3 Zrotation Xrotation Yrotation\n}\n";
  return path.string();
}

class ViewerInput : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(clip_0101());
    state.set_clip(clip_0101());
    ui.prefs.path_field = kClip0101;
    driver = std::make_unique<UiDriver>(state, ui);
  }

  kv::Playback& playback() { return state.playback(); }
  const kv::Layout layout = kv::compute_layout(1280, 720);
  // The middle of the timeline's row of key markers, and of its error curve.
  float key_row_y() const { return 0.5f * (ui.caches.timeline.y_keys + ui.caches.timeline.y_diff); }
  float curve_row_y() const { return 0.5f * (ui.caches.timeline.y_curve + ui.caches.timeline.y_keys); }
  ImVec2 centre(const ImRect& r) const { return r.GetCenter(); }
  // A widget by its window and label (or the labels' path to it), found where ImGui answers the
  // mouse for it.
  ImRect widget(const char* window, std::initializer_list<const char*> path) {
    const auto found = driver->find(UiDriver::id_of(window, path), UiDriver::rect_of(window));
    EXPECT_TRUE(found) << "no widget " << *std::prev(path.end()) << " in " << window;
    return found.value_or(ImRect());
  }
  ImVec2 widget_centre(const char* window, std::initializer_list<const char*> path) {
    return widget(window, path).GetCenter();
  }
  ImRect toolbar_widget(const char* label) { return widget("##toolbar", {label}); }
  // Opens the combo `combo` of `window` and clicks its item `item`; false (with a failure) when
  // the popup does not open or lacks the item.
  bool choose_in_combo(const char* window, const char* combo, const char* item) {
    driver->click(widget_centre(window, {combo}));
    driver->frame();  // a popup measures itself on its first frame, hidden
    const kv::PixelRect popup = UiDriver::rect_of("##Combo_00");
    EXPECT_GT(popup.height, 0.0f) << "the combo " << combo << " did not open";
    const auto found = driver->find(UiDriver::id_of("##Combo_00", item), popup);
    EXPECT_TRUE(found) << "no item " << item << " in " << combo;
    if (popup.height <= 0.0f || !found) return false;
    driver->click(found->GetCenter());
    return true;
  }

  kv::ViewerState state{kv::load_clip_file, kv::library_extractor()};
  kv::UiState ui;
  std::unique_ptr<UiDriver> driver;
};

// --- keys -----------------------------------------------------------------------------------

TEST_F(ViewerInput, SpacePlaysAndPauses) {
  ASSERT_FALSE(playback().playing());
  driver->press_key(GLFW_KEY_SPACE);
  EXPECT_TRUE(playback().playing());
  driver->press_key(GLFW_KEY_SPACE);
  EXPECT_FALSE(playback().playing());
}

TEST_F(ViewerInput, ArrowsStepAFrameHomeAndEndGoToTheEnds) {
  playback().seek(100);
  driver->press_key(GLFW_KEY_RIGHT);
  EXPECT_EQ(state.frame(), 101);
  driver->press_key(GLFW_KEY_RIGHT);
  EXPECT_EQ(state.frame(), 102);
  driver->press_key(GLFW_KEY_LEFT);
  EXPECT_EQ(state.frame(), 101);
  driver->press_key(GLFW_KEY_END);
  EXPECT_EQ(state.frame(), clip_0101()->frame_count() - 1);
  driver->press_key(GLFW_KEY_RIGHT);  // stays on the last frame
  EXPECT_EQ(state.frame(), clip_0101()->frame_count() - 1);
  driver->press_key(GLFW_KEY_HOME);
  EXPECT_EQ(state.frame(), 0);
  driver->press_key(GLFW_KEY_LEFT);
  EXPECT_EQ(state.frame(), 0);
}

TEST_F(ViewerInput, PageDownAndPageUpJumpToTheNextAndPreviousKeyFrame) {
  const auto& keys = state.extraction().keys;
  ASSERT_GE(keys.size(), 4u);
  const int between = (keys[1] + keys[2]) / 2;  // strictly between two keys
  ASSERT_GT(between, keys[1]);
  ASSERT_LT(between, keys[2]);
  playback().seek(between);
  driver->press_key(GLFW_KEY_PAGE_DOWN);
  EXPECT_EQ(state.frame(), keys[2]);
  driver->press_key(GLFW_KEY_PAGE_DOWN);
  EXPECT_EQ(state.frame(), keys[3]);
  driver->press_key(GLFW_KEY_PAGE_UP);
  EXPECT_EQ(state.frame(), keys[2]);
  driver->press_key(GLFW_KEY_PAGE_UP);
  EXPECT_EQ(state.frame(), keys[1]);
}

TEST_F(ViewerInput, KeysTypedIntoThePathFieldEditTheTextNotThePlayback) {
  playback().seek(50);
  driver->click(centre(toolbar_widget("##path")));
  ASSERT_TRUE(ImGui::GetIO().WantTextInput) << "the click did not focus the path field";
  driver->press_key(GLFW_KEY_END);  // the text cursor to the end
  driver->press_key(GLFW_KEY_SPACE);
  driver->type(" ");
  driver->press_key(GLFW_KEY_LEFT);
  driver->press_key(GLFW_KEY_HOME);
  EXPECT_FALSE(playback().playing());
  EXPECT_EQ(state.frame(), 50);
  EXPECT_EQ(ui.prefs.path_field, kClip0101 + " ");
}

// --- toolbar -----------------------------------------------------------------------------------

TEST_F(ViewerInput, TransportButtons) {
  const ImRect first = toolbar_widget("|<"), back = toolbar_widget("##back"), play = toolbar_widget("Play"),
               forward = toolbar_widget("##fwd"), last = toolbar_widget(">|");
  playback().seek(10);
  driver->click(centre(forward));
  EXPECT_EQ(state.frame(), 11);
  driver->click(centre(back));
  driver->click(centre(back));
  EXPECT_EQ(state.frame(), 9);
  driver->click(centre(last));
  EXPECT_EQ(state.frame(), clip_0101()->frame_count() - 1);
  driver->click(centre(first));
  EXPECT_EQ(state.frame(), 0);
  driver->click(centre(play));
  EXPECT_TRUE(playback().playing());
  // The same button, now labelled Pause (ImGui's id is the label's).
  driver->click(centre(toolbar_widget("Pause")));
  EXPECT_FALSE(playback().playing());
}

TEST_F(ViewerInput, TheSpeedSliderSpansPointOneToFourTimes) {
  const ImRect slider = toolbar_widget("##speed");
  ASSERT_DOUBLE_EQ(playback().speed(), 1.0);
  driver->click(ImVec2(slider.Max.x, slider.GetCenter().y));
  EXPECT_NEAR(playback().speed(), 4.0, 1e-6);
  driver->click(ImVec2(slider.Min.x, slider.GetCenter().y));
  EXPECT_NEAR(playback().speed(), 0.1, 1e-6);
  // A drag from the left end to the middle: a logarithmic slider's middle is the geometric mean
  // of its ends, 0.63x (the value rounded to the label's one decimal).
  driver->drag(ImVec2(slider.Min.x, slider.GetCenter().y), slider.GetCenter(), 4);
  EXPECT_NEAR(playback().speed(), 0.6, 0.1 + 1e-6);
}

TEST_F(ViewerInput, TheLoopCheckboxTogglesLooping) {
  const ImRect loop = toolbar_widget("Loop");
  ASSERT_TRUE(playback().loop());
  driver->click(centre(loop));
  EXPECT_FALSE(playback().loop());
  // Not looping: playing on from the last frame stops there.
  playback().last();
  playback().set_playing(true);
  playback().seek(clip_0101()->frame_count() - 2);
  playback().advance(1.0);
  EXPECT_FALSE(playback().playing());
  EXPECT_EQ(state.frame(), clip_0101()->frame_count() - 1);
  driver->click(centre(loop));
  EXPECT_TRUE(playback().loop());
}

// --- timeline ------------------------------------------------------------------------------------
// ImGui floors the mouse to whole pixels: a click is on a pixel, and 01_01's 2752 frames share
// about 1200 of them. "The frame under the mouse" is the frame whose column on the axis holds the
// centre of the pixel clicked.

// Whether the pixel at x lies in the frame's column of the timeline (its centre, that is).
::testing::AssertionResult column_holds_pixel(const kv::TimelineGeometry& tl, int frame, float x) {
  const float centre = std::floor(x) + 0.5f, half_column = 0.5f * tl.width / static_cast<float>(tl.frames);
  if (std::fabs(tl.x_of_frame(frame) - centre) <= half_column + 1e-3f) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "frame " << frame << " is drawn at x " << tl.x_of_frame(frame)
                                       << ", not under the pixel at " << std::floor(x);
}

// The geometry the timeline draws with is where ImGui sees its track.
TEST_F(ViewerInput, TheTimelineTrackSpansTheClip) {
  const auto track = driver->find(UiDriver::id_of("Timeline", "##timeline"), layout.timeline);
  ASSERT_TRUE(track);
  const kv::TimelineGeometry& tl = ui.caches.timeline;
  EXPECT_EQ(tl.frames, clip_0101()->frame_count());
  EXPECT_NEAR(track->Min.x, tl.x0, 1.0f);
  EXPECT_NEAR(track->Max.x + 1, tl.x0 + tl.width, 1.0f);  // Max: the last pixel that answers
  EXPECT_NEAR(track->Min.y, tl.y_axis, 1.0f);
  EXPECT_NEAR(track->Max.y + 1, tl.y_end, 1.0f);
  // The first and the last pixel hold the frames drawn under them, the clip's first and last few.
  driver->click(ImVec2(track->Min.x, curve_row_y()));
  EXPECT_TRUE(column_holds_pixel(tl, state.frame(), track->Min.x));
  EXPECT_LE(state.frame(), 2);
  driver->click(ImVec2(track->Max.x, curve_row_y()));
  EXPECT_TRUE(column_holds_pixel(tl, state.frame(), track->Max.x));
  EXPECT_GE(state.frame(), clip_0101()->frame_count() - 3);
}

TEST_F(ViewerInput, AClickOnTheTimelineSeeksToTheFrameUnderIt) {
  const kv::TimelineGeometry& tl = ui.caches.timeline;
  int previous = -1;
  for (float fraction : {0.01f, 0.2f, 0.5f, 0.5f + 1.0f / tl.width, 0.77f, 0.99f}) {
    const float x = std::floor(tl.x0 + fraction * tl.width);
    driver->click(ImVec2(x, curve_row_y()));
    EXPECT_TRUE(column_holds_pixel(tl, state.frame(), x));
    EXPECT_GT(state.frame(), previous);
    previous = state.frame();
  }
  // The cluster strip and the axis scrub too.
  driver->click(ImVec2(tl.x_of_frame(500), 0.5f * (tl.y_strip + tl.y_end)));
  EXPECT_TRUE(column_holds_pixel(tl, state.frame(), tl.x_of_frame(500)));
  driver->click(ImVec2(tl.x_of_frame(1600), tl.y_axis + 2));
  EXPECT_TRUE(column_holds_pixel(tl, state.frame(), tl.x_of_frame(1600)));
}

TEST_F(ViewerInput, ADragScrubsThroughTheFramesUnderTheMouse) {
  const kv::TimelineGeometry& tl = ui.caches.timeline;
  const ImVec2 from(tl.x_of_frame(200), curve_row_y()), to(tl.x_of_frame(2400), curve_row_y());
  int previous = -1, moves = 0;
  driver->drag(from, to, 12, 0, [&] {
    EXPECT_TRUE(column_holds_pixel(tl, state.frame(), ImGui::GetIO().MousePos.x));
    EXPECT_GT(state.frame(), previous);
    previous = state.frame();
    ++moves;
  });
  EXPECT_EQ(moves, 12);
  EXPECT_TRUE(column_holds_pixel(tl, state.frame(), to.x));
  // Dragged past the track's end, it holds the last frame; back left of it, the first.
  driver->drag(to, ImVec2(tl.x0 + tl.width + 200, curve_row_y()), 3);
  EXPECT_EQ(state.frame(), clip_0101()->frame_count() - 1);
  driver->drag(to, ImVec2(tl.x0 - 300, curve_row_y()), 3);
  EXPECT_EQ(state.frame(), 0);
}

TEST_F(ViewerInput, AClickOnAKeyMarkerJumpsExactlyToThatKey) {
  const kv::TimelineGeometry& tl = ui.caches.timeline;
  const auto& keys = state.extraction().keys;
  ASSERT_GE(keys.size(), 5u);
  // Markers less than a pixel apart share the pixel: a click there may take either key.
  const auto marker_gap = [&](std::size_t i) {
    float gap = 1e9f;
    if (i > 0) gap = std::min(gap, tl.x_of_frame(keys[i]) - tl.x_of_frame(keys[i - 1]));
    if (i + 1 < keys.size()) gap = std::min(gap, tl.x_of_frame(keys[i + 1]) - tl.x_of_frame(keys[i]));
    return gap;
  };
  int exact = 0;
  for (std::size_t i = 0; i < keys.size(); ++i) {
    playback().seek(keys[i] == 0 ? 1 : 0);
    driver->click(ImVec2(tl.x_of_frame(keys[i]), key_row_y()));
    if (marker_gap(i) > 1.0f) {
      EXPECT_EQ(state.frame(), keys[i]);
      ++exact;
    } else {
      EXPECT_TRUE(std::binary_search(keys.begin(), keys.end(), state.frame())) << state.frame();
      EXPECT_LE(std::fabs(tl.x_of_frame(state.frame()) - tl.x_of_frame(keys[i])), 1.0f);
    }
  }
  EXPECT_GE(exact, static_cast<int>(keys.size()) / 2);
  // A click beside a marker (within its half width) still lands on the key, where the same x on
  // the error curve seeks to the frame under the mouse.
  int beside_tested = 0;
  for (std::size_t i = 0; i < keys.size(); ++i) {
    if (marker_gap(i) < 12.0f) continue;  // a neighbour's marker is as near
    const float beside = std::floor(tl.x_of_frame(keys[i]) + 3.0f);
    driver->click(ImVec2(beside, key_row_y()));
    EXPECT_EQ(state.frame(), keys[i]);
    driver->click(ImVec2(beside, curve_row_y()));
    EXPECT_NE(state.frame(), keys[i]);
    EXPECT_TRUE(column_holds_pixel(tl, state.frame(), beside));
    ++beside_tested;
  }
  EXPECT_GE(beside_tested, 3);
  // Pressed on a marker, the frame holds the key while the mouse moves, until release.
  const int key = keys[keys.size() / 2];
  driver->drag(ImVec2(tl.x_of_frame(key), key_row_y()), ImVec2(tl.x_of_frame(key) + 150, key_row_y()), 5, 0,
               [&] { EXPECT_EQ(state.frame(), key); });
  EXPECT_EQ(state.frame(), key);
}

// --- clusters ------------------------------------------------------------------------------------

// Vertices of the timeline's draw list in the selection's outline colour: x extent.
std::pair<float, float> selection_outline_x() {
  float lo = 1e9f, hi = -1e9f;
  ImGuiWindow* timeline = ImGui::FindWindowByName("Timeline");
  if (!timeline) return {lo, hi};
  for (const ImDrawVert& v : timeline->DrawList->VtxBuffer)
    if (v.col == IM_COL32(255, 255, 255, 160)) {
      lo = std::min(lo, v.pos.x);
      hi = std::max(hi, v.pos.x);
    }
  return {lo, hi};
}

TEST_F(ViewerInput, AClickInTheClustersTableSelectsThatClusterAndHighlightsItOnTheTimeline) {
  const auto& clusters = state.extraction().clusters;
  ASSERT_GE(clusters.size(), 4u);
  // The rows under the mouse along a vertical line through the table's "#" column, top down:
  // the tab, the header, then cluster 0, 1, 2...
  const auto runs = driver->runs_down(layout.clusters.x + 30, layout.clusters.y, layout.clusters.y + layout.clusters.height);
  ASSERT_GE(runs.size(), 6u);
  const auto row = [&](int cluster) { return runs[2 + static_cast<std::size_t>(cluster)]; };
  EXPECT_EQ(state.selected_cluster(), -1);
  EXPECT_GT(selection_outline_x().first, selection_outline_x().second) << "an outline before any selection";
  for (int cluster : {2, 0, 3}) {
    driver->click(ImVec2(layout.clusters.x + 30, row(cluster).middle()));
    EXPECT_EQ(state.selected_cluster(), cluster);
    EXPECT_EQ(state.frame(), clusters[cluster].key_frame) << "selecting a cluster shows its key-frame";
    // The outline on the timeline spans the cluster's first to last frame.
    const auto [lo, hi] = selection_outline_x();
    EXPECT_NEAR(lo, ui.caches.timeline.x_of_frame(clusters[cluster].first) - 1, 1.5f);
    EXPECT_NEAR(hi, ui.caches.timeline.x_of_frame(clusters[cluster].last) + 1, 1.5f);
  }
  // A second click on the selected row clears the selection and the outline.
  driver->click(ImVec2(layout.clusters.x + 30, row(3).middle()));
  EXPECT_EQ(state.selected_cluster(), -1);
  driver->frame();
  EXPECT_GT(selection_outline_x().first, selection_outline_x().second);
}

// --- files -----------------------------------------------------------------------------------------

TEST_F(ViewerInput, APathTypedIntoTheFieldOpensOnEnter) {
  driver->click(centre(toolbar_widget("##path")));
  driver->press_key(GLFW_KEY_A, /*ctrl=*/true);  // select all, then type over it
  driver->type(kClip0103);
  EXPECT_EQ(state.clip()->path, kClip0101) << "opened before Enter";
  driver->press_key(GLFW_KEY_ENTER);
  ASSERT_TRUE(state.has_clip());
  EXPECT_EQ(state.clip()->frame_count(), 4511);
  EXPECT_EQ(ui.prefs.path_field, kClip0103);
  EXPECT_TRUE(state.load_error().empty());
  EXPECT_FALSE(ui.requests.frame_camera) << "the camera frames the new clip";
}

TEST_F(ViewerInput, TheOpenButtonOpensThePathField) {
  ui.prefs.path_field = kClip0103;
  driver->click(centre(toolbar_widget("Open")));
  EXPECT_EQ(state.clip()->frame_count(), 4511);
}

TEST_F(ViewerInput, ABadPathShowsTheReadersErrorAndTheClipStays) {
  const std::string broken = write_broken_bvh();
  playback().seek(321);
  state.select_cluster(1);
  const int extractions = state.extraction_count();
  driver->click(centre(toolbar_widget("##path")));
  driver->press_key(GLFW_KEY_A, /*ctrl=*/true);
  driver->type(broken);
  driver->press_key(GLFW_KEY_ENTER);
  // The reader's message: file, line, what was expected.
  EXPECT_EQ(state.load_error().rfind(broken + ":5:", 0), 0u) << state.load_error();
  EXPECT_NE(state.load_error().find("expected"), std::string::npos) << state.load_error();
  EXPECT_EQ(state.clip(), clip_0101().get());
  EXPECT_EQ(state.frame(), 321);
  EXPECT_EQ(state.selected_cluster(), 1);
  EXPECT_EQ(state.extraction_count(), extractions);
  EXPECT_EQ(ui.prefs.path_field, broken) << "the field keeps what was typed, to correct it";
  // A path that is not there at all, by the Open button.
  ui.prefs.path_field = "/no/such/clip.bvh";
  driver->click(centre(toolbar_widget("Open")));
  EXPECT_NE(state.load_error().find("/no/such/clip.bvh"), std::string::npos) << state.load_error();
  EXPECT_EQ(state.clip(), clip_0101().get());
}

// --- the 3D viewport -------------------------------------------------------------------------------

void expect_same_camera(const keyscope::render::OrbitCamera& a, const keyscope::render::OrbitCamera& b) {
  EXPECT_FLOAT_EQ(a.yaw, b.yaw);
  EXPECT_FLOAT_EQ(a.pitch, b.pitch);
  EXPECT_FLOAT_EQ(a.distance, b.distance);
  EXPECT_FLOAT_EQ(a.target.x, b.target.x);
  EXPECT_FLOAT_EQ(a.target.y, b.target.y);
  EXPECT_FLOAT_EQ(a.target.z, b.target.z);
}

TEST_F(ViewerInput, LeftDragOrbitsTheCamera) {
  const kv::PixelRect v = driver->viewport();
  const ImVec2 from(v.x + v.width * 0.5f, v.y + v.height * 0.6f);
  keyscope::render::OrbitCamera expected = ui.prefs.camera;
  expected.orbit(40, -25);
  driver->drag(from, ImVec2(from.x + 40, from.y - 25), 1, 0);
  expect_same_camera(ui.prefs.camera, expected);
  EXPECT_TRUE(ui.prefs.follow_root) << "orbiting keeps following the root";
}

TEST_F(ViewerInput, RightOrMiddleDragPansTheCameraAndStopsFollowingTheRoot) {
  const kv::PixelRect v = driver->viewport();
  const ImVec2 from(v.x + v.width * 0.5f, v.y + v.height * 0.6f);
  for (int button : {1, 2}) {
    ui.prefs.follow_root = true;
    driver->frame();
    keyscope::render::OrbitCamera expected = ui.prefs.camera;
    expected.pan(-30, 18, static_cast<int>(v.height));
    driver->drag(from, ImVec2(from.x - 30, from.y + 18), 1, button);
    expect_same_camera(ui.prefs.camera, expected);
    EXPECT_FALSE(ui.prefs.follow_root) << "a pan moves off the root (button " << button << ")";
  }
}

TEST_F(ViewerInput, TheWheelZoomsTheCamera) {
  const kv::PixelRect v = driver->viewport();
  const float framed = ui.prefs.camera.distance;
  keyscope::render::OrbitCamera expected = ui.prefs.camera;
  expected.zoom(2);
  driver->scroll(ImVec2(v.x + v.width * 0.5f, v.y + v.height * 0.5f), 2);
  expect_same_camera(ui.prefs.camera, expected);
  // Two steps up: closer, by 12% of the distance a step (camera.hpp).
  EXPECT_NEAR(ui.prefs.camera.distance, framed * 0.88f * 0.88f, 1e-5f * framed);
  expected.zoom(-3);
  driver->scroll(ImVec2(v.x + v.width * 0.3f, v.y + v.height * 0.7f), -3);
  expect_same_camera(ui.prefs.camera, expected);
  EXPECT_NEAR(ui.prefs.camera.distance, framed / 0.88f, 1e-5f * framed) << "three steps down: one step farther than framed";
}

// Over a panel ImGui wants the mouse: drags and the wheel there leave the camera alone.
TEST_F(ViewerInput, TheMouseOverAPanelLeavesTheCameraAlone) {
  ui.prefs.follow_root = false;  // the drag on the timeline below moves the root
  driver->frame();
  const keyscope::render::OrbitCamera before = ui.prefs.camera;
  const ImVec2 on_clusters(layout.clusters.x + 100, layout.clusters.y + 120);
  driver->drag(on_clusters, ImVec2(on_clusters.x - 300, on_clusters.y), 4, 0);
  driver->drag(on_clusters, ImVec2(on_clusters.x - 300, on_clusters.y + 50), 4, 1);
  driver->scroll(ImVec2(layout.weights.x + 50, layout.weights.y + 50), 3);
  // A drag that starts on the timeline and ends over the viewport scrubs, it does not orbit.
  driver->drag(ImVec2(ui.caches.timeline.x_of_frame(300), curve_row_y()), ImVec2(640, 300), 4, 0);
  expect_same_camera(ui.prefs.camera, before);
  EXPECT_FALSE(ui.prefs.follow_root) << "nothing panned";
  EXPECT_NE(state.frame(), 0) << "the timeline drag scrubbed";
}

// The viewport's own controls sit over the scene: a click there is theirs, not an orbit's.
TEST_F(ViewerInput, TheViewportControlsTakeTheirClicks) {
  const kv::PixelRect v = driver->viewport();
  const kv::PixelRect corner{v.x, v.y, 260, 40};
  const auto follow = driver->find(UiDriver::id_of("##viewport", "follow root"), corner);
  ASSERT_TRUE(follow) << "the follow-root checkbox does not answer the mouse";
  const keyscope::render::OrbitCamera before = ui.prefs.camera;
  driver->click(follow->GetCenter());
  EXPECT_FALSE(ui.prefs.follow_root);
  driver->click(follow->GetCenter());
  EXPECT_TRUE(ui.prefs.follow_root);
  expect_same_camera(ui.prefs.camera, before);

  const auto frame_button = driver->find(UiDriver::id_of("##viewport", "frame skeleton"), corner);
  ASSERT_TRUE(frame_button);
  ui.prefs.camera.zoom(5);  // away from the framing
  driver->move_to(frame_button->GetCenter());
  driver->press(0);
  driver->release(0);  // the button fires on release; the same frame frames the camera again
  EXPECT_FALSE(ui.requests.frame_camera);
  EXPECT_FLOAT_EQ(ui.prefs.camera.distance, before.distance);
}

}  // namespace

// --- the panels' other widgets ----------------------------------------------------------------------

namespace {

constexpr const char* kWeightsPanel = "Joint weights (Eq. 1)";
constexpr const char* kMethodPanel = "Method and settings";

// The slider of a joint in the weights panel's scrolling child (PushID(joint), then "##w").
ImGuiID weight_slider_id(int joint) {
  char child_name[160];
  std::snprintf(child_name, sizeof child_name, "%s/##weights_%08X", kWeightsPanel, UiDriver::id_of(kWeightsPanel, "##weights"));
  ImGuiWindow* child = ImGui::FindWindowByName(child_name);
  if (!child) return 0;
  return ImHashStr("##w", 0, ImHashData(&joint, sizeof joint, child->IDStack.back()));
}

}  // namespace

TEST_F(ViewerInput, AWeightSliderReRunsTheExtractionAtOnceAndMarksTheKeyChanges) {
  const int joint = 2;
  const auto slider = driver->find(weight_slider_id(joint), layout.weights);
  ASSERT_TRUE(slider) << "no slider for joint " << joint;
  ASSERT_GT(state.request().joint_weights[joint], 0.0);
  const kv::ExtractionView before = state.extraction();
  const int runs = state.extraction_count();
  const std::vector<double> other_weights = state.request().joint_weights;
  driver->click(ImVec2(slider->Min.x, slider->GetCenter().y));  // the slider's left end: 0
  EXPECT_EQ(state.request().joint_weights[joint], 0.0);
  for (std::size_t j = 0; j < other_weights.size(); ++j) {
    if (static_cast<int>(j) == joint) continue;
    EXPECT_EQ(state.request().joint_weights[j], other_weights[j]) << "joint " << j;
  }
  EXPECT_EQ(state.weight_preset(), kv::WeightPreset::Custom);
  EXPECT_EQ(state.extraction_count(), runs + 1) << "one change, one extraction, in the same frame";
  EXPECT_EQ(state.added_keys(), kv::key_difference(state.extraction().keys, before.keys));
  EXPECT_EQ(state.removed_keys(), kv::key_difference(before.keys, state.extraction().keys));
  // Dragged to the right end: the weight follows the mouse to 1.
  driver->drag(ImVec2(slider->Min.x, slider->GetCenter().y), ImVec2(slider->Max.x + 40, slider->GetCenter().y), 4);
  EXPECT_EQ(state.request().joint_weights[joint], 1.0);
}

TEST_F(ViewerInput, ThePresetButtonsSetEveryWeight) {
  driver->click(widget_centre(kWeightsPanel, {"Equal"}));
  EXPECT_EQ(state.weight_preset(), kv::WeightPreset::Equal);
  const auto& equal = state.request().joint_weights;
  EXPECT_TRUE(std::all_of(equal.begin(), equal.end(), [&](double w) { return w == equal.front() && w > 0; }));
  driver->click(widget_centre(kWeightsPanel, {"No fingers"}));
  EXPECT_EQ(state.weight_preset(), kv::WeightPreset::NoFingersAndThumbs);
  const auto& joints = clip_0101()->motion.joints;
  int fingers = 0;
  for (std::size_t j = 0; j < joints.size(); ++j)
    if (kv::is_finger_or_thumb(joints[j].name)) {
      EXPECT_EQ(state.request().joint_weights[j], 0.0) << joints[j].name;
      ++fingers;
    }
  EXPECT_GT(fingers, 0);
  driver->click(widget_centre(kWeightsPanel, {"Hierarchy"}));
  EXPECT_EQ(state.weight_preset(), kv::WeightPreset::Hierarchy);
}

TEST_F(ViewerInput, TheMethodComboAndTheKeyCount) {
  ASSERT_TRUE(choose_in_combo(kMethodPanel, "##method", "uniform"));
  EXPECT_EQ(state.request().method, "uniform");
  EXPECT_EQ(state.extraction().method, "uniform");
  // InputInt's + button, three times.
  const ImRect plus = widget(kMethodPanel, {"keys (0: auto)", "+"});
  for (int i = 0; i < 3; ++i) driver->click(plus.GetCenter());
  EXPECT_EQ(state.request().keys, 3);
  EXPECT_EQ(state.extraction().keys.size(), 3u);
  driver->click(widget_centre(kMethodPanel, {"keys (0: auto)", "-"}));
  EXPECT_EQ(state.request().keys, 2);
}

TEST_F(ViewerInput, TheErrorBudgetAppliesWhenItsSliderIsLetGo) {
  driver->click(widget_centre(kMethodPanel, {"max error"}));
  EXPECT_DOUBLE_EQ(state.request().max_error, static_cast<double>(ui.prefs.budget_value));
  EXPECT_FALSE(state.request().max_error_degrees);
  const ImRect slider = widget(kMethodPanel, {"##budget"});
  const int runs = state.extraction_count();
  const double before = state.request().max_error;
  driver->drag(ImVec2(slider.Min.x + 2, slider.GetCenter().y), ImVec2(slider.Max.x - 10, slider.GetCenter().y), 4, 0, [&] {
    EXPECT_EQ(state.request().max_error, before) << "applied while dragging";
    EXPECT_EQ(state.extraction_count(), runs);
  });
  EXPECT_NE(static_cast<double>(ui.prefs.budget_value), before);
  EXPECT_DOUBLE_EQ(state.request().max_error, static_cast<double>(ui.prefs.budget_value));
  EXPECT_EQ(state.extraction_count(), runs + 1) << "applied once, on release";
  driver->click(widget_centre(kMethodPanel, {"deg"}));
  EXPECT_TRUE(state.request().max_error_degrees);
  driver->click(widget_centre(kMethodPanel, {"max error"}));
  EXPECT_EQ(state.request().max_error, 0.0);
}

TEST_F(ViewerInput, TheSettingsCheckboxes) {
  using keyscope::extract::AngleDifference;
  using keyscope::extract::ClusterSpace;
  ASSERT_EQ(state.request().angle_difference, AngleDifference::Wrapped);
  ASSERT_EQ(state.request().cluster_space, ClusterSpace::Runs);
  driver->click(widget_centre(kMethodPanel, {"wrap angle differences"}));
  EXPECT_EQ(state.request().angle_difference, AngleDifference::Raw);
  driver->click(widget_centre(kMethodPanel, {"clusters in pose space"}));
  EXPECT_EQ(state.request().cluster_space, ClusterSpace::Pose);
}

TEST_F(ViewerInput, TheDistanceComboRerunsOnOtherFeatures) {
  ASSERT_EQ(state.request().distance, keyscope::extract::FrameMetric::Euler);
  const std::vector<double> euler_dif_curve = state.extraction().dispersion_curve;
  ASSERT_TRUE(choose_in_combo(kMethodPanel, "Eq. 1 distance", "rotation"));
  EXPECT_EQ(state.request().distance, keyscope::extract::FrameMetric::Rotation);
  // The bridge's features were rebuilt for the rotation reading: another Eq. 2 curve, and the
  // keys of `keyscope extract --distance rotation`.
  EXPECT_NE(state.extraction().dispersion_curve, euler_dif_curve);
  keyscope::extract::Settings rotation_settings;
  rotation_settings.distance = keyscope::extract::FrameMetric::Rotation;
  rotation_settings.skip_leading_frames = keyscope::extract::leading_tpose_frames(state.clip()->motion);
  EXPECT_EQ(state.extraction().keys, keyscope::extract::extract_isodata(state.clip()->motion, rotation_settings).keys);
  // The wrap checkbox is the Euler reading's: disabled now, a click changes nothing.
  const keyscope::extract::AngleDifference wrap = state.request().angle_difference;
  driver->click(widget_centre(kMethodPanel, {"wrap angle differences"}));
  EXPECT_EQ(state.request().angle_difference, wrap);
  // And back: the Euler features again.
  state.set_distance(keyscope::extract::FrameMetric::Euler);
  EXPECT_EQ(state.extraction().dispersion_curve, euler_dif_curve);
}

TEST_F(ViewerInput, TheReconstructionViewAndInterpolation) {
  driver->click(widget_centre("Reconstruction", {"overlaid"}));
  EXPECT_EQ(ui.prefs.scene.reconstruction_view, kv::ReconstructionView::Overlay);
  driver->click(widget_centre("Reconstruction", {"off"}));
  EXPECT_EQ(ui.prefs.scene.reconstruction_view, kv::ReconstructionView::Off);
  driver->click(widget_centre("Reconstruction", {"side by side"}));
  EXPECT_EQ(ui.prefs.scene.reconstruction_view, kv::ReconstructionView::SideBySide);
  driver->click(widget_centre("Reconstruction", {"slerp"}));
  using keyscope::extract::Interpolation;
  EXPECT_EQ(state.request().interpolation, Interpolation::Slerp);
  ASSERT_NE(state.extraction().run, nullptr);
  EXPECT_EQ(state.extraction().run->interpolation, Interpolation::Slerp) << "the reconstruction was remade";
  driver->click(widget_centre("Reconstruction", {"cubic"}));
  EXPECT_EQ(state.request().interpolation, Interpolation::Cubic);
  EXPECT_EQ(state.extraction().run->interpolation, Interpolation::Cubic);
  driver->click(widget_centre("Reconstruction", {"linear"}));
  EXPECT_EQ(state.extraction().run->interpolation, Interpolation::Linear);
}

TEST_F(ViewerInput, ExportAndScreenshotButtonsAskTheHost) {
  driver->click(centre(toolbar_widget("Export keys")));
  EXPECT_TRUE(ui.requests.want_export);
  driver->click(centre(toolbar_widget("Screenshot")));
  EXPECT_TRUE(ui.requests.want_screenshot);
}

// The export path's extension picks the format; a BVH (no curves) offers to resample every frame.
TEST_F(ViewerInput, ABvhExportPathOffersToResample) {
  const auto resample_shown = [&] {
    driver->frame();
    return driver->find(UiDriver::id_of("##toolbar", {"resample"}), UiDriver::rect_of("##toolbar")).has_value();
  };
  EXPECT_FALSE(resample_shown()) << "the default path is JSON";
  ui.prefs.export_path = "reduced.BVH";
  ASSERT_TRUE(resample_shown());
  EXPECT_FALSE(ui.prefs.export_resample);
  driver->click(centre(toolbar_widget("resample")));
  EXPECT_TRUE(ui.prefs.export_resample);
  ui.prefs.export_path = "clip.glb";
  EXPECT_FALSE(resample_shown());
}

TEST_F(ViewerInput, TheLoadErrorIsDismissedFromTheStatusLine) {
  EXPECT_FALSE(state.open("/no/such/clip.bvh"));
  driver->frame();
  driver->click(widget_centre("##status", {"dismiss"}));
  EXPECT_TRUE(state.load_error().empty());
  EXPECT_EQ(state.clip(), clip_0101().get());
}

TEST_F(ViewerInput, TheCompareTabRunsEveryMethodOnItsButton) {
  const auto tabs = driver->runs_across(layout.clusters.y + 12, layout.clusters.x, layout.clusters.x + layout.clusters.width);
  ASSERT_GE(tabs.size(), 2u);
  driver->click(ImVec2(tabs[1].middle(), layout.clusters.y + 12));
  driver->frame();
  EXPECT_EQ(ui.prefs.analysis_tab, 1);
  EXPECT_FALSE(state.comparison_current());
  driver->click(widget_centre("##analysis", {"##analysis_tabs", "Compare methods###compare", "Compare methods"}));
  EXPECT_TRUE(state.comparison_current());
  EXPECT_EQ(state.comparison().size(), state.methods().size());
  driver->click(ImVec2(tabs[0].middle(), layout.clusters.y + 12));
  driver->frame();
  EXPECT_EQ(ui.prefs.analysis_tab, 0);
}

// --- held keys and a drop while typing ---------------------------------------------------------------

// Held down, the arrows repeat (ImGui's repeat, counted in frames of 1/60 s: no clock), Space
// and Home/End do not: a held Space must not flicker between play and pause.
TEST_F(ViewerInput, HeldArrowsRepeatAndAHeldSpaceTogglesOnce) {
  ImGuiIO& io = ImGui::GetIO();
  playback().seek(100);
  io.KeysDown[GLFW_KEY_RIGHT] = true;
  for (int i = 0; i < 60; ++i) driver->frame();  // one second held
  io.KeysDown[GLFW_KEY_RIGHT] = false;
  driver->frame();
  const int stepped = state.frame() - 100;
  EXPECT_GT(stepped, 10) << "a held arrow steps on";
  EXPECT_LT(stepped, 30);
  io.KeysDown[GLFW_KEY_SPACE] = true;
  for (int i = 0; i < 60; ++i) {
    driver->frame();
    EXPECT_TRUE(playback().playing()) << "after " << i + 1 << " frames held";
  }
  io.KeysDown[GLFW_KEY_SPACE] = false;
  driver->frame();
  EXPECT_TRUE(playback().playing());
}

// A file dropped while the path field is being edited: the field shows the dropped path (an
// active ImGui text field keeps its own copy of the text, and Enter would open what was typed).
TEST_F(ViewerInput, AFileDroppedWhileTypingInThePathFieldReplacesTheText) {
  driver->click(centre(toolbar_widget("##path")));
  driver->press_key(GLFW_KEY_A, /*ctrl=*/true);
  driver->type("half typed");
  ASSERT_EQ(ui.prefs.path_field, "half typed");
  kv::DroppedFiles dropped;
  const char* paths[] = {kClip0103.c_str()};
  dropped.add(1, paths);
  EXPECT_TRUE(dropped.open_pending(state, ui));
  driver->frame();
  driver->frame();
  EXPECT_EQ(ui.prefs.path_field, kClip0103);
  driver->press_key(GLFW_KEY_ENTER);
  EXPECT_EQ(ui.prefs.path_field, kClip0103);
  EXPECT_TRUE(state.load_error().empty()) << state.load_error();
  EXPECT_EQ(state.clip()->path, kClip0103);
}

// --- key editing: a click on a marker pins it, K adds, Delete removes, Ctrl+Z undoes ----------

namespace {

using KeySet = keyscope::base::KeySet;

bool has_key(const kv::ViewerState& state, int frame) {
  const auto& keys = state.extraction().keys;
  return std::binary_search(keys.begin(), keys.end(), frame);
}

// A key whose marker has no neighbour within 12 px (a click on it can only mean it).
int lone_key(const kv::ViewerState& state, const kv::TimelineGeometry& tl) {
  const auto& keys = state.extraction().keys;
  for (std::size_t i = keys.size() / 3; i + 1 < keys.size(); ++i)
    if (tl.x_of_frame(keys[i]) - tl.x_of_frame(keys[i - 1]) > 12.0f && tl.x_of_frame(keys[i + 1]) - tl.x_of_frame(keys[i]) > 12.0f)
      return keys[i];
  return -1;
}

// A frame that is no key, half-way between two keys at least 10 frames apart.
int frame_between_keys(const kv::ViewerState& state) {
  const auto& keys = state.extraction().keys;
  for (std::size_t i = keys.size() / 2; i + 1 < keys.size(); ++i)
    if (keys[i + 1] - keys[i] >= 10) return (keys[i] + keys[i + 1]) / 2;
  return -1;
}

}  // namespace

TEST_F(ViewerInput, AClickOnAKeyMarkerPinsItAndASecondClickUnpinsIt) {
  const kv::TimelineGeometry& tl = ui.caches.timeline;
  const int key = lone_key(state, tl);
  ASSERT_GE(key, 0);
  const KeySet before = state.extraction().keys;
  const int runs = state.extraction_count();
  playback().seek(0);
  driver->click(ImVec2(tl.x_of_frame(key), key_row_y()));
  EXPECT_EQ(state.edits().pinned, (KeySet{key}));
  EXPECT_EQ(state.frame(), key) << "the click still jumps to the key";
  EXPECT_EQ(state.extraction_count(), runs + 1) << "a pin re-runs the method with it forced";
  ASSERT_TRUE(state.extraction().run);
  EXPECT_EQ(state.extraction().run->pinned, (KeySet{key}));
  EXPECT_EQ(state.extraction().keys, before) << "ISODATA's keys with one of them pinned";
  // A click on the error curve is no edit; a second click on the marker unpins it.
  driver->click(ImVec2(tl.x_of_frame(key), curve_row_y()));
  EXPECT_EQ(state.edits().pinned, (KeySet{key}));
  driver->click(ImVec2(tl.x_of_frame(key), key_row_y()));
  EXPECT_TRUE(state.edits().empty());
  EXPECT_TRUE(state.extraction().run->pinned.empty());
}

TEST_F(ViewerInput, KAddsAKeyAtThePlayheadAndDeleteRemovesItInTheSameFrame) {
  const int frame = frame_between_keys(state);
  ASSERT_GE(frame, 0);
  const kv::ExtractionView before = state.extraction();
  playback().seek(frame);
  ASSERT_GT(before.frame_error_cm[frame], 0.0);
  // The frame K is pressed in already shows the new key set in the panels drawn before the
  // timeline (the method panel's count) and in the reconstruction (exact at a key).
  ImGuiIO& io = ImGui::GetIO();
  io.KeysDown[GLFW_KEY_K] = true;
  driver->frame();
  io.KeysDown[GLFW_KEY_K] = false;
  EXPECT_EQ(state.edits().added, (KeySet{frame}));
  EXPECT_TRUE(has_key(state, frame));
  EXPECT_EQ(state.extraction().keys.size(), before.keys.size() + 1);
  EXPECT_EQ(state.extraction().frame_error_cm[frame], 0.0);
  const std::vector<std::string> method = keyscope::test::printed_lines(kMethodPanel);
  EXPECT_NE(std::find(method.begin(), method.end(), "key-frames " + std::to_string(before.keys.size() + 1)),
            method.end())
      << "the method panel of the same frame shows the added key";
  driver->frame();
  // Delete takes the added key back: the keys are ISODATA's again.
  driver->press_key(GLFW_KEY_DELETE);
  EXPECT_TRUE(state.edits().empty());
  EXPECT_EQ(state.extraction().keys, before.keys);
  EXPECT_EQ(state.extraction().eq7, before.eq7);
  // Delete on a found key removes it (an exclusion); K on it brings it back.
  const int found = before.keys[before.keys.size() / 2];
  playback().seek(found);
  driver->press_key(GLFW_KEY_DELETE);
  EXPECT_EQ(state.edits().removed, (KeySet{found}));
  EXPECT_FALSE(has_key(state, found));
  EXPECT_EQ(state.extraction().keys.size(), before.keys.size() - 1);
  EXPECT_GT(state.extraction().frame_error_cm[found], 0.0);
  driver->press_key(GLFW_KEY_K);
  EXPECT_TRUE(state.edits().empty());
  EXPECT_EQ(state.extraction().keys, before.keys);
  // K on a found key pins it; the ends cannot be removed.
  driver->press_key(GLFW_KEY_K);
  EXPECT_EQ(state.edits().pinned, (KeySet{found}));
  playback().seek(0);
  driver->press_key(GLFW_KEY_DELETE);
  EXPECT_TRUE(has_key(state, 0));
  EXPECT_EQ(state.edits().removed, KeySet{});
}

TEST_F(ViewerInput, UndoAndRedoCoverKeyEditsAndWeightChanges) {
  const kv::ExtractionView original = state.extraction();
  const std::vector<double> hierarchy = state.request().joint_weights;
  const int frame = frame_between_keys(state);
  ASSERT_GE(frame, 0);
  playback().seek(frame);
  driver->press_key(GLFW_KEY_K);                                // 1: a key added
  driver->click(widget_centre(kWeightsPanel, {"Equal"}));        // 2: a preset
  const auto slider = driver->find(weight_slider_id(2), layout.weights);
  ASSERT_TRUE(slider);
  // 3: one drag of a slider over several frames: one step.
  driver->drag(ImVec2(slider->Min.x, slider->GetCenter().y), ImVec2(slider->Max.x - 20, slider->GetCenter().y), 5);
  const std::vector<double> dragged = state.request().joint_weights;
  const KeySet dragged_keys = state.extraction().keys;
  ASSERT_EQ(state.weight_preset(), kv::WeightPreset::Custom);
  EXPECT_TRUE(has_key(state, frame)) << "the added key outlives the re-runs";

  driver->press_key(GLFW_KEY_Z, /*ctrl=*/true);  // the drag
  EXPECT_EQ(state.weight_preset(), kv::WeightPreset::Equal);
  EXPECT_EQ(state.edits().added, (KeySet{frame}));
  driver->press_key(GLFW_KEY_Z, /*ctrl=*/true);  // the preset
  EXPECT_EQ(state.weight_preset(), kv::WeightPreset::Hierarchy);
  EXPECT_EQ(state.request().joint_weights, hierarchy);
  driver->press_key(GLFW_KEY_Z, /*ctrl=*/true);  // the key
  EXPECT_TRUE(state.edits().empty());
  EXPECT_EQ(state.extraction().keys, original.keys);
  EXPECT_EQ(state.extraction().eq7, original.eq7);
  EXPECT_FALSE(state.can_undo());
  driver->press_key(GLFW_KEY_Z, /*ctrl=*/true);  // nothing left: no change
  EXPECT_EQ(state.extraction().keys, original.keys);

  driver->press_key(GLFW_KEY_Z, /*ctrl=*/true, /*shift=*/true);
  EXPECT_EQ(state.edits().added, (KeySet{frame}));
  driver->press_key(GLFW_KEY_Z, /*ctrl=*/true, /*shift=*/true);
  EXPECT_EQ(state.weight_preset(), kv::WeightPreset::Equal);
  driver->press_key(GLFW_KEY_Z, /*ctrl=*/true, /*shift=*/true);
  EXPECT_EQ(state.request().joint_weights, dragged);
  EXPECT_EQ(state.extraction().keys, dragged_keys);
  EXPECT_FALSE(state.can_redo());
  // A new edit after an undo drops what could be redone.
  driver->press_key(GLFW_KEY_Z, /*ctrl=*/true);
  playback().seek(0);
  driver->press_key(GLFW_KEY_K);  // frame 0 is a key: pinned
  EXPECT_EQ(state.edits().pinned, (KeySet{0}));
  EXPECT_FALSE(state.can_redo());
}
