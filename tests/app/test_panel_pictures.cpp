// The panels' pictures (viewer/panel_pictures.hpp): the canvas's shapes pixel by pixel, the
// timeline's and the threshold panel's layers on known inputs, and the tiled cache: a new
// revision for exactly the tiles whose pixels changed, none for an equal input. Then the real
// timeline through the real panels (ui_driver.hpp, no GL): its picture covers the track in
// framebuffer pixels at any width and HiDPI scale, and changes exactly when what it shows does.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "ui_driver.hpp"
#include "viewer/library_bridge.hpp"
#include "viewer/panel_pictures.hpp"
#include "viewer/picture_inputs.hpp"

namespace kv = keyscope::viewer;
using kv::Rgba8;

namespace {

constexpr Rgba8 kBlack{0, 0, 0, 255};
constexpr Rgba8 kWhite{255, 255, 255, 255};
constexpr Rgba8 kRed{240, 80, 80, 255};
constexpr Rgba8 kGreen{90, 220, 120, 255};
constexpr Rgba8 kOrange{250, 170, 60, 255};
constexpr Rgba8 kTrack{30, 32, 36, 255};

int grey(const kv::RgbaPicture& p, int x, int y) { return p.pixel(x, y)[0]; }

// --- canvas -------------------------------------------------------------------------------------

TEST(PictureCanvas, ARectangleTakesThePixelsWhoseCentresItHolds) {
  kv::PictureCanvas canvas(8, 8, kBlack);
  canvas.fill_rect(1.5f, 2.0f, 3.5f, 4.4f, kWhite);  // centres 1.5, 2.5 across; 2.5, 3.5 down
  const kv::RgbaPicture p = canvas.picture();
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) {
      const bool inside = x >= 1 && x <= 2 && y >= 2 && y <= 3;
      EXPECT_EQ(grey(p, x, y), inside ? 255 : 0) << x << "," << y;
      EXPECT_EQ(p.pixel(x, y)[3], 255) << "the picture is opaque";
    }
}

TEST(PictureCanvas, AOnePixelLineThroughPixelCentresCoversOneColumnAndHalfOffItTwoHalves) {
  kv::PictureCanvas centred(8, 12, kBlack);
  centred.line(3.5f, 2.0f, 3.5f, 10.0f, 1.0f, kWhite);
  const kv::RgbaPicture a = centred.picture();
  EXPECT_EQ(grey(a, 3, 6), 255);
  EXPECT_EQ(grey(a, 2, 6), 0);
  EXPECT_EQ(grey(a, 4, 6), 0);
  kv::PictureCanvas between(8, 12, kBlack);
  between.line(4.0f, 2.0f, 4.0f, 10.0f, 1.0f, kWhite);
  const kv::RgbaPicture b = between.picture();
  EXPECT_NEAR(grey(b, 3, 6), 128, 1);
  EXPECT_NEAR(grey(b, 4, 6), 128, 1);
  EXPECT_EQ(grey(b, 2, 6), 0);
  EXPECT_EQ(grey(b, 5, 6), 0);
}

TEST(PictureCanvas, ABlendTakesTheColoursAlpha) {
  kv::PictureCanvas canvas(4, 4, kBlack);
  canvas.fill_rect(0, 0, 4, 4, Rgba8{255, 255, 255, 64});  // a quarter of white over black
  EXPECT_NEAR(grey(canvas.picture(), 1, 1), 64, 1);
}

TEST(PictureCanvas, ATriangleIsFullInsideAntiAliasedOnItsEdgesAndEmptyOutside) {
  kv::PictureCanvas canvas(20, 20, kBlack);
  canvas.triangle(10.0f, 2.0f, 2.0f, 18.0f, 18.0f, 18.0f, kWhite);
  const kv::RgbaPicture p = canvas.picture();
  EXPECT_EQ(grey(p, 9, 14), 255);
  EXPECT_EQ(grey(p, 10, 10), 255);
  EXPECT_EQ(grey(p, 1, 10), 0);
  EXPECT_EQ(grey(p, 18, 10), 0);
  EXPECT_EQ(grey(p, 10, 19), 0) << "below the base";
  // Along the left edge some pixels are partly covered: anti-aliased, not jagged.
  int partial = 0;
  for (int y = 3; y < 17; ++y)
    for (int x = 0; x < 10; ++x) partial += grey(p, x, y) > 10 && grey(p, x, y) < 245 ? 1 : 0;
  EXPECT_GE(partial, 7);
}

