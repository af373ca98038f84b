// The host drawing into a framebuffer that keeps its pixels (ViewerHost::set_persistent_framebuffer:
// a window presenting regions, an OSMesa buffer): each frame draws only the viewport and the
// panels' damaged boxes, in place. Through OSMesa: after every kind of change the picture is
// exactly what a fresh host draws, and no pixel outside the frame's changed boxes changed, so a
// window that presents only those boxes shows the whole frame.
#include <gtest/gtest.h>

#include <cstddef>
#include <iostream>
#include <string>
#include <vector>

#include "keyscope/render/image_compare.hpp"
#include "keyscope/render/offscreen_context.hpp"
#include "viewer/library_bridge.hpp"
#include "viewer/ui.hpp"
#include "viewer/viewer_host.hpp"
#include "viewer/viewer_state.hpp"

namespace kv = keyscope::viewer;
using keyscope::render::Image;

namespace {

constexpr int kWidth = 1280;
constexpr int kHeight = 720;
const std::string kClip0101 = std::string(KEYSCOPE_CMU_DIR) + "/01_01.bvh";

bool inside_any(const std::vector<kv::PixelBox>& boxes, int x, int y) {
  for (const kv::PixelBox& b : boxes)
    if (x >= b.x0 && x < b.x1 && y >= b.y0 && y < b.y1) return true;
  return false;
}

// The pixels of `after` outside `changed` that differ from `before` (top row first, RGBA).
long long changed_outside(const Image& before, const Image& after, const std::vector<kv::PixelBox>& changed) {
  long long count = 0;
  for (int y = 0; y < after.height; ++y)
    for (int x = 0; x < after.width; ++x) {
      const std::size_t at = (static_cast<std::size_t>(y) * static_cast<std::size_t>(after.width) + static_cast<std::size_t>(x)) * 4;
      bool same = true;
      for (int c = 0; c < 3; ++c) same = same && before.rgba[at + c] == after.rgba[at + c];
      if (!same && !inside_any(changed, x, y)) ++count;
    }
  return count;
}

class PersistentFramebuffer : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(state.open(kClip0101)) << state.load_error();
    state.playback().seek(400);
    ui.prefs.path_field = "01_01.bvh";
    ui.prefs.hide_timings = true;
    host = std::make_unique<kv::ViewerHost>(state, ui);
    host->set_persistent_framebuffer(true);
    host->frame(kWidth, kHeight, 0.0);
    host->frame(kWidth, kHeight, 0.0);
  }

  // One frame; checks that nothing outside its changed boxes changed, and that the boxes lie in
  // the framebuffer without overlapping.
  void frame_and_check(const char* when) {
    const Image before = context.read_pixels();
    host->frame(kWidth, kHeight, 0.0);
    const Image after = context.read_pixels();
    const std::vector<kv::PixelBox>& changed = host->changed_boxes();
    ASSERT_FALSE(changed.empty()) << when << ": the viewport is drawn every frame";
    for (std::size_t i = 0; i < changed.size(); ++i) {
      EXPECT_TRUE(changed[i].x0 >= 0 && changed[i].y0 >= 0 && changed[i].x1 <= kWidth && changed[i].y1 <= kHeight) << when;
      for (std::size_t j = i + 1; j < changed.size(); ++j)
        EXPECT_FALSE(changed[i].overlaps(changed[j])) << when << ": changed boxes " << i << " and " << j << " overlap";
    }
    EXPECT_EQ(changed_outside(before, after, changed), 0) << when << ": pixels changed outside the changed boxes";
  }

  // What a fresh host draws for the state now, all of it, through either path.
  Image fresh_picture(bool persistent) {
    kv::UiState same = ui;
    kv::ViewerHost fresh(state, same);
    fresh.set_persistent_framebuffer(persistent);
    for (int i = 0; i < 3; ++i) fresh.frame(kWidth, kHeight, 0.0);
    return context.read_pixels();
  }

  // The picture now against what a fresh host drawing everything in place draws for the same
  // state, exactly; the fresh host draws over the framebuffer, so the persistent one is told.
  void expect_fresh_picture(const char* when) {
    const Image kept = context.read_pixels();
    const Image fresh = fresh_picture(true);
    const keyscope::render::ImageComparison comparison = keyscope::render::compare_images(kept, fresh, {0, 0.0});
    EXPECT_TRUE(comparison.passed) << when << ": " << comparison.summary;
    host->invalidate_framebuffer();
    host->frame(kWidth, kHeight, 0.0);
    EXPECT_TRUE(keyscope::render::compare_images(context.read_pixels(), fresh, {0, 0.0}).passed)
        << when << ": a frame after invalidate_framebuffer() differs";
  }

  keyscope::render::OffscreenContext context{kWidth, kHeight};
  kv::ViewerState state{kv::load_clip_file, kv::library_extractor()};
  kv::UiState ui;
  std::unique_ptr<kv::ViewerHost> host;
};

}  // namespace

