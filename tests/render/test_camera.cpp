// The orbit camera: framing puts the whole box in view, follow keeps height and direction,
// orbit/pan/zoom move as a user expects.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "keyscope/render/camera.hpp"
#include "keyscope/render/skeleton_renderer.hpp"

namespace keyscope::render {
namespace {

bool in_view(const OrbitCamera& camera, float aspect, const glm::vec3& point) {
  const glm::vec4 clip = camera.projection(aspect) * camera.view() * glm::vec4(point, 1.0f);
  if (clip.w <= 0.0f) return false;
  const glm::vec3 ndc = glm::vec3(clip) / clip.w;
  return std::abs(ndc.x) <= 1.0f && std::abs(ndc.y) <= 1.0f && ndc.z >= -1.0f && ndc.z <= 1.0f;
}

TEST(OrbitCamera, FrameShowsEveryCornerOfTheBox) {
  for (const float aspect : {0.5f, 1.0f, 16.0f / 9.0f, 3.0f}) {
    for (const float yaw : {0.0f, 0.7f, 2.5f}) {
      OrbitCamera camera;
      camera.yaw = yaw;
      Bounds box;
      box.add({-0.3f, 0.0f, -0.2f});
      box.add({0.4f, 1.8f, 0.3f});
      camera.frame(box, aspect);
      for (int corner = 0; corner < 8; ++corner) {
        const glm::vec3 p((corner & 1) ? box.max.x : box.min.x, (corner & 2) ? box.max.y : box.min.y,
                          (corner & 4) ? box.max.z : box.min.z);
        EXPECT_TRUE(in_view(camera, aspect, p)) << aspect << " " << yaw << " " << corner;
      }
      EXPECT_FLOAT_EQ(camera.target.y, 0.9f);
    }
  }
}

TEST(OrbitCamera, FollowMovesTheTargetHorizontallyOnly) {
  OrbitCamera camera;
  camera.target = {1, 1.2f, 2};
  const glm::vec3 offset = camera.eye() - camera.target;
  camera.follow({5, 0.3f, -4});
  EXPECT_FLOAT_EQ(camera.target.x, 5);
  EXPECT_FLOAT_EQ(camera.target.y, 1.2f);
  EXPECT_FLOAT_EQ(camera.target.z, -4);
  const glm::vec3 after = camera.eye() - camera.target;
  EXPECT_NEAR(glm::distance(offset, after), 0.0f, 1e-5f);
}

TEST(OrbitCamera, ZoomChangesDistanceOnlyAndStaysPositive) {
  OrbitCamera camera;
  const OrbitCamera before = camera;
  camera.zoom(1);
  EXPECT_FLOAT_EQ(camera.distance, before.distance * 0.88f) << "a step is 12% of the distance";
  EXPECT_EQ(camera.target, before.target);
  EXPECT_EQ(camera.yaw, before.yaw);
  EXPECT_EQ(camera.pitch, before.pitch);
  EXPECT_EQ(camera.fov_y, before.fov_y);
  // However far the wheel turns, the distance stays positive and finite: clamped to its range.
  camera.zoom(1000);
  const float nearest = camera.distance;
  EXPECT_GT(nearest, 0.0f);
  camera.zoom(1);
  EXPECT_EQ(camera.distance, nearest) << "no closer than the nearest distance";
  camera.zoom(-100000);
  EXPECT_TRUE(std::isfinite(camera.distance));
  EXPECT_GT(camera.distance, nearest);
  const float farthest = camera.distance;
  camera.zoom(-1);
  EXPECT_EQ(camera.distance, farthest) << "no farther than the farthest distance";
}

TEST(OrbitCamera, OrbitKeepsDistanceAndClampsPitch) {
  OrbitCamera camera;
  const OrbitCamera before = camera;
  camera.orbit(100, 0);
  EXPECT_EQ(camera.distance, before.distance);
  EXPECT_EQ(camera.target, before.target);
  EXPECT_NE(camera.yaw, before.yaw);
  EXPECT_NEAR(glm::distance(camera.eye(), before.target), before.distance, 1e-4f) << "the eye stays on the sphere";
  camera.orbit(0, 100000);
  EXPECT_FLOAT_EQ(camera.pitch, 1.5f);
  camera.orbit(0, -100000);
  EXPECT_FLOAT_EQ(camera.pitch, -1.5f);
  EXPECT_EQ(camera.distance, before.distance);
}

TEST(OrbitCamera, PanMovesTargetAcrossTheView) {
  OrbitCamera camera;
  camera.yaw = 0.0f;  // looking along -Z: screen right is +X
  camera.pitch = 0.0f;
  const glm::vec3 before = camera.target;
  camera.pan(-100, 0, 720);  // dragging left moves the view right
  EXPECT_GT(camera.target.x, before.x);
  EXPECT_NEAR(camera.target.z, before.z, 1e-5f);
  camera.pan(0, 0, 0);  // no viewport: no move, no division by zero
  EXPECT_TRUE(std::isfinite(camera.target.x));
}

TEST(SceneHelpers, SideBySideOffsetSeparatesTheBoxes) {
  const std::vector<glm::vec3> joints{{0, 0, 0}, {10, 170, 5}};
  const std::vector<int> parents{-1, 0};
  SkeletonDraw draw;
  draw.joints = joints;
  draw.parents = parents;
  const Bounds first = skeleton_bounds(draw, 0.01f);
  EXPECT_NEAR(first.max.y, 1.7f, 1e-5f);
  draw.offset = side_by_side_offset(first, 0.01f);
  const Bounds second = skeleton_bounds(draw, 0.01f);
  EXPECT_GT(second.min.x, first.max.x);
}

TEST(SceneHelpers, ErrorColourGoesFromGreenToRed) {
  const glm::vec3 none = error_color(0.0f);
  const glm::vec3 full = error_color(1.0f);
  EXPECT_GT(none.g, none.r);
  EXPECT_GT(full.r, full.g);
  EXPECT_EQ(error_color(5.0f), full);
  EXPECT_EQ(error_color(-1.0f), none);
  EXPECT_EQ(error_color(std::numeric_limits<float>::quiet_NaN()), full);
}

}  // namespace
}  // namespace keyscope::render