TEST(PictureCanvas, APolylineBlendsEachPixelOnceWhereSegmentsMeet) {
  // A sharp zig-zag: its segments overlap at the joints; those pixels are the curve's colour at
  // most (blended once with the largest coverage), never beyond it as a second blend would make
  // a half-transparent colour.
  kv::PictureCanvas canvas(20, 20, kBlack);
  const std::vector<float> xs{2, 10, 18}, ys{18, 3, 18};
  canvas.polyline(xs, ys, 1.0f, Rgba8{255, 255, 255, 128});
  const kv::RgbaPicture p = canvas.picture();
  int darkest_nonzero = 255, brightest = 0;
  for (int y = 0; y < 20; ++y)
    for (int x = 0; x < 20; ++x) {
      brightest = std::max(brightest, grey(p, x, y));
      if (grey(p, x, y) > 0) darkest_nonzero = std::min(darkest_nonzero, grey(p, x, y));
    }
  EXPECT_LE(brightest, 129) << "no pixel blended twice (that would be 192)";
  EXPECT_GE(brightest, 110) << "pixels on the line are nearly fully covered";
  EXPECT_LT(darkest_nonzero, 128) << "anti-aliased edges";
}

TEST(PictureCanvas, ARoundedRectangleShowsTheBackgroundInItsCorners) {
  kv::PictureCanvas canvas(20, 12, kBlack);
  canvas.fill_rounded_rect(0, 0, 20, 12, 3.0f, kWhite);
  const kv::RgbaPicture p = canvas.picture();
  EXPECT_EQ(grey(p, 0, 0), 0);
  EXPECT_EQ(grey(p, 19, 11), 0);
  EXPECT_EQ(grey(p, 10, 0), 255);
  EXPECT_EQ(grey(p, 0, 6), 255);
  EXPECT_EQ(grey(p, 10, 6), 255);
  EXPECT_GT(grey(p, 1, 1), 0);
}

TEST(PictureCanvas, ADiscIsRound) {
  kv::PictureCanvas canvas(12, 12, kBlack);
  canvas.disc(6.0f, 6.0f, 4.0f, kWhite);
  const kv::RgbaPicture p = canvas.picture();
  EXPECT_EQ(grey(p, 5, 5), 255);
  EXPECT_EQ(grey(p, 6, 3), 255);
  EXPECT_EQ(grey(p, 2, 2), 0) << "outside the circle though inside its box";
  EXPECT_EQ(grey(p, 11, 6), 0);
}

// --- timeline -----------------------------------------------------------------------------------

// A timeline of 200 x 60 pixels: curve row 0-38, keys 38-50, added/removed 50-56, strip 56-60.
kv::TimelinePictureInput timeline_input() {
  kv::TimelinePictureInput in;
  in.width = 200;
  in.height = 60;
  in.background = kTrack;
  in.grid_colour = Rgba8{50, 53, 60, 255};
  in.grid_y0 = 0.5f;
  in.grid_y1 = 38.5f;
  in.curve_x0 = 0;
  in.curve_step = 1;
  in.curve_colour = kOrange;
  in.strip_y0 = 56;
  in.strip_y1 = 60;
  in.key_top = 40;
  in.key_bottom = 47;
  in.diff_y0 = 50.5f;
  in.diff_y1 = 56.5f;
  in.added_top = 51;
  in.removed_colour = kRed;
  in.added_colour = kGreen;
  return in;
}

