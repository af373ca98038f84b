// The renderer on real CMU clips (read by the motion model, posed by its forward kinematics):
// screenshot tests at fixed frames, scaled by the units guess.
#include <gtest/gtest.h>

#include <array>
#include <filesystem>
#include <string>

#include "../motion/channel_rewrite.hpp"
#include "golden.hpp"
#include "keyscope/motion/bvh_reader.hpp"
#include "keyscope/render/motion_pose.hpp"
#include "keyscope/render/offscreen_context.hpp"
#include "keyscope/render/skeleton_renderer.hpp"

namespace keyscope::render {
namespace {

const Tolerance kScreenshotTolerance{16, 0.002};

motion::Clip read_clip(const std::string& name) {
  const std::string path = std::string(KEYSCOPE_CMU_DIR) + "/" + name + ".bvh";
  motion::BvhReadResult result = motion::read_bvh_file(path);
  if (!result.ok()) throw std::runtime_error(path + ": " + result.error->message);
  return std::move(*result.clip);
}

// The clip at a frame, framed from the front-left, feet on the ground plane of the clip.
Image render_clip_frame(OffscreenContext& context, SkeletonRenderer& renderer, const motion::Clip& clip,
                        int frame) {
  const MotionPose pose(clip, frame);
  const std::array skeletons{pose.draw()};
  SceneOptions scene;
  scene.metres_per_unit = metres_per_unit(clip);
  const Bounds box = skeleton_bounds(skeletons[0], scene.metres_per_unit);
  scene.ground_height = 0.0f;
  OrbitCamera camera;
  camera.yaw = 0.5f;
  camera.pitch = 0.22f;
  camera.frame(box, static_cast<float>(context.width()) / static_cast<float>(context.height()));
  renderer.render({0, 0, context.width(), context.height()}, camera, scene, skeletons);
  return context.read_pixels();
}

TEST(CmuPose, UnitsGuessScalesTheCmuFigureToAPersonsHeight) {
  const motion::Clip clip = read_clip("01_01");
  EXPECT_NEAR(metres_per_unit(clip), 0.0254 / 0.45, 1e-4);
  const MotionPose pose(clip, 0);
  const Bounds box = skeleton_bounds(pose.draw(), metres_per_unit(clip));
  EXPECT_GT(box.size().y, 1.4f);
  EXPECT_LT(box.size().y, 2.1f);
  EXPECT_EQ(pose.joints().size(), clip.joints.size());
}

TEST(CmuPose, PrecomputedPositionsGiveTheSamePose) {
  const motion::Clip clip = read_clip("01_03");
  const motion::PositionMatrix all = motion::world_positions_all_frames(clip);
  MotionPose from_fk(clip, 1234);
  MotionPose from_matrix;
  from_matrix.set_from_positions(clip, all, 1234);
  ASSERT_EQ(from_fk.joints().size(), from_matrix.joints().size());
  for (std::size_t j = 0; j < from_fk.joints().size(); ++j) {
    EXPECT_NEAR(glm::distance(from_fk.joints()[j], from_matrix.joints()[j]), 0.0f, 1e-3f) << j;
  }
  EXPECT_EQ(from_fk.parents()[0], -1);
}

TEST(ScreenshotCmu, Clip01_01AtFixedFrames) {
  const motion::Clip clip = read_clip("01_01");
  OffscreenContext context(640, 360);
  SkeletonRenderer renderer;
  for (const int frame : {1, 900, 2000}) {
    EXPECT_MATCHES_GOLDEN(render_clip_frame(context, renderer, clip, frame), "cmu_01_01_frame" + std::to_string(frame),
                          kScreenshotTolerance);
  }
}

TEST(ScreenshotCmu, Clip01_03AndBoxingToes) {
  OffscreenContext context(640, 360);
  SkeletonRenderer renderer;
  EXPECT_MATCHES_GOLDEN(render_clip_frame(context, renderer, read_clip("01_03"), 3000), "cmu_01_03_frame3000",
                        kScreenshotTolerance);
  EXPECT_MATCHES_GOLDEN(render_clip_frame(context, renderer, read_clip("Boxing_Toes"), 1500),
                        "boxing_toes_frame1500", kScreenshotTolerance);
}

// 01_01 written with position channels on every joint, each holding the joint's OFFSET (the
// layout of the Bandai Namco and Mixamo-style exports; tests/motion/channel_rewrite.hpp), read
// back with the default reading (replace): a person, in the very pose of the original. Its golden,
// and the original clip's golden of the same frame within the same tolerance (a reading that adds
// the channels to OFFSET would draw a figure twice as tall).
TEST(ScreenshotCmu, SixChannelsOnEveryJointDrawTheOriginalPerson) {
  const motion::Clip six = motion::testing::with_position_channels_everywhere(read_clip("01_01"));
  ASSERT_EQ(six.channel_count, 6 * six.joint_count());
  OffscreenContext context(640, 360);
  SkeletonRenderer renderer;
  const Image picture = render_clip_frame(context, renderer, six, 900);
  EXPECT_MATCHES_GOLDEN(picture, "cmu_01_01_six_channels_frame900", kScreenshotTolerance);
  const std::filesystem::path beside = test::screenshot_dir() / "six_channels_against_the_original";
  std::filesystem::create_directories(beside);
  EXPECT_TRUE(test::matches_golden_in(test::golden_dir(), beside, picture, "cmu_01_01_frame900", kScreenshotTolerance,
                                      /*update=*/false));
}

}  // namespace
}  // namespace keyscope::render
