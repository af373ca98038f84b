// Screenshot tests of the viewer through OSMesa, against goldens in tests/golden/: the whole UI
// on a CMU clip (at 1280x720 and at 1024x600), each panel of it, the side-by-side and overlaid
// reconstruction, and the timeline after a weight change (added and removed keys marked).
// Pictures go to <build>/screenshots/.
// Refresh on purpose: KEYSCOPE_UPDATE_GOLDENS=1 ctest --test-dir build -R Screenshot
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <cstring>
#include <functional>
#include <iostream>
#include <vector>
#include <string>

#include "cli_run.hpp"
#include "golden.hpp"
#include "keyscope/render/offscreen_context.hpp"
#include "viewer/library_bridge.hpp"
#include "viewer/ui.hpp"
#include "viewer/viewer_host.hpp"
#include "viewer/viewer_state.hpp"

namespace kv = keyscope::viewer;
using keyscope::render::Image;
using keyscope::render::Tolerance;

namespace {

constexpr int kWidth = 1280;
constexpr int kHeight = 720;
// Panels are text, lines and flat fills, exact under llvmpipe: the room left is a few pixels, so
// one changed digit of a panel (a frame number, an error value) fails. The whole UI includes the
// shaded viewport and gets the viewport's room.
const Tolerance kUiTolerance{16, 0.0002};
const Tolerance kViewportTolerance{32, 0.01};

const std::string kClip0101 = std::string(KEYSCOPE_CMU_DIR) + "/01_01.bvh";

struct Shot {
  Image picture;
  kv::Layout layout;
};

// Opens a clip at a frame, lets `adjust` change the state, and renders the whole UI (or the
// viewport alone) as `keyscope render` does, at width x height.
Shot render_state(const std::string& path, int frame, bool full,
                  const std::function<void(kv::ViewerState&, kv::UiState&)>& adjust = {}, int width = kWidth,
                  int height = kHeight) {
  kv::ViewerState state(kv::load_clip_file, kv::library_extractor());
  EXPECT_TRUE(state.open(path)) << state.load_error();
  state.playback().seek(frame);
  kv::UiState ui;
  ui.prefs.path_field = path.substr(path.rfind('/') + 1);
  ui.prefs.hide_timings = true;
  if (adjust) adjust(state, ui);
  keyscope::render::OffscreenContext context(width, height);
  kv::ViewerHost host(state, ui);
  if (full) {
    for (int i = 0; i < 3; ++i) host.frame(width, height, 0.0);
  } else {
    host.viewport_only(width, height);
  }
  return {context.read_pixels(), kv::compute_layout(static_cast<float>(width), static_cast<float>(height))};
}

Image crop(const Image& image, const kv::PixelRect& r) {
  const int x0 = static_cast<int>(r.x), y0 = static_cast<int>(r.y);
  const int w = std::min(static_cast<int>(r.width), image.width - x0);
  const int h = std::min(static_cast<int>(r.height), image.height - y0);
  Image out(w, h);
  for (int y = 0; y < h; ++y)
    std::memcpy(out.pixel(0, y), image.pixel(x0, y0 + y), static_cast<std::size_t>(w) * 4);
  return out;
}

}  // namespace

TEST(ScreenshotViewer, WholeUiAndEachPanel) {
  const Shot shot = render_state(kClip0101, 400, true);
  ASSERT_EQ(shot.picture.width, kWidth);
  EXPECT_MATCHES_GOLDEN(shot.picture, "viewer_full_01_01_f400", kViewportTolerance);
  EXPECT_MATCHES_GOLDEN(crop(shot.picture, shot.layout.toolbar), "viewer_panel_toolbar", kUiTolerance);
  EXPECT_MATCHES_GOLDEN(crop(shot.picture, shot.layout.left), "viewer_panel_weights_method", kUiTolerance);
  EXPECT_MATCHES_GOLDEN(crop(shot.picture, shot.layout.right), "viewer_panel_threshold_clusters_reconstruction",
                        kUiTolerance);
  EXPECT_MATCHES_GOLDEN(crop(shot.picture, shot.layout.timeline), "viewer_panel_timeline", kUiTolerance);
}

// At a laptop's 1024x600: the toolbar on two rows, the columns at their least widths, every
// control and label whole (test_viewer_layout.cpp checks that on ImGui's measures).
TEST(ScreenshotViewer, WholeUiAt1024x600) {
  const Shot shot = render_state(kClip0101, 400, true, {}, 1024, 600);
  ASSERT_EQ(shot.picture.width, 1024);
  ASSERT_EQ(shot.picture.height, 600);
  EXPECT_EQ(shot.layout.toolbar_rows, 2);
  EXPECT_MATCHES_GOLDEN(shot.picture, "viewer_full_01_01_f400_1024x600", kViewportTolerance);
}