TEST(TimelinePicture, TheErrorCurveLiesOnItsRowsAtKnownColumns) {
  kv::TimelinePictureInput in = timeline_input();
  // A known error series as the panel scales it: low (y 30.5) for columns 0-99, high (y 8.5)
  // from 100 on.
  in.curve_y.assign(200, 30.5f);
  std::fill(in.curve_y.begin() + 100, in.curve_y.end(), 8.5f);
  const kv::RgbaPicture p = kv::rasterize_timeline(in);
  ASSERT_EQ(p.width, 200);
  ASSERT_EQ(p.height, 60);
  for (int column : {10, 50, 97}) {
    EXPECT_EQ(p.pixel(column, 30), kOrange) << column;
    EXPECT_EQ(p.pixel(column, 8), kTrack) << column;
    EXPECT_EQ(p.pixel(column, 28), kTrack) << column << ": one pixel thick";
  }
  // (Column 199's point is the pixel's left edge, where the curve ends: half covered, as ImGui's.)
  for (int column : {101, 150, 198}) {
    EXPECT_EQ(p.pixel(column, 8), kOrange) << column;
    EXPECT_EQ(p.pixel(column, 30), kTrack) << column;
  }
  // The step between columns 99 and 100 is drawn: the curve stays connected.
  for (int y = 11; y < 28; ++y) EXPECT_NE(p.pixel(99, y), kTrack) << "the step at row " << y;
  EXPECT_EQ(p.pixel(50, 45), kTrack) << "nothing drawn in the key row";
}

TEST(TimelinePicture, MarkersStripAndChangesAreWhereTheirKeysAre) {
  kv::TimelinePictureInput in = timeline_input();
  in.keys = {{40.5f, kWhite}, {120.5f, kGreen}};
  in.strip = {{0, 60, kRed}, {60, 200, kGreen}};
  in.removed_x = {80.5f};
  in.added_left = {118};
  in.grid_x = {150.5f};
  const kv::RgbaPicture p = kv::rasterize_timeline(in);
  EXPECT_EQ(p.pixel(40, 45), kWhite) << "inside the marker";
  EXPECT_EQ(p.pixel(44, 42), kTrack) << "beside the apex";
  EXPECT_EQ(p.pixel(46, 45), kTrack);
  EXPECT_EQ(p.pixel(120, 45), kGreen);
  EXPECT_EQ(p.pixel(59, 57), kRed);
  EXPECT_EQ(p.pixel(60, 57), kGreen) << "the runs meet on whole pixels";
  EXPECT_EQ(p.pixel(80, 53), kRed) << "the cross's centre";
  EXPECT_EQ(p.pixel(80, 51), kTrack) << "between its arms";
  for (int x = 118; x < 123; ++x)
    for (int y = 51; y < 56; ++y) EXPECT_EQ(p.pixel(x, y), kGreen) << "the added key's square " << x << "," << y;
  EXPECT_EQ(p.pixel(123, 53), kTrack);
  EXPECT_EQ(p.pixel(150, 20), in.grid_colour);
  EXPECT_EQ(p.pixel(150, 45), kTrack) << "the grid stays in the curve's row";
}

TEST(TimelinePicture, GlitchBarsCoverTheirFramesAndOneFrameShowsTwoUnitsWide) {
  kv::TimelinePictureInput in = timeline_input();
  const kv::Rgba8 orange{255, 150, 40, 255};
  in.glitches = {{30.0f, 36.0f}, {100.0f, 100.5f}};  // three frames at 2 px per frame; one at 0.5 px
  in.glitch_y0 = 2;
  in.glitch_y1 = 6;
  in.glitch_colour = orange;
  const kv::RgbaPicture p = kv::rasterize_timeline(in);
  for (int x = 30; x < 36; ++x) EXPECT_EQ(p.pixel(x, 4), orange) << x;
  EXPECT_EQ(p.pixel(29, 4), kTrack);
  EXPECT_EQ(p.pixel(36, 4), kTrack);
  EXPECT_EQ(p.pixel(33, 1), kTrack) << "above the bar";
  EXPECT_EQ(p.pixel(33, 6), kTrack) << "below the bar";
  EXPECT_EQ(p.pixel(99, 4), orange) << "a one-frame glitch is two units wide";
  EXPECT_EQ(p.pixel(100, 4), orange);
  // Without glitches nothing of that colour is drawn.
  in.glitches.clear();
  const kv::RgbaPicture none = kv::rasterize_timeline(in);
  EXPECT_EQ(none.pixel(33, 4), kTrack);
}

