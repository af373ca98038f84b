// What the viewport draws for a state, without pixels: the skeletons, where, and their colours.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <memory>
#include <utility>

#include "viewer/scene.hpp"
#include "viewer/ui.hpp"
#include "viewer/viewer_state.hpp"

namespace kv = keyscope::viewer;

namespace {

// A two-point skeleton (root at the origin, a child 10 units up) over 5 frames; the fake
// extraction's reconstruction moves the child by 2 units (x) on frame 3 only.
kv::ViewerState make_state() {
  auto clip = std::make_shared<kv::LoadedClip>();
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
  extractor.run = [](const kv::LoadedClip& c, const kv::ExtractionRequest&, const kv::ExtractionView*) {
    kv::ExtractionView view;
    view.keys = {0, 4};
    auto run = std::make_shared<keyscope::analysis::Run>();
    run->keys = view.keys;
    run->reconstruction = c.positions;
    run->reconstruction(3, 3) += 2.0;
    view.run = std::move(run);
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

// Rectangles tile a region when none overlaps another, each lies inside it and their areas add
// up to its area.
::testing::AssertionResult tile(const kv::PixelRect& region, std::initializer_list<kv::PixelRect> parts) {
  const auto overlap = [](const kv::PixelRect& a, const kv::PixelRect& b) {
    const float w = std::min(a.x + a.width, b.x + b.width) - std::max(a.x, b.x);
    const float h = std::min(a.y + a.height, b.y + b.height) - std::max(a.y, b.y);
    return w > 1e-3f && h > 1e-3f;
  };
  double area = 0;
  for (auto a = parts.begin(); a != parts.end(); ++a) {
    if (a->width <= 0 || a->height <= 0) return ::testing::AssertionFailure() << "part " << a - parts.begin() << " is empty";
    if (a->x < region.x - 1e-3f || a->y < region.y - 1e-3f || a->x + a->width > region.x + region.width + 1e-3f ||
        a->y + a->height > region.y + region.height + 1e-3f)
      return ::testing::AssertionFailure() << "part " << a - parts.begin() << " reaches outside";
    for (auto b = a + 1; b != parts.end(); ++b)
      if (overlap(*a, *b))
        return ::testing::AssertionFailure() << "parts " << a - parts.begin() << " and " << b - parts.begin() << " overlap";
    area += static_cast<double>(a->width) * a->height;
  }
  const double whole = static_cast<double>(region.width) * region.height;
  if (std::abs(area - whole) > 1e-3 * whole)
    return ::testing::AssertionFailure() << "the parts cover " << area << " of " << whole;
  return ::testing::AssertionSuccess();
}

TEST(Layout, PanelsTileTheDisplayWithoutOverlap) {
  for (const auto& [w, h] : {std::pair{1280.0f, 720.0f}, std::pair{1920.0f, 1080.0f}, std::pair{800.0f, 600.0f}}) {
    const kv::Layout l = kv::compute_layout(w, h);
    EXPECT_TRUE(tile({0, 0, w, h}, {l.toolbar, l.left, l.viewport, l.right, l.timeline, l.status})) << w << "x" << h;
    EXPECT_TRUE(tile(l.left, {l.weights, l.method})) << w << "x" << h;
    EXPECT_TRUE(tile(l.right, {l.threshold, l.clusters, l.reconstruction})) << w << "x" << h;
  }
  const kv::Layout l = kv::compute_layout(1280, 720);
  EXPECT_GT(l.viewport.width, 500.0f);
  EXPECT_GT(l.viewport.height, 300.0f);
}