TEST_F(PersistentFramebuffer, AFrameWithoutChangeDrawsTheViewportOnly) {
  frame_and_check("still");
  EXPECT_EQ(host->last_redrawn_pixels(), 0);
  ASSERT_EQ(host->changed_boxes().size(), 1u);
  const kv::Layout layout = kv::compute_layout(kWidth, kHeight);
  const kv::PixelBox viewport = host->changed_boxes().front();
  EXPECT_NEAR(viewport.x0, layout.viewport.x, 1.0);
  EXPECT_NEAR(viewport.x1 - viewport.x0, layout.viewport.width, 1.0);
  expect_fresh_picture("still");
}

TEST_F(PersistentFramebuffer, EveryKindOfChangeGivesAFreshHostsPicture) {
  state.playback().seek(1700);
  frame_and_check("seek");
  EXPECT_GT(host->last_redrawn_pixels(), 0);
  EXPECT_LT(host->last_redrawn_pixels(), kWidth * kHeight / 20) << "a seek redraws a few glyphs and the cursor";
  expect_fresh_picture("seek");

  state.select_cluster(5);
  frame_and_check("cluster");
  state.set_method("uniform");
  frame_and_check("method");
  ui.prefs.scene.reconstruction_view = kv::ReconstructionView::Overlay;
  frame_and_check("overlay");
  frame_and_check("overlay, again");
  expect_fresh_picture("changes");

  state.set_method("isodata");
  ui.prefs.scene.reconstruction_view = kv::ReconstructionView::SideBySide;
  frame_and_check("isodata");
  const int joint = kv::first_turning_joint(state.clip()->motion);
  ASSERT_GE(joint, 0);
  state.set_joint_weight(joint, state.request().joint_weights[static_cast<std::size_t>(joint)] * 0.5);
  ASSERT_FALSE(state.added_keys().empty() && state.removed_keys().empty()) << "the weight change moved no key";
  frame_and_check("weight");
  std::cout << "weight change: " << host->last_redrawn_pixels() << " panel pixels redrawn in place\n";
  EXPECT_LT(host->last_redrawn_pixels(), kWidth * kHeight / 3);
  expect_fresh_picture("weight");

  state.apply_weight_preset(kv::WeightPreset::NoFingersAndThumbs);
  frame_and_check("preset");
  expect_fresh_picture("preset");
}

// The first frame of a clip is drawn in its settled layout (ViewerHost::lay_out_unseen_once): the
// frame after it redraws no panel, where it used to redraw most of them at their scroll bars'
// new widths. The same after opening another clip, whose weights panel has other rows.
TEST(PersistentFramebufferFirstFrames, TheFrameAfterAClipsFirstRedrawsNoPanel) {
  keyscope::render::OffscreenContext context{kWidth, kHeight};
  kv::ViewerState state{kv::load_clip_file, kv::library_extractor()};
  ASSERT_TRUE(state.open(kClip0101)) << state.load_error();
  kv::UiState ui;
  ui.prefs.hide_timings = true;
  kv::ViewerHost host(state, ui);
  host.set_persistent_framebuffer(true);
  host.frame(kWidth, kHeight, 0.0);
  EXPECT_GT(host.last_redrawn_pixels(), kWidth * kHeight / 2) << "the first frame draws every panel";
  host.frame(kWidth, kHeight, 0.0);
  EXPECT_EQ(host.last_redrawn_pixels(), 0) << "the second frame of a clip redrew panels";

  ASSERT_TRUE(state.open(std::string(KEYSCOPE_CMU_DIR) + "/Boxing_Toes.bvh")) << state.load_error();
  host.frame(kWidth, kHeight, 0.0);
  EXPECT_GT(host.last_redrawn_pixels(), 0) << "a new clip's first frame redraws its panels";
  host.frame(kWidth, kHeight, 0.0);
  EXPECT_EQ(host.last_redrawn_pixels(), 0) << "the second frame of the new clip redrew panels";
}

// A viewport that moves (another window size: a new layout) redraws the whole picture.
TEST_F(PersistentFramebuffer, ANewSizeDrawsEverything) {
  host->frame(kWidth - 100, kHeight - 60, 0.0);
  EXPECT_EQ(host->last_redrawn_pixels() + host->changed_boxes().back().area(),
            static_cast<long long>(kWidth - 100) * (kHeight - 60));
}

// The two paths draw the same picture but for rounding: in place, ImGui blends into the
// framebuffer itself; through the layer, into an RGBA8 texture that is then copied. llvmpipe's
// blending rounds the edge pixels of rounded frames differently in the two (measured on 01_01: 88
// pixels of 921,600, by 1 in one channel).
TEST_F(PersistentFramebuffer, InPlaceAndLayerPicturesDifferOnlyByBlendRounding) {
  const Image in_place = fresh_picture(true);
  const Image layered = fresh_picture(false);
  const keyscope::render::ImageComparison comparison =
      keyscope::render::compare_images(in_place, layered, {1, 0.0005});
  EXPECT_TRUE(comparison.passed) << comparison.summary;
  std::cout << "in place vs layer: " << comparison.summary << "\n";
}

// Switching a host between the two paths on the go keeps the picture right.
TEST_F(PersistentFramebuffer, SwitchingPathsKeepsThePicture) {
  host->set_persistent_framebuffer(false);
  state.playback().seek(900);
  host->frame(kWidth, kHeight, 0.0);
  host->set_persistent_framebuffer(true);
  state.playback().seek(901);
  host->frame(kWidth, kHeight, 0.0);
  expect_fresh_picture("switched");
}