TEST(TimelinePicture, AtTwiceTheScaleMarkersAreTwiceAsLarge) {
  kv::TimelinePictureInput one = timeline_input();
  one.keys = {{40.5f, kWhite}};
  kv::TimelinePictureInput two = one;
  two.width *= 2;
  two.height *= 2;
  two.scale = 2;
  two.keys = {{81.0f, kWhite}};
  two.key_top = 80;
  two.key_bottom = 94;
  const auto count = [](const kv::RgbaPicture& p) {
    int n = 0;
    for (int y = 0; y < p.height; ++y)
      for (int x = 0; x < p.width; ++x) n += p.pixel(x, y) == kWhite ? 1 : 0;
    return n;
  };
  const int small = count(kv::rasterize_timeline(one)), large = count(kv::rasterize_timeline(two));
  EXPECT_GT(small, 10);
  EXPECT_NEAR(static_cast<double>(large) / small, 4.0, 1.0);
}

// --- the tiled cache ----------------------------------------------------------------------------

TEST(TiledPicture, AChangeCountsARevisionForExactlyTheTilesWhosePixelsChanged) {
  kv::TimelinePicture cache;
  kv::TimelinePictureInput in = timeline_input();
  in.curve_y.assign(200, 30.5f);
  in.keys = {{40.5f, kWhite}, {150.5f, kWhite}};
  EXPECT_TRUE(kv::update_picture(cache, in)) << "the first picture";
  ASSERT_EQ(cache.tiles.tile_count(), 7);  // 200 pixels in tiles of 32
  const std::vector<std::uint32_t> first = cache.tiles.tile_revision;
  EXPECT_EQ(first, std::vector<std::uint32_t>(7, 0));

  EXPECT_FALSE(kv::update_picture(cache, in)) << "the same input again";
  EXPECT_EQ(cache.tiles.tile_revision, first);

  // The key at 150.5 (tile 4) moves to 170.5 (tile 5): those two tiles change, no other.
  in.keys[1].x = 170.5f;
  EXPECT_TRUE(kv::update_picture(cache, in));
  EXPECT_EQ(cache.tiles.tile_revision, (std::vector<std::uint32_t>{0, 0, 0, 0, 1, 1, 0}));
  EXPECT_EQ(cache.tiles.picture, kv::rasterize_timeline(in)) << "the cache shows the input";

  // An input that differs but draws the same pixels (the colour of a grid it has no line of) is
  // rasterized again but counts no revision.
  const std::vector<std::uint32_t> moved = cache.tiles.tile_revision;
  kv::TimelinePictureInput same_pixels = in;
  same_pixels.grid_colour = kRed;
  EXPECT_FALSE(kv::update_picture(cache, same_pixels));
  EXPECT_EQ(cache.tiles.tile_revision, moved);

  // A new size starts every tile again.
  in.width = 100;
  EXPECT_TRUE(kv::update_picture(cache, in));
  EXPECT_EQ(cache.tiles.tile_revision, std::vector<std::uint32_t>(4, 0));
  EXPECT_EQ(cache.tiles.picture.width, 100);
}

// --- threshold panel ----------------------------------------------------------------------------

