// The split of the viewport between the sky pass and the ground pass (no GL), and the screen
// rectangle where the skeletons' depth is cleared. The split: together they
// cover the whole viewport, overlapping only in a thin band; every ground corner's ray meets
// the ground nearer than the split depth, and every sky pixel's ray meets it farther or never
// (the ground has faded into the horizon colour there, as the sky shows it).
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include <glm/glm.hpp>

#include "keyscope/render/camera.hpp"
#include "keyscope/render/skeleton_renderer.hpp"

namespace keyscope::render {
namespace {

// The view depth at which the ray through an NDC point meets the ground, or infinity.
float ground_depth(const OrbitCamera& camera, float aspect, glm::vec2 ndc, float ground_height) {
  const glm::mat4 inverse = glm::inverse(camera.projection(aspect) * camera.view());
  const glm::vec4 far_point = inverse * glm::vec4(ndc, 1.0f, 1.0f);
  const glm::vec3 eye = camera.eye();
  const glm::vec3 ray = glm::vec3(far_point) / far_point.w - eye;
  if (ray.y >= 0.0f) return INFINITY;
  const float t = (ground_height - eye.y) / ray.y;
  return t * glm::dot(ray, glm::normalize(camera.target - eye));
}

// Whether an NDC point lies inside a convex counter-clockwise polygon (with a tolerance).
bool inside(const detail::ScreenPolygon& polygon, glm::vec2 p, float tolerance = 1e-5f) {
  if (polygon.count < 3) return false;
  for (int i = 0; i < polygon.count; ++i) {
    const glm::vec2 a = polygon.corners[static_cast<std::size_t>(i)];
    const glm::vec2 b = polygon.corners[static_cast<std::size_t>((i + 1) % polygon.count)];
    const glm::vec2 edge = b - a;
    const glm::vec2 to_p = p - a;
    if (edge.x * to_p.y - edge.y * to_p.x < -tolerance * glm::length(edge)) return false;
  }
  return true;
}

TEST(ClipSquare, KeepsTheSideAtOrBelowZero) {
  // x <= 0: the left half, a rectangle of area 2.
  const detail::ScreenPolygon left = detail::clip_square({-1.0f, 1.0f, 1.0f, -1.0f});
  EXPECT_EQ(left.count, 4);
  EXPECT_NEAR(left.area(), 2.0f, 1e-6f);
  EXPECT_TRUE(inside(left, {-0.5f, 0.0f}));
  EXPECT_FALSE(inside(left, {0.5f, 0.0f}));
  // x + y <= 1: a corner cut off, five corners, area 4 - 0.5.
  const detail::ScreenPolygon cut = detail::clip_square({-3.0f, -1.0f, 1.0f, -1.0f});
  EXPECT_EQ(cut.count, 5);
  EXPECT_NEAR(cut.area(), 3.5f, 1e-6f);
  EXPECT_EQ(detail::clip_square({-1.0f, -1.0f, -1.0f, -1.0f}).count, 4);  // everything
  EXPECT_EQ(detail::clip_square({1.0f, 2.0f, 3.0f, 4.0f}).count, 0);      // nothing
  EXPECT_EQ(detail::clip_square({NAN, -1.0f, -1.0f, -1.0f}).count, 0);    // bad input: nothing
}

TEST(SkyGroundSplit, CoversTheViewportOnceButForAThinBandAtAnyPitch) {
  constexpr float kAspect = 665.0f / 490.0f;
  constexpr float kGround = 0.0f;
  constexpr float kSplitDepth = 20.0f;
  constexpr float kOverlap = 0.01f;
  for (const float pitch : {-1.45f, -0.6f, -0.1f, 0.0f, 0.05f, 0.25f, 0.7f, 1.2f, 1.49f}) {
    SCOPED_TRACE(pitch);
    OrbitCamera camera;
    camera.pitch = pitch;
    camera.target = {0.3f, 1.0f, -0.2f};
    camera.distance = 4.0f;
    const glm::mat4 view_proj = camera.projection(kAspect) * camera.view();
    const glm::vec3 eye = camera.eye();
    const auto split = detail::split_sky_ground(glm::inverse(view_proj), eye, glm::normalize(camera.target - eye),
                                                kGround, kSplitDepth, kOverlap);
    if (eye.y <= kGround) {
      EXPECT_EQ(split.ground.count, 0);
      EXPECT_NEAR(split.sky.area(), 4.0f, 1e-5f);
      continue;
    }
    // Areas add up to the square plus at most the overlap band (a line crosses it in at most 2*sqrt(2)).
    const float total = split.sky.area() + split.ground.area();
    EXPECT_GE(total, 4.0f - 1e-4f);
    EXPECT_LE(total, 4.0f + kOverlap * 2.0f * std::sqrt(2.0f) + 1e-4f);
    // A grid of screen points: each in the sky or the ground (or both, close to the line); in
    // the ground where the ground is near, in the sky where it is far or absent.
    for (int iy = 0; iy <= 40; ++iy) {
      for (int ix = 0; ix <= 40; ++ix) {
        const glm::vec2 p(-1.0f + 0.05f * static_cast<float>(ix), -1.0f + 0.05f * static_cast<float>(iy));
        const bool in_sky = inside(split.sky, p);
        const bool in_ground = inside(split.ground, p);
        ASSERT_TRUE(in_sky || in_ground) << p.x << "," << p.y;
        const float depth = ground_depth(camera, kAspect, p, kGround);
        if (in_ground) {
          EXPECT_LE(depth, kSplitDepth * 1.001f) << p.x << "," << p.y;
        }
        if (in_sky && !in_ground) {
          EXPECT_GE(depth, kSplitDepth * 0.999f) << p.x << "," << p.y;
        }
      }
    }
    // Every ground corner's ray meets the ground (what ground.vert intersects).
    for (int i = 0; i < split.ground.count; ++i) {
      EXPECT_LE(ground_depth(camera, kAspect, split.ground.corners[static_cast<std::size_t>(i)], kGround),
                kSplitDepth * 1.001f);
    }
  }
  // Looking up steeply: no ground; looking down steeply: no sky.
  OrbitCamera up;
  up.pitch = -1.2f;
  up.target = {0.0f, 30.0f, 0.0f};
  OrbitCamera down;
  down.pitch = 1.45f;
  down.distance = 3.0f;
  for (const auto& [camera, sky_expected] : {std::pair{up, true}, std::pair{down, false}}) {
    const glm::vec3 eye = camera.eye();
    const auto split = detail::split_sky_ground(glm::inverse(camera.projection(kAspect) * camera.view()), eye,
                                                glm::normalize(camera.target - eye), kGround, kSplitDepth, kOverlap);
    EXPECT_EQ(split.sky.count > 0, sky_expected);
    EXPECT_EQ(split.ground.count > 0, !sky_expected);
  }
}

// Where the skeletons' depth is cleared: the screen rectangle of their bounds holds every
// point of the box that projects into the viewport; a box reaching behind the eye gets the
// whole viewport, an empty box nothing.
TEST(ScreenRectOfBox, HoldsTheBoxsProjectionAndFallsBackToTheViewport) {
  constexpr int kWidth = 665;
  constexpr int kHeight = 490;
  OrbitCamera camera;
  camera.target = {0.2f, 0.9f, 0.1f};
  const glm::mat4 view_proj = camera.projection(static_cast<float>(kWidth) / kHeight) * camera.view();
  Bounds box;
  box.add(glm::vec3(-0.3f, 0.0f, -0.2f));
  box.add(glm::vec3(0.5f, 1.8f, 0.4f));
  const glm::ivec4 rect = detail::screen_rect_of_box(view_proj, box, kWidth, kHeight, 2);
  EXPECT_LT(rect.x, rect.z);
  EXPECT_LT(rect.y, rect.w);
  EXPECT_LT((rect.z - rect.x) * (rect.w - rect.y), kWidth * kHeight / 2);  // much less than the viewport
  for (int i = 0; i <= 10; ++i) {
    for (int j = 0; j <= 10; ++j) {
      for (int k = 0; k <= 10; ++k) {
        const glm::vec3 point = box.min + box.size() * glm::vec3(i, j, k) * 0.1f;
        const glm::vec4 clip = view_proj * glm::vec4(point, 1.0f);
        const glm::vec2 pixel = (glm::vec2(clip) / clip.w * 0.5f + 0.5f) * glm::vec2(kWidth, kHeight);
        EXPECT_GE(pixel.x, static_cast<float>(rect.x) + 2.0f);
        EXPECT_LE(pixel.x, static_cast<float>(rect.z) - 2.0f);
        EXPECT_GE(pixel.y, static_cast<float>(rect.y) + 2.0f);
        EXPECT_LE(pixel.y, static_cast<float>(rect.w) - 2.0f);
      }
    }
  }
  Bounds around_eye = box;
  around_eye.add(camera.eye() + glm::vec3(0.0f, 0.0f, 0.5f));
  EXPECT_EQ(detail::screen_rect_of_box(view_proj, around_eye, kWidth, kHeight, 2), glm::ivec4(0, 0, kWidth, kHeight));
  Bounds infinite = box;
  infinite.add(glm::vec3(INFINITY, 0.0f, 0.0f));
  EXPECT_EQ(detail::screen_rect_of_box(view_proj, infinite, kWidth, kHeight, 2), glm::ivec4(0, 0, kWidth, kHeight));
  const glm::ivec4 none = detail::screen_rect_of_box(view_proj, Bounds{}, kWidth, kHeight, 2);
  EXPECT_GE(none.x, none.z);
}

}  // namespace
}  // namespace keyscope::render
