// The renderer's input from the motion model (keyscope/render/motion_pose.hpp, no GL): a clip's
// points at a frame through forward kinematics, the frame clamped, the rest pose of a clip
// without frames, rows of precomputed positions, and the clip's scale from the units guess.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "keyscope/motion/bvh_reader.hpp"
#include "keyscope/motion/forward_kinematics.hpp"
#include "keyscope/render/motion_pose.hpp"

namespace keyscope::render {
namespace {

// A root moving along X (1 unit a frame) with a child 180 units up and an end site above it.
motion::Clip tall_clip(int frames) {
  std::string text =
      "HIERARCHY\nROOT r\n{\n  OFFSET 0 0 0\n  CHANNELS 1 Xposition\n  JOINT c\n  {\n    OFFSET 0 180 0\n"
      "    CHANNELS 0\n    End Site\n    {\n      OFFSET 0 1 0\n    }\n  }\n}\nMOTION\nFrames: " +
      std::to_string(frames) + "\nFrame Time: 0.1\n";
  for (int f = 0; f < frames; ++f) text += std::to_string(f) + "\n";
  motion::BvhReadResult result = motion::read_bvh(text, "tall.bvh");
  EXPECT_TRUE(result.ok());
  return result.ok() ? std::move(*result.clip) : motion::Clip{};
}

TEST(MotionPose, AFrameOfTheClipThroughForwardKinematicsClamped) {
  const motion::Clip clip = tall_clip(3);
  MotionPose pose(clip, 1);
  ASSERT_EQ(pose.joints().size(), 3u);
  EXPECT_EQ(pose.joints()[0], glm::vec3(1, 0, 0));
  EXPECT_EQ(pose.joints()[1], glm::vec3(1, 180, 0));
  EXPECT_EQ(pose.joints()[2], glm::vec3(1, 181, 0));
  EXPECT_EQ(std::vector<int>(pose.parents().begin(), pose.parents().end()), (std::vector<int>{-1, 0, 1}));
  pose.set_frame(clip, 99);  // past the end: the last frame
  EXPECT_EQ(pose.joints()[0], glm::vec3(2, 0, 0));
  pose.set_frame(clip, -5);  // before the start: the first
  EXPECT_EQ(pose.joints()[0], glm::vec3(0, 0, 0));
  const SkeletonDraw draw = pose.draw();
  EXPECT_EQ(draw.joints.data(), pose.joints().data());
  EXPECT_EQ(draw.parents.data(), pose.parents().data());
}

TEST(MotionPose, AClipWithoutFramesShowsItsRestPose) {
  const MotionPose pose(tall_clip(0), 0);
  ASSERT_EQ(pose.joints().size(), 3u);
  EXPECT_EQ(pose.joints()[1], glm::vec3(0, 180, 0));
  EXPECT_EQ(pose.joints()[2], glm::vec3(0, 181, 0));
}

TEST(MotionPose, RowsOfPrecomputedPositionsAndTooFewColumnsGiveTheOrigin) {
  const motion::Clip clip = tall_clip(4);
  const motion::PositionMatrix positions = motion::world_positions_all_frames(clip);
  MotionPose pose;
  pose.set_from_positions(clip, positions, 2);
  EXPECT_EQ(pose.joints()[1], glm::vec3(2, 180, 0));
  pose.set_from_positions(clip, positions, 10);  // clamped to the last row
  EXPECT_EQ(pose.joints()[0], glm::vec3(3, 0, 0));
  pose.set_from_positions(clip, positions.leftCols(3), 2);
  ASSERT_EQ(pose.joints().size(), 3u);
  for (const glm::vec3& joint : pose.joints()) EXPECT_EQ(joint, glm::vec3(0.0f));
}

TEST(MotionPose, MetresPerUnitFollowTheUnitsGuess) {
  EXPECT_FLOAT_EQ(metres_per_unit(tall_clip(1)), 0.01f);  // 181 units tall: centimetres
}

}  // namespace
}  // namespace keyscope::render
