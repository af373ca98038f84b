// What the viewport draws for a state, without pixels: the skeletons, where, and their colours.
#include <gtest/gtest.h>

#include <memory>

#include "viewer/scene.hpp"
#include "viewer/ui.hpp"
#include "viewer/viewer_state.hpp"

namespace kv = keyscope::viewer;

namespace {

// A two-point skeleton (root at the origin, a child 10 units up) over 5 frames; the fake
// extraction's reconstruction moves the child by 2 units (x) on frame 3 only.
kv::ViewerState make_state() {
  auto clip = std::make_shared<kv::ViewerClip>();
  clip->path = clip->name = "two.bvh";
  clip->motion.channels = keyscope::base::ChannelMatrix::Zero(5, 3);
  keyscope::base::JointChannels root;
  root.name = "Hips";
  root.rotation_column = {0, 1, 2};
  root.rotation_count = 3;
  clip->motion.joints = {root};
  clip->point_names = {"Hips", "End Site"};
  clip->point_parents = {-1, 0};
  clip->point_joint = {0, -1};
  clip->positions = kv::PositionMatrix::Zero(5, 6);
  clip->positions.col(4).setConstant(10.0);
  clip->units_to_cm = 1.0;
  kv::Extractor extractor;
  extractor.methods = {"isodata"};
  extractor.run = [](const kv::ViewerClip& c, const kv::ExtractionRequest&, const kv::ExtractionView*) {
    kv::ExtractionView view;
    view.keys = {0, 4};
    view.reconstruction = c.positions;
    view.reconstruction(3, 3) += 2.0;
    return view;
  };
  kv::ViewerState state([clip](const std::string&) { return kv::LoadResult{clip, ""}; }, extractor);
  state.open("two.bvh");
  return state;
}

}  // namespace

TEST(Scene, SideBySideDrawsTwoSkeletonsApart) {
  kv::ViewerState state = make_state();
  kv::SceneOptions options;
  options.reconstruction_view = kv::ReconstructionView::SideBySide;
  const kv::Scene scene = kv::build_scene(state, {}, options);
  ASSERT_EQ(scene.skeletons.size(), 2u);
  const float gap = scene.skeletons[1].points[0].x() - scene.skeletons[0].points[0].x();
  EXPECT_FLOAT_EQ(gap, kv::side_by_side_spacing(*state.clip()));
  EXPECT_GT(gap, 0.0f);
  EXPECT_EQ(scene.skeletons[0].parents, (std::vector<int>{-1, 0}));
}

TEST(Scene, OverlayPutsTheReconstructionOnAFadedOriginal) {
  kv::ViewerState state = make_state();
  kv::SceneOptions options;
  options.reconstruction_view = kv::ReconstructionView::Overlay;
  const kv::Scene scene = kv::build_scene(state, {}, options);
  ASSERT_EQ(scene.skeletons.size(), 2u);
  EXPECT_EQ(scene.skeletons[0].points[1], scene.skeletons[1].points[1]);
  EXPECT_LT(scene.skeletons[0].point_colours[1][3], 1.0f);

  options.reconstruction_view = kv::ReconstructionView::Off;
  EXPECT_EQ(kv::build_scene(state, {}, options).skeletons.size(), 1u);
}

TEST(Scene, ReconstructionBonesAreColouredByTheirPositionError) {
  kv::ViewerState state = make_state();
  kv::SceneOptions options;
  options.error_full_scale_cm = 2.0f;
  state.playback().seek(2);  // exact here
  kv::Scene exact = kv::build_scene(state, {}, options);
  EXPECT_EQ(exact.skeletons[1].point_colours[1], kv::error_colour(0.0f, 2.0f));
  state.playback().seek(3);  // 2 units = 2 cm off: full red
  kv::Scene off = kv::build_scene(state, {}, options);
  EXPECT_EQ(off.skeletons[1].point_colours[1], kv::error_colour(2.0f, 2.0f));
  EXPECT_GT(off.skeletons[1].point_colours[1][0], off.skeletons[1].point_colours[1][1]);  // red > green
  // The root did not move: still green.
  EXPECT_EQ(off.skeletons[1].point_colours[0], kv::error_colour(0.0f, 2.0f));
}

TEST(Scene, ErrorRampRunsGreenToRedAndClamps) {
  const auto green = kv::error_colour(0.0f, 10.0f);
  const auto red = kv::error_colour(10.0f, 10.0f);
  EXPECT_GT(green[1], green[0]);
  EXPECT_GT(red[0], red[1]);
  EXPECT_EQ(kv::error_colour(50.0f, 10.0f), red);
  EXPECT_EQ(kv::error_colour(-1.0f, 10.0f), green);
}

TEST(Scene, NeighbouringClustersGetDifferentColours) {
  for (int c = 0; c < 30; ++c) EXPECT_NE(kv::cluster_colour(c), kv::cluster_colour(c + 1));
}

TEST(Layout, PanelsTileTheDisplayWithoutOverlap) {
  const kv::Layout l = kv::compute_layout(1280, 720);
  EXPECT_FLOAT_EQ(l.left.width + l.viewport.width + l.right.width, 1280.0f);
  EXPECT_FLOAT_EQ(l.viewport.x, l.left.x + l.left.width);
  EXPECT_FLOAT_EQ(l.toolbar.height + l.viewport.height + l.timeline.height + l.status.height, 720.0f);
  EXPECT_GT(l.viewport.width, 500.0f);
  EXPECT_GT(l.viewport.height, 300.0f);
}