TEST(ThresholdPicture, TrackCurveAndMinimumAreDrawn) {
  kv::ThresholdPictureInput in;
  in.width = 120;
  in.height = 60;
  in.panel_background = kBlack;
  in.track_colour = kTrack;
  in.track_rounding = 3;
  in.curve_colour = Rgba8{66, 150, 250, 255};
  in.curve_y.assign(120, 50.0f);
  in.has_minimum = true;
  in.minimum_colour = kOrange;
  in.minimum_x = 60;
  in.minimum_y = 50;
  in.minimum_line_x = 60.5f;
  in.minimum_line_y0 = 14.5f;
  in.minimum_line_y1 = 50.5f;
  const kv::RgbaPicture p = kv::rasterize_threshold(in);
  EXPECT_EQ(p.pixel(0, 0), kBlack) << "the rounded corner shows the panel";
  EXPECT_EQ(p.pixel(5, 5), kTrack);
  EXPECT_EQ(p.pixel(20, 49), in.curve_colour) << "two pixels thick, centred on y = 50";
  EXPECT_EQ(p.pixel(20, 50), in.curve_colour);
  EXPECT_EQ(p.pixel(20, 46), kTrack);
  EXPECT_EQ(p.pixel(60, 30), kOrange) << "the minimum's line";
  EXPECT_EQ(p.pixel(59, 49), kOrange) << "the minimum's dot";
  in.has_minimum = false;
  EXPECT_EQ(kv::rasterize_threshold(in).pixel(60, 30), kTrack);
}

// --- the real timeline --------------------------------------------------------------------------

class TimelinePanelPicture : public ::testing::Test {
 protected:
  void SetUp() override {
    kv::LoadResult loaded = kv::load_clip_file(std::string(KEYSCOPE_CMU_DIR) + "/01_01.bvh");
    ASSERT_TRUE(loaded.clip) << loaded.error;
    state.set_clip(loaded.clip);
    ui.prefs.hide_timings = true;
  }
  kv::ViewerState state{kv::load_clip_file, kv::library_extractor()};
  kv::UiState ui;
};

TEST_F(TimelinePanelPicture, ThePictureCoversTheTrackInFramebufferPixelsAtAnyWidthAndScale) {
  for (const auto& [width, scale] : {std::pair{1280, 1.0f}, std::pair{900, 1.0f}, std::pair{800, 2.0f}, std::pair{1000, 1.5f}}) {
    keyscope::test::UiDriver driver(state, ui, width, 720);
    ImGui::GetIO().DisplayFramebufferScale = ImVec2(scale, scale);
    driver.frame();
    driver.frame();
    const kv::TimelineGeometry& tl = ui.caches.timeline;
    const kv::RgbaPicture& picture = ui.caches.timeline_picture.tiles.picture;
    EXPECT_NEAR(picture.width, tl.width * scale, 1.0) << width << " at " << scale;
    EXPECT_NEAR(picture.height, (tl.y_end - tl.y_curve) * scale, 1.0) << width << " at " << scale;
    // The markers at the keys' columns, in framebuffer pixels (the first key's marker, in the
    // middle of the key row).
    const int key = state.extraction().keys.at(1);
    const int left = static_cast<int>(std::ceil(tl.x0 * scale - 0.5f));
    const int top = static_cast<int>(std::ceil(tl.y_curve * scale - 0.5f));
    // Placed where the track's fill took its first pixel (the host copies it there).
    EXPECT_TRUE(ui.caches.timeline_picture.shown);
    EXPECT_EQ(ui.caches.timeline_picture.left, left);
    EXPECT_EQ(ui.caches.timeline_picture.top, top);
    const int x = static_cast<int>(std::floor(tl.x_of_frame(key) * scale)) - left;
    const int y = static_cast<int>(std::floor((tl.y_keys + 11.0f) * scale)) - top;
    EXPECT_NE(picture.pixel(x, y), ui.caches.timeline_picture.input.background) << width << " at " << scale;
  }
}

TEST_F(TimelinePanelPicture, ThePictureChangesExactlyWhenWhatItShowsChanges) {
  keyscope::test::UiDriver driver(state, ui);
  driver.frame();
  const auto revisions = [&] { return ui.caches.timeline_picture.tiles.tile_revision; };
  const std::vector<std::uint32_t> start = revisions();
  ASSERT_FALSE(start.empty());
  state.playback().seek(900);  // the cursor is no part of the picture
  driver.frame();
  driver.frame();
  EXPECT_EQ(revisions(), start) << "a seek";
  state.select_cluster(3);  // dims the strip outside cluster 3
  driver.frame();
  EXPECT_NE(revisions(), start) << "a selected cluster";
  const std::vector<std::uint32_t> selected = revisions();
  const int joint = kv::first_turning_joint(state.clip()->motion);
  ASSERT_GE(joint, 0);
  state.set_joint_weight(joint, state.request().joint_weights[static_cast<std::size_t>(joint)] * 0.5);
  ASSERT_FALSE(state.added_keys().empty() && state.removed_keys().empty());
  driver.frame();
  EXPECT_NE(revisions(), selected) << "a weight change";
  EXPECT_EQ(ui.caches.timeline_picture.tiles.picture, kv::rasterize_timeline(ui.caches.timeline_picture.input));
}