TEST(ScreenshotViewer, SideBySideAndOverlaidReconstruction) {
  const Shot side = render_state(kClip0101, 400, false, [](kv::ViewerState&, kv::UiState& ui) {
    ui.prefs.scene.reconstruction_view = kv::ReconstructionView::SideBySide;
  });
  EXPECT_MATCHES_GOLDEN(side.picture, "viewer_side_by_side_01_01_f400", kViewportTolerance);
  const Shot overlay = render_state(kClip0101, 400, false, [](kv::ViewerState&, kv::UiState& ui) {
    ui.prefs.scene.reconstruction_view = kv::ReconstructionView::Overlay;
  });
  EXPECT_MATCHES_GOLDEN(overlay.picture, "viewer_overlay_01_01_f400", kViewportTolerance);
}

TEST(ScreenshotViewer, TimelineMarksKeysAddedAndRemovedByAWeightChange) {
  const Shot shot = render_state(kClip0101, 1000, true, [](kv::ViewerState& state, kv::UiState&) {
    state.apply_weight_preset(kv::WeightPreset::Equal);
    state.select_cluster(3);
    ASSERT_FALSE(state.added_keys().empty() && state.removed_keys().empty());
  });
  EXPECT_MATCHES_GOLDEN(crop(shot.picture, shot.layout.timeline), "viewer_timeline_weight_change", kUiTolerance);
}

TEST(ScreenshotViewer, ABadFileShowsItsErrorAndKeepsTheClip) {
  const Shot shot = render_state(kClip0101, 0, true, [](kv::ViewerState& state, kv::UiState&) {
    EXPECT_FALSE(state.open("/no/such/clip.bvh"));
  });
  EXPECT_MATCHES_GOLDEN(crop(shot.picture, shot.layout.status), "viewer_status_load_error", kUiTolerance);
}

// The host redraws only the panels whose draw lists changed into a layer of its own and copies
// it around the viewport. After a run of changes (another frame, a selected cluster, another
// method, the overlaid view), the window must show exactly what a fresh host draws for the same
// state in one go, and a frame with nothing changed must redraw nothing.
TEST(ScreenshotViewer, CachedPanelLayerShowsWhatAFreshFrameShows) {
  kv::ViewerState state(kv::load_clip_file, kv::library_extractor());
  ASSERT_TRUE(state.open(kClip0101)) << state.load_error();
  state.playback().seek(400);
  kv::UiState ui;
  ui.prefs.path_field = "01_01.bvh";
  ui.prefs.hide_timings = true;
  keyscope::render::OffscreenContext context(kWidth, kHeight);
  // What a host of its own draws for the state now (it leaves the context's picture to us).
  const auto fresh_picture = [&] {
    kv::UiState same = ui;
    kv::ViewerHost fresh(state, same);
    for (int i = 0; i < 3; ++i) fresh.frame(kWidth, kHeight, 0.0);
    return context.read_pixels();
  };
  const auto expect_same = [&](const Image& cached, const char* when) {
    const Image fresh = fresh_picture();
    const keyscope::render::ImageComparison same = keyscope::render::compare_images(cached, fresh, {0, 0.0});
    EXPECT_TRUE(same.passed) << when << ": " << same.summary;
    if (!same.passed) {
      keyscope::render::write_png(keyscope::test::screenshot_dir() / (std::string("viewer_cached_") + when + ".png"), cached);
      keyscope::render::write_png(keyscope::test::screenshot_dir() / (std::string("viewer_fresh_") + when + ".png"), fresh);
    }
  };
  kv::ViewerHost host(state, ui);
  for (int i = 0; i < 3; ++i) host.frame(kWidth, kHeight, 0.0);
  host.frame(kWidth, kHeight, 0.0);
  EXPECT_EQ(host.last_redrawn_pixels(), 0) << "a frame without any change redrew panels";
  state.playback().seek(1700);
  host.frame(kWidth, kHeight, 0.0);
  EXPECT_GT(host.last_redrawn_pixels(), 0);
  EXPECT_LT(host.last_redrawn_pixels(), kWidth * kHeight / 4) << "playing should redraw a few boxes only";
  expect_same(context.read_pixels(), "seek");
  host.frame(kWidth, kHeight, 0.0);  // the fresh host drew over the picture: draw it again
  state.select_cluster(5);
  host.frame(kWidth, kHeight, 0.0);
  state.set_method("uniform");
  ui.prefs.scene.reconstruction_view = kv::ReconstructionView::Overlay;
  host.frame(kWidth, kHeight, 0.0);
  host.frame(kWidth, kHeight, 0.0);
  expect_same(context.read_pixels(), "changes");

  // A weight change under the paper's method: every panel changes a little (one slider, numbers,
  // the timeline's markers and error curve, the threshold curve, the cluster table), and the
  // host redraws only the boxes of the triangles that changed. Measured here (01_01): 159,596 of
  // 921,600 pixels (whole draw lists' boxes covered 889,600 on 01_03, about 165,000 now); the
  // bound leaves twice as much.
  state.set_method("isodata");
  ui.prefs.scene.reconstruction_view = kv::ReconstructionView::SideBySide;
  for (int i = 0; i < 2; ++i) host.frame(kWidth, kHeight, 0.0);
  const int joint = kv::first_turning_joint(state.clip()->motion);
  ASSERT_GE(joint, 0);
  state.set_joint_weight(joint, state.request().joint_weights[static_cast<std::size_t>(joint)] * 0.5);
  ASSERT_FALSE(state.added_keys().empty() && state.removed_keys().empty()) << "the weight change moved no key";
  host.frame(kWidth, kHeight, 0.0);
  const long long weight_pixels = host.last_redrawn_pixels();
  std::cout << "weight change: " << weight_pixels << " of " << kWidth * kHeight << " panel pixels redrawn\n";
  EXPECT_GT(weight_pixels, 0);
  EXPECT_LT(weight_pixels, kWidth * kHeight / 3) << "a weight change should redraw what changed, not whole panels";
  expect_same(context.read_pixels(), "weight");
  host.frame(kWidth, kHeight, 0.0);
  state.apply_weight_preset(kv::WeightPreset::NoFingersAndThumbs);
  host.frame(kWidth, kHeight, 0.0);
  expect_same(context.read_pixels(), "preset");
}

