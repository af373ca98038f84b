// The renderer's instances (engine/src/render/skeleton_instances.hpp, no GL): positions in
// metres, radii from the longest bone tapering to the child, zero-length bones as joints only,
// ghosts apart, shadow casters, colours in linear light, each figure's bounds, and the bones
// thick on screen first.
#include <gtest/gtest.h>

#include <vector>

#include <glm/glm.hpp>

#include "skeleton_instances.hpp"

namespace kd = keyscope::render::detail;
namespace kr = keyscope::render;

namespace {

// A chain: root at the origin, a zero-length joint on it, then joints 1 m and 0.1 m further up.
struct Chain {
  std::vector<glm::vec3> joints{{0, 0, 0}, {0, 0, 0}, {0, 1, 0}, {0, 1.1f, 0}};
  std::vector<int> parents{-1, 0, 1, 2};
  kr::SkeletonDraw draw() const {
    kr::SkeletonDraw d;
    d.joints = joints;
    d.parents = parents;
    return d;
  }
};

TEST(SkeletonInstances, BonesTaperFromTheLongestBonesRadiusAndZeroLengthOnesAreJoints) {
  const Chain chain;
  kd::SkeletonInstances instances;
  instances.add_skeleton(chain.draw(), 1.0f);
  ASSERT_EQ(instances.opaque.bones.size(), 2u);  // the zero-length bone 0 -> 1 is not drawn
  ASSERT_EQ(instances.opaque.joints.size(), 4u);
  EXPECT_TRUE(instances.ghosts.empty());
  const kd::Instance& long_bone = instances.opaque.bones[0];
  const kd::Instance& short_bone = instances.opaque.bones[1];
  const float base = 0.1f * 1.0f;  // a tenth of the longest bone (1 m), thickness 1
  EXPECT_EQ(glm::vec3(long_bone.start), glm::vec3(0, 0, 0));
  EXPECT_EQ(glm::vec3(long_bone.end), glm::vec3(0, 1, 0));
  EXPECT_FLOAT_EQ(long_bone.start.w, base);
  EXPECT_FLOAT_EQ(long_bone.end.w, base * 0.62f);
  // A short bone is at most 0.32 of its length thick.
  EXPECT_FLOAT_EQ(short_bone.start.w, 0.32f * glm::distance(chain.joints[2], chain.joints[3]));
  // Joint spheres hold the ends of their bones (1.3 times the thickest end there), and none is
  // thinner than 0.45 base: the root (its only bone has no length) and the thin tip.
  EXPECT_FLOAT_EQ(instances.opaque.joints[0].start.w, 0.45f * base);
  EXPECT_FLOAT_EQ(instances.opaque.joints[1].start.w, 1.3f * base);
  EXPECT_FLOAT_EQ(instances.opaque.joints[2].start.w, 1.3f * base * 0.62f);
  EXPECT_FLOAT_EQ(instances.opaque.joints[3].start.w, 0.45f * base);
  for (const kd::Instance& joint : instances.opaque.joints) EXPECT_EQ(joint.start, joint.end);
}

TEST(SkeletonInstances, PositionsAreOffsetThenScaledToMetres) {
  kr::SkeletonDraw draw;
  const std::vector<glm::vec3> joints{{1, 2, 3}, {1, 4, 3}};
  const std::vector<int> parents{-1, 0};
  draw.joints = joints;
  draw.parents = parents;
  draw.offset = {1, 0, 0};
  kd::SkeletonInstances instances;
  instances.add_skeleton(draw, 0.5f);
  ASSERT_EQ(instances.opaque.bones.size(), 1u);
  EXPECT_EQ(glm::vec3(instances.opaque.bones[0].start), glm::vec3(1, 1, 1.5f));
  EXPECT_EQ(glm::vec3(instances.opaque.bones[0].end), glm::vec3(1, 2, 1.5f));
}

TEST(SkeletonInstances, GhostsShadowCastersAndBoundsPerFigure) {
  const Chain chain;
  kd::SkeletonInstances instances;
  kr::SkeletonDraw ghost = chain.draw();
  ghost.opacity = 0.4f;
  ghost.offset = {3, 0, 0};
  kr::SkeletonDraw no_shadow = chain.draw();
  no_shadow.cast_shadow = false;
  instances.add_skeleton(chain.draw(), 1.0f);
  instances.add_skeleton(ghost, 1.0f);
  instances.add_skeleton(no_shadow, 1.0f);
  EXPECT_EQ(instances.opaque.bones.size(), 4u);  // the first and the third
  EXPECT_EQ(instances.ghosts.bones.size(), 2u);
  EXPECT_FLOAT_EQ(instances.ghosts.bones[0].color.a, 0.4f);
  // Casters: the bones of the first two figures only.
  ASSERT_EQ(instances.caster_ends, (std::vector<std::size_t>{2, 4}));
  EXPECT_EQ(instances.casters.size(), 4u);
  EXPECT_EQ(instances.casters[2].start.x, 3.0f);  // the ghost's, offset
  // Bounds: every joint sphere of each figure inside its own box.
  ASSERT_EQ(instances.figure_bounds.size(), 3u);
  const kr::Bounds& ghost_box = instances.figure_bounds[1];
  for (const kd::Instance& joint : instances.ghosts.joints) {
    const glm::vec3 centre(joint.start);
    EXPECT_TRUE(glm::all(glm::lessThanEqual(ghost_box.min, centre - joint.start.w)));
    EXPECT_TRUE(glm::all(glm::greaterThanEqual(ghost_box.max, centre + joint.start.w)));
  }
  instances.clear();
  EXPECT_TRUE(instances.opaque.empty() && instances.ghosts.empty());
  EXPECT_TRUE(instances.casters.empty() && instances.caster_ends.empty() && instances.figure_bounds.empty());
}

TEST(SkeletonInstances, ColoursAreLinearAndJointsMayFollowTheirBones) {
  const Chain chain;
  const std::vector<glm::vec3> colors{{0, 0, 0}, {0.5f, 0.5f, 0.5f}, {1.0f, 0.5f, 0.0f}, {0.2f, 0.4f, 0.6f}};
  kr::SkeletonDraw draw = chain.draw();
  draw.bone_colors = colors;
  draw.joint_color = {0.5f, 1.0f, 2.0f};  // past 1: clamped
  kd::SkeletonInstances instances;
  instances.add_skeleton(draw, 1.0f);
  EXPECT_EQ(instances.opaque.bones[0].color, glm::vec4(1.0f, 0.25f, 0.0f, 1.0f));  // bone ending at joint 2
  EXPECT_EQ(instances.opaque.joints[0].color, glm::vec4(0.25f, 1.0f, 1.0f, 1.0f));
  draw.joints_follow_bone_colors = true;
  instances.clear();
  instances.add_skeleton(draw, 1.0f);
  EXPECT_EQ(instances.opaque.joints[3].color, glm::vec4(kd::srgb_to_linear(colors[3]), 1.0f));
  EXPECT_EQ(kd::srgb_to_linear({0.5f, -1.0f, 3.0f}), glm::vec3(0.25f, 0.0f, 1.0f));
}

TEST(SkeletonInstances, BonesThickOnScreenComeFirst) {
  // Two bones of the same radius, one near the eye and one far: looking down -z from the origin.
  const std::vector<glm::vec3> joints{{0, 0, -100}, {0, 1, -100}, {5, 0, -1}, {5, 1, -1}};
  const std::vector<int> parents{-1, 0, -1, 2};
  kr::SkeletonDraw draw;
  draw.joints = joints;
  draw.parents = parents;
  kd::SkeletonInstances instances;
  instances.add_skeleton(draw, 1.0f);
  ASSERT_EQ(instances.opaque.bones.size(), 2u);
  EXPECT_EQ(instances.opaque.bones[0].start.z, -100.0f);  // file order before the split
  // 0.1 m of radius: 100 px at depth 1, 1 px at depth 100 (below kCoarseBelowPixels).
  instances.split_by_size(glm::mat4(1.0f), 1000.0f);
  EXPECT_EQ(instances.opaque.fine_bones, 1u);
  EXPECT_EQ(instances.opaque.bones[0].start.z, -1.0f);
}

}  // namespace