TEST_F(TimelinePanelPicture, WithoutAClipNoPictureIsShown) {
  kv::ViewerState empty{kv::load_clip_file, kv::library_extractor()};
  kv::UiState fresh;
  keyscope::test::UiDriver driver(empty, fresh);
  driver.frame();
  EXPECT_FALSE(fresh.caches.timeline_picture.shown);
  EXPECT_FALSE(fresh.caches.threshold_picture.shown) << "no dispersion curve without a clip";
}

// The pictures' inputs are built without ImGui (on the run thread too): the cluster colours
// convert to the bytes ImGui's own conversion gives, dimmed or not.
TEST(PictureInputs, SceneColoursConvertAsImGuiConvertsThem) {
  for (int cluster = -1; cluster < 12; ++cluster)
    for (float alpha : {1.0f, 0.25f}) {
      const kv::Rgba c = kv::cluster_colour(cluster);
      const ImU32 imgui = ImGui::ColorConvertFloat4ToU32(ImVec4(c[0], c[1], c[2], c[3] * alpha));
      const kv::Rgba8 expected{static_cast<std::uint8_t>(imgui & 0xFF), static_cast<std::uint8_t>((imgui >> 8) & 0xFF),
                               static_cast<std::uint8_t>((imgui >> 16) & 0xFF),
                               static_cast<std::uint8_t>((imgui >> 24) & 0xFF)};
      EXPECT_EQ(kv::rgba8_of(c, alpha), expected) << cluster << " at " << alpha;
    }
}

// --- the pictures a background run prepares, in the frame that swaps its result in ----------------

class PreparedPanelPictures : public ::testing::Test {
 protected:
  static kv::RunScheduling in_the_background() {
    kv::RunScheduling scheduling;
    scheduling.wait_ms = 0.0;
    scheduling.long_wait_ms = 0.0;
    return scheduling;
  }
  void SetUp() override {
    loaded = kv::load_clip_file(std::string(KEYSCOPE_CMU_DIR) + "/01_01.bvh");
    ASSERT_TRUE(loaded.clip) << loaded.error;
    ui.prefs.hide_timings = true;
  }
  // A weight change whose result is swapped in before any frame draws (its run prepared the
  // pictures for the layouts of the frame before the change).
  void change_weight_and_wait() {
    const int joint = kv::first_turning_joint(state.clip()->motion);
    ASSERT_GE(joint, 0);
    state.set_joint_weight(joint, state.request().joint_weights[static_cast<std::size_t>(joint)] * 0.5);
    state.finish_runs();
    ASSERT_FALSE(state.run_pending());
  }
  // Each picture equals a rasterize of its input, done here.
  void expect_directly_rasterized_pixels(const char* which) {
    EXPECT_EQ(ui.caches.timeline_picture.tiles.picture, kv::rasterize_timeline(ui.caches.timeline_picture.input))
        << which;
    EXPECT_EQ(ui.caches.threshold_picture.tiles.picture, kv::rasterize_threshold(ui.caches.threshold_picture.input))
        << which;
  }
  kv::LoadResult loaded;
  kv::ViewerState state{kv::load_clip_file, kv::library_extractor(), in_the_background()};
  kv::UiState ui;
};