// The comparison panel after "Compare methods": every method at the shown count.
TEST(ScreenshotViewer, ComparisonPanel) {
  const Shot shot = render_state(kClip0101, 400, true, [](kv::ViewerState& state, kv::UiState& ui) {
    state.compare_methods();
    ASSERT_TRUE(state.comparison_current());
    ui.requests.select_analysis_tab = 1;
  });
  EXPECT_MATCHES_GOLDEN(crop(shot.picture, shot.layout.clusters), "viewer_panel_compare_methods", kUiTolerance);
}

// `keyscope render` end to end: the built command draws through OSMesa what the viewer draws for
// that state: the viewport alone exactly the viewer's viewport (side by side, the default), the
// whole UI the same timeline and analysis column (the method panel's wall time and the path field
// differ by design). Each of its pictures has a golden of its own (keyscope_render_*), so that a
// refresh of the goldens does not make one test's picture the other's reference.
// Its pictures: <build>/screenshots/keyscope_render_01_01_f400_{viewport,full}.png.
TEST(ScreenshotViewer, KeyscopeRenderDrawsWhatTheViewerDraws) {
  const std::filesystem::path dir = keyscope::test::screenshot_dir();
  std::filesystem::create_directories(dir);
  const Shot viewer_viewport = render_state(kClip0101, 400, false, [](kv::ViewerState&, kv::UiState& ui) {
    ui.scene.reconstruction_view = kv::ReconstructionView::SideBySide;
  });
  const Shot viewer_full = render_state(kClip0101, 400, true);
  const kv::Layout layout = kv::compute_layout(kWidth, kHeight);
  const auto same = [](const Image& a, const Image& b) {
    return keyscope::render::compare_images(a, b, Tolerance{0, 0.0});
  };
  for (const char* view : {"viewport", "full"}) {
    const std::string name = std::string("keyscope_render_01_01_f400_") + view;
    const std::filesystem::path out = dir / (name + ".png");
    std::filesystem::remove(out);
    const keyscope::test::CliRun run = keyscope::test::run_keyscope(
        "render " + kClip0101 + " --frame 400 --size 1280x720 --view " + view + " --out " + out.string(), true);
    ASSERT_EQ(run.code, 0) << run.out;
    EXPECT_NE(run.out.find(out.string()), std::string::npos) << "it should say where the picture is: " << run.out;
    const Image picture = keyscope::render::read_png(out);
    ASSERT_EQ(picture.width, kWidth);
    ASSERT_EQ(picture.height, kHeight);
    if (std::string(view) == "viewport") {
      const auto comparison = same(picture, viewer_viewport.picture);
      EXPECT_TRUE(comparison.passed) << "not the viewer's viewport: " << comparison.summary;
      EXPECT_MATCHES_GOLDEN(picture, name, kViewportTolerance);
    } else {
      for (const auto& [part, rect] : {std::pair{"timeline", layout.timeline}, std::pair{"analysis_column", layout.right}}) {
        const auto comparison = same(crop(picture, rect), crop(viewer_full.picture, rect));
        EXPECT_TRUE(comparison.passed) << "not the viewer's " << part << ": " << comparison.summary;
        EXPECT_MATCHES_GOLDEN(crop(picture, rect), name + "_" + part, kUiTolerance);
      }
    }
  }
}