TEST_F(PreparedPanelPictures, TheSwapFrameInstallsThePicturesItsRunRasterizedWhenTheLayoutStayed) {
  keyscope::test::UiDriver driver(state, ui);  // its first frame hands the layouts over
  state.set_clip(loaded.clip);
  const kv::TimelinePicture& timeline = ui.caches.timeline_picture;
  const kv::ThresholdPicture& threshold = ui.caches.threshold_picture;
  // The window's frames: the result lands in one of them, whole (the ones before it draw the
  // clip without a result).
  bool swapped = false;
  std::uint64_t counts_before[4] = {};
  for (int i = 0; i < 20000 && !swapped; ++i) {
    swapped = state.poll_runs();
    counts_before[0] = timeline.install_count;
    counts_before[1] = timeline.rasterize_count;
    counts_before[2] = threshold.install_count;
    counts_before[3] = threshold.rasterize_count;
    driver.frame();
    if (!swapped) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  ASSERT_TRUE(swapped);
  EXPECT_EQ(timeline.install_count, counts_before[0] + 1);
  EXPECT_EQ(timeline.rasterize_count, counts_before[1]) << "the frame that swapped the result in rasterized the timeline";
  EXPECT_EQ(threshold.install_count, counts_before[2] + 1);
  EXPECT_EQ(threshold.rasterize_count, counts_before[3])
      << "the frame that swapped the result in rasterized the threshold curve";
  expect_directly_rasterized_pixels("the first result");

  // A change that marks keys added and removed, with a cluster selected.
  state.select_cluster(2);
  driver.frame();
  EXPECT_EQ(timeline.rasterize_count, counts_before[1] + 1) << "a selection is the frame's to draw";
  const std::uint64_t installs = timeline.install_count, rasterized = timeline.rasterize_count;
  const std::uint64_t threshold_installs = threshold.install_count, threshold_rasterized = threshold.rasterize_count;
  change_weight_and_wait();
  ASSERT_FALSE(state.added_keys().empty() && state.removed_keys().empty());
  driver.frame();
  EXPECT_EQ(timeline.install_count, installs + 1);
  EXPECT_EQ(timeline.rasterize_count, rasterized);
  EXPECT_EQ(threshold.install_count, threshold_installs + 1);
  EXPECT_EQ(threshold.rasterize_count, threshold_rasterized);
  EXPECT_FALSE(timeline.input.added_left.empty() && timeline.input.removed_x.empty());
  expect_directly_rasterized_pixels("a weight change's result");
}

TEST_F(PreparedPanelPictures, ALayoutThatChangedMeanwhileIsRasterizedInTheSwapFrame) {
  keyscope::test::UiDriver driver(state, ui);
  state.set_clip(loaded.clip);
  state.finish_runs();
  driver.frame();
  const kv::TimelinePicture& timeline = ui.caches.timeline_picture;
  const kv::ThresholdPicture& threshold = ui.caches.threshold_picture;
  ASSERT_EQ(timeline.rasterize_count + timeline.install_count, 1u);
  // The run prepares for this layout; the frame that swaps its result in draws at twice the scale.
  change_weight_and_wait();
  const kv::PreparedPictures* prepared = state.prepared_pictures();
  ASSERT_NE(prepared, nullptr);
  ASSERT_TRUE(prepared->timeline && prepared->threshold);
  const std::uint64_t installs = timeline.install_count, threshold_installs = threshold.install_count;
  const std::uint64_t rasterized = timeline.rasterize_count, threshold_rasterized = threshold.rasterize_count;
  ImGui::GetIO().DisplayFramebufferScale = ImVec2(2.0f, 2.0f);
  driver.frame();
  EXPECT_EQ(timeline.install_count, installs);
  EXPECT_EQ(timeline.rasterize_count, rasterized + 1);
  EXPECT_EQ(threshold.install_count, threshold_installs);
  EXPECT_EQ(threshold.rasterize_count, threshold_rasterized + 1);
  EXPECT_NE(timeline.input, prepared->timeline->input);
  EXPECT_EQ(timeline.input.scale, 2.0f);
  EXPECT_GT(timeline.tiles.picture.width, prepared->timeline->picture.width);
  expect_directly_rasterized_pixels("a changed scale");
}

}  // namespace
