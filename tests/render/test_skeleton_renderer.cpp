// The skeleton renderer through OSMesa: properties of the pictures (the figure is where the
// camera says, the shadow darkens the ground under it, colours reach the bones) and screenshot
// tests of the synthetic walk against goldens.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <vector>

#include "golden.hpp"
#include "keyscope/render/gl.hpp"
#include "keyscope/render/offscreen_context.hpp"
#include "keyscope/render/readback.hpp"
#include "keyscope/render/shaders.hpp"
#include "keyscope/render/skeleton_renderer.hpp"
#include "synthetic_figure.hpp"

namespace keyscope::render {
namespace {

constexpr float kCentimetres = 0.01f;
const Tolerance kScreenshotTolerance{16, 0.002};

struct Walk {
  test::SyntheticFigure figure = test::synthetic_figure();
  std::vector<glm::vec3> pose;
  explicit Walk(int frame) : pose(test::synthetic_walk_pose(figure, frame)) {}
  SkeletonDraw draw() const {
    SkeletonDraw d;
    d.joints = pose;
    d.parents = figure.parents;
    return d;
  }
};

class SkeletonRendererTest : public ::testing::Test {
 protected:
  static constexpr int kWidth = 640;
  static constexpr int kHeight = 360;
  OffscreenContext context{kWidth, kHeight};
  SkeletonRenderer renderer{find_shader_dir()};
  SceneOptions scene;

  SkeletonRendererTest() { scene.metres_per_unit = kCentimetres; }

  OrbitCamera framed(std::span<const SkeletonDraw> skeletons) const {
    OrbitCamera camera;
    Bounds box;
    for (const auto& s : skeletons) box.add(skeleton_bounds(s, scene.metres_per_unit));
    camera.frame(box, static_cast<float>(kWidth) / kHeight);
    return camera;
  }

  Image draw(const OrbitCamera& camera, std::span<const SkeletonDraw> skeletons) {
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, kWidth, kHeight);
    glClearColor(1, 0, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    renderer.render({0, 0, kWidth, kHeight}, camera, scene, skeletons);
    return context.read_pixels();
  }

  // Pixels of columns [x0, x1) whose green is darker in `with` than in `without` by more than 8
  // (the shadow tests: the same scene with and without shadows).
  static long darker_pixels(const Image& with, const Image& without, int x0, int x1) {
    long count = 0;
    for (int y = 0; y < kHeight; ++y) {
      for (int x = x0; x < x1; ++x) count += with.pixel(x, y)[1] + 8 < without.pixel(x, y)[1] ? 1 : 0;
    }
    return count;
  }
};

int brightness(const Image& image, int x, int y) {
  const std::uint8_t* p = image.pixel(x, y);
  return p[0] + p[1] + p[2];
}

TEST_F(SkeletonRendererTest, FigureAppearsAtTheFramedCentreAndNotInTheCorners) {
  const Walk walk(0);
  const std::array skeletons{walk.draw()};
  const Image image = draw(framed(skeletons), skeletons);
  // The sky behind the figure: the top corner's colour lies between the zenith's and the horizon's.
  const std::uint8_t* corner = image.pixel(2, 2);
  for (int c = 0; c < 3; ++c) {
    EXPECT_GE(corner[c], scene.sky_zenith[c] * 255 - 2) << c;
    EXPECT_LE(corner[c], scene.sky_horizon[c] * 255 + 2) << c;
  }
  // The figure is in the framed centre: there the picture differs from the empty scene's, and
  // it does not reach the left and right quarters.
  const Image empty = draw(framed(skeletons), {});
  const auto changed = [&](int x0, int x1) {
    int count = 0;
    for (int y = 0; y < kHeight; ++y) {
      for (int x = x0; x < x1; ++x) count += std::abs(brightness(image, x, y) - brightness(empty, x, y)) > 60 ? 1 : 0;
    }
    return count;
  };
  EXPECT_GT(changed(kWidth / 2 - 40, kWidth / 2 + 40), 1500);
  EXPECT_EQ(changed(0, kWidth / 4), 0);
  EXPECT_EQ(changed(kWidth * 3 / 4, kWidth), 0);
  // Nothing magenta is left: the renderer covers its whole viewport.
  for (int y = 0; y < kHeight; y += 7) {
    for (int x = 0; x < kWidth; x += 7) {
      const std::uint8_t* p = image.pixel(x, y);
      ASSERT_FALSE(p[0] > 240 && p[1] < 20 && p[2] > 240) << x << "," << y;
    }
  }
}

TEST_F(SkeletonRendererTest, ShadowDarkensTheGroundUnderTheFigure) {
  const Walk walk(0);
  const std::array skeletons{walk.draw()};
  OrbitCamera camera = framed(skeletons);
  camera.pitch = 1.45f;  // from above: the feet's shadow is on the ground around them
  camera.target.y = 0.0f;
  camera.distance = 3.0f;
  const Image with_shadow = draw(camera, skeletons);
  scene.shadows = false;
  const Image without_shadow = draw(camera, skeletons);
  // Darker ground around the figure (seen from above it hides part of its shadow), none far
  // from it: the left and right quarters of the picture keep their ground.
  const auto darker = [&](int x0, int x1) { return darker_pixels(with_shadow, without_shadow, x0, x1); };
  EXPECT_GT(darker(kWidth / 4, kWidth * 3 / 4), 1000);
  EXPECT_EQ(darker(0, kWidth / 4), 0);
  EXPECT_EQ(darker(kWidth * 3 / 4, kWidth), 0);
}

// Side by side each figure casts its own shadow (the mask is drawn over the footprints of both,
// applied over each footprint, or over their union where they overlap): darker ground around
// each figure, none in the picture's outer columns, and the shadow only ever darkens.
TEST_F(SkeletonRendererTest, EachFigureSideBySideCastsItsOwnShadow) {
  const Walk walk(0);
  SkeletonDraw beside = walk.draw();
  beside.offset = side_by_side_offset(skeleton_bounds(beside, scene.metres_per_unit), scene.metres_per_unit);
  const std::array skeletons{walk.draw(), beside};
  OrbitCamera camera = framed(skeletons);
  camera.pitch = 1.45f;  // from above
  camera.target.y = 0.0f;
  camera.distance = 4.0f;
  const Image with_shadow = draw(camera, skeletons);
  scene.shadows = false;
  const Image without_shadow = draw(camera, skeletons);
  const auto darker = [&](int x0, int x1) { return darker_pixels(with_shadow, without_shadow, x0, x1); };
  long lighter = 0;
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) lighter += with_shadow.pixel(x, y)[1] > without_shadow.pixel(x, y)[1] + 1 ? 1 : 0;
  }
  EXPECT_EQ(lighter, 0);
  EXPECT_GT(darker(kWidth / 8, kWidth / 2), 500);
  EXPECT_GT(darker(kWidth / 2, kWidth * 7 / 8), 500);
  EXPECT_EQ(darker(0, kWidth / 16), 0);
  EXPECT_EQ(darker(kWidth * 15 / 16, kWidth), 0);
}

TEST_F(SkeletonRendererTest, BoneColoursReachTheBones) {
  const Walk walk(10);
  std::vector<glm::vec3> red(walk.pose.size(), glm::vec3(0.9f, 0.1f, 0.1f));
  SkeletonDraw d = walk.draw();
  d.bone_colors = red;
  d.joints_follow_bone_colors = true;
  const std::array skeletons{d};
  const Image image = draw(framed(skeletons), skeletons);
  long reddish = 0;
  for (std::size_t i = 0; i < image.rgba.size(); i += 4) {
    reddish += image.rgba[i] > 120 && image.rgba[i] > 2 * image.rgba[i + 1] + 20 ? 1 : 0;
  }
  EXPECT_GT(reddish, 1500);
}

// Joint spheres are solid balls seen from outside: over a straight chain of bones, each joint
// shows the joint's colour around its centre, not the bones running through it (with the
// meshes' front faces culled instead, the far inner halves showed and the bones crossed the
// joints), and the open bone tubes' ends stay hidden inside the spheres.
TEST_F(SkeletonRendererTest, JointSpheresHideTheBonesThroughThem) {
  // Bones of 6 cm radius tapering to 3.7; spheres of 7.8 cm on the inner joints, 4.8 at the end.
  const std::vector<glm::vec3> joints{{-90, 100, 0}, {-30, 100, 0}, {30, 100, 0}, {90, 100, 0}};
  const std::vector<int> parents{-1, 0, 1, 2};
  SkeletonDraw chain;
  chain.joints = joints;
  chain.parents = parents;
  chain.bone_color = glm::vec3(0.9f, 0.1f, 0.1f);
  chain.joint_color = glm::vec3(0.1f, 0.2f, 0.95f);
  const std::array skeletons{chain};
  const std::vector<glm::vec3> around{{0, 0, 0}, {2, 0, 0}, {-2, 0, 0}, {0, 2, 0}, {0, -2, 0}, {0, 0, 2}, {0, 0, -2}};
  const std::vector<glm::vec3> across{{0, 0, 0}, {0, 1.5f, 0}, {0, -1.5f, 0}, {0, 0, 1.5f}, {0, 0, -1.5f}};
  struct View {
    float yaw;
    float pitch;
    std::vector<std::size_t> joints;  // the joints to look at: those no bone passes in front of
    const std::vector<glm::vec3>* steps;  // points near their centres, in cm
  };
  // Across the chain from the side and from above; along it from beyond its last joint, whose
  // sphere hides the open end of the tube behind it.
  const std::vector<View> views{{0.0f, 0.1f, {1, 2}, &around}, {0.0f, 1.0f, {1, 2}, &around},
                                {1.5707963f, 0.1f, {3}, &across}};
  for (const View& view : views) {
    OrbitCamera camera = framed(skeletons);
    camera.yaw = view.yaw;
    camera.pitch = view.pitch;
    const Image image = draw(camera, skeletons);
    const glm::mat4 to_clip = camera.projection(static_cast<float>(kWidth) / kHeight) * camera.view();
    for (const std::size_t j : view.joints) {
      for (const glm::vec3& step : *view.steps) {
        const glm::vec4 clip = to_clip * glm::vec4((joints[j] + step) * kCentimetres, 1.0f);
        const int x = static_cast<int>((clip.x / clip.w * 0.5f + 0.5f) * kWidth);
        const int y = static_cast<int>((0.5f - clip.y / clip.w * 0.5f) * kHeight);  // top row first
        ASSERT_TRUE(x >= 0 && x < kWidth && y >= 0 && y < kHeight) << x << "," << y;
        const std::uint8_t* p = image.pixel(x, y);
        EXPECT_GT(p[2], p[0] + 40) << "yaw " << view.yaw << " pitch " << view.pitch << " joint " << j << " step "
                                   << step.x << "," << step.y << "," << step.z << " at " << x << "," << y << ": "
                                   << int(p[0]) << "," << int(p[1]) << "," << int(p[2]);
      }
    }
  }
}

// A joint is drawn as an exact sphere (joint.vert's impostor square covers its whole outline):
// seen head-on it is a disc of the radius the projection gives, as wide as high, centred on the
// joint, its area pi r^2.
TEST_F(SkeletonRendererTest, JointSphereOutlineIsTheProjectedCircle) {
  // One bone of 100 cm: radius 10 cm at its start, so the start joint's sphere is 13 cm; seen
  // from beyond that joint, along the bone, it hides the tube and the smaller far joint.
  const std::vector<glm::vec3> joints{{0, 100, 0}, {100, 100, 0}};
  const std::vector<int> parents{-1, 0};
  SkeletonDraw bone;
  bone.joints = joints;
  bone.parents = parents;
  bone.joint_color = glm::vec3(0.1f, 0.2f, 0.95f);
  bone.bone_color = glm::vec3(0.9f, 0.1f, 0.1f);
  scene.shadows = false;
  OrbitCamera camera;
  camera.yaw = -1.5707963f;  // the eye on -X
  camera.pitch = 0.0f;
  camera.target = glm::vec3(0.0f, 1.0f, 0.0f);
  camera.distance = 1.2f;
  const Image image = draw(camera, std::array{bone});
  int count = 0;
  int x0 = kWidth, x1 = -1, y0 = kHeight, y1 = -1;
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      const std::uint8_t* p = image.pixel(x, y);
      if (p[2] <= p[0] + 30) continue;  // the sky and ground are grey, the sphere blue
      ++count;
      x0 = std::min(x0, x);
      x1 = std::max(x1, x);
      y0 = std::min(y0, y);
      y1 = std::max(y1, y);
    }
  }
  const float radius = 0.13f;
  const float focal_px = camera.projection(static_cast<float>(kWidth) / kHeight)[1][1] * 0.5f * kHeight;
  const float expected = radius / std::sqrt(camera.distance * camera.distance - radius * radius) * focal_px;
  ASSERT_GT(count, 0);
  const auto half = [](int a, int b) { return static_cast<float>(a + b + 1) * 0.5f; };
  EXPECT_NEAR(half(x1, -x0), expected, 1.5f);
  EXPECT_NEAR(half(y1, -y0), expected, 1.5f);
  EXPECT_NEAR(half(x0, x1), kWidth * 0.5f, 1.5f);
  EXPECT_NEAR(half(y0, y1), kHeight * 0.5f, 1.5f);
  const float area = 3.14159265f * expected * expected;
  EXPECT_NEAR(static_cast<float>(count), area, 0.03f * area);
}

// Every frame starts from a cleared depth inside the viewport (the sky pass writes it): a figure
// behind where the last frame's figure stood is not hidden by that figure's depth.
TEST_F(SkeletonRendererTest, EachFrameStartsFromAClearedDepth) {
  const std::vector<int> parents{-1, 0, 1};
  const std::vector<glm::vec3> near_chain{{-40, 100, 60}, {0, 100, 60}, {40, 100, 60}};
  const std::vector<glm::vec3> far_chain{{-40, 100, -60}, {0, 100, -60}, {40, 100, -60}};
  SkeletonDraw chain;
  chain.parents = parents;
  chain.joint_color = glm::vec3(0.1f, 0.2f, 0.95f);
  OrbitCamera camera;
  camera.yaw = 0.0f;  // the eye on +Z: the near chain is in front of the far one, both on the axis
  camera.pitch = 0.0f;
  camera.target = glm::vec3(0.0f, 1.0f, 0.0f);
  camera.distance = 3.0f;
  chain.joints = near_chain;
  draw(camera, std::array{chain});
  chain.joints = far_chain;
  chain.joint_color = glm::vec3(0.95f, 0.2f, 0.1f);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  renderer.render({0, 0, kWidth, kHeight}, camera, scene, std::array{chain});  // no glClear between
  const Image image = context.read_pixels();
  const std::uint8_t* centre = image.pixel(kWidth / 2, kHeight / 2);  // the far chain's middle joint
  EXPECT_GT(centre[0], centre[2] + 40) << int(centre[0]) << "," << int(centre[1]) << "," << int(centre[2]);
}

// The depth is cleared only where the skeletons can draw (their bounds on screen), which must
// be enough: whatever depth the framebuffer held before (here: 0, nearer than anything) the
// picture is the one drawn from a cleared depth, for a figure in the middle, one at the edge
// and two side by side, overlaid as a ghost too.
TEST_F(SkeletonRendererTest, StaleDepthAnywhereDoesNotChangeThePicture) {
  const Walk walk(20);
  SkeletonDraw beside = walk.draw();
  beside.offset = side_by_side_offset(skeleton_bounds(beside, scene.metres_per_unit), scene.metres_per_unit);
  SkeletonDraw ghost = walk.draw();
  ghost.opacity = 0.45f;
  ghost.offset = glm::vec3(8.0f, 0.0f, 5.0f);
  const std::array one{walk.draw()};
  const std::array pair{walk.draw(), beside};
  const std::array overlay{walk.draw(), ghost};
  OrbitCamera off_centre = framed(one);
  off_centre.target.x += 0.9f;  // the figure at the picture's left edge, partly out of it
  const auto render_after_depth = [&](double depth, const OrbitCamera& camera, std::span<const SkeletonDraw> skeletons) {
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glClearDepth(depth);
    glClear(GL_DEPTH_BUFFER_BIT);
    glClearDepth(1.0);
    return draw(camera, skeletons);
  };
  const std::array<std::pair<OrbitCamera, std::span<const SkeletonDraw>>, 4> cases{
      std::pair{framed(one), std::span<const SkeletonDraw>(one)}, std::pair{off_centre, std::span<const SkeletonDraw>(one)},
      std::pair{framed(pair), std::span<const SkeletonDraw>(pair)},
      std::pair{framed(overlay), std::span<const SkeletonDraw>(overlay)}};
  for (const auto& [camera, skeletons] : cases) {
    const Image stale = render_after_depth(0.0, camera, skeletons);
    const Image clean = render_after_depth(1.0, camera, skeletons);
    const ImageComparison same = compare_images(stale, clean, {0, 0.0});
    EXPECT_TRUE(same.passed) << same.summary;
    const Image empty = draw(camera, {});
    EXPECT_FALSE(compare_images(clean, empty, {0, 0.0}).passed);  // the figures are there
  }
}

TEST_F(SkeletonRendererTest, DrawsIntoTheViewportOnlyAndRestoresState) {
  const Walk walk(0);
  const std::array skeletons{walk.draw()};
  glClearColor(1, 0, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_SCISSOR_TEST);
  glScissor(0, 0, kWidth, kHeight);
  glViewport(5, 6, 7, 8);
  renderer.render({kWidth / 2, 0, kWidth / 2, kHeight / 2}, framed(skeletons), scene, skeletons);
  GLint viewport[4];
  glGetIntegerv(GL_VIEWPORT, viewport);
  EXPECT_EQ(viewport[0], 5);
  EXPECT_EQ(viewport[3], 8);
  EXPECT_TRUE(glIsEnabled(GL_SCISSOR_TEST));
  glDisable(GL_SCISSOR_TEST);
  const Image image = context.read_pixels();
  // GL's bottom-right quarter is the picture's bottom-right quarter (rows flipped on read).
  const std::uint8_t* outside = image.pixel(kWidth / 4, kHeight / 4);
  EXPECT_EQ(outside[0], 255);
  EXPECT_EQ(outside[1], 0);
  const std::uint8_t* inside = image.pixel(kWidth * 3 / 4, kHeight * 3 / 4);
  EXPECT_FALSE(inside[0] == 255 && inside[1] == 0);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST_F(SkeletonRendererTest, RenderToTextureGivesTheSamePicture) {
  const Walk walk(33);
  const std::array skeletons{walk.draw()};
  const OrbitCamera camera = framed(skeletons);
  const Image direct = draw(camera, skeletons);
  const unsigned texture = renderer.render_to_texture(kWidth, kHeight, camera, scene, skeletons);
  ASSERT_NE(texture, 0u);
  GLuint framebuffer = 0;
  glGenFramebuffers(1, &framebuffer);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture, 0);
  ASSERT_EQ(glCheckFramebufferStatus(GL_FRAMEBUFFER), static_cast<GLenum>(GL_FRAMEBUFFER_COMPLETE));
  const Image from_texture = read_framebuffer(kWidth, kHeight);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glDeleteFramebuffers(1, &framebuffer);
  // The same up to rounding (a few pixels one level apart).
  const ImageComparison same = compare_images(from_texture, direct, {1, 0.0005});
  EXPECT_TRUE(same.passed) << same.summary;
}

TEST_F(SkeletonRendererTest, MalformedInputDrawsWhatIsValidAndNeverFails) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const std::vector<glm::vec3> joints{{0, 90, 0}, {0, 140, 0}, {nan, 0, 0}, {20, 100, 0}, {1e30f, 0, 0}};
  const std::vector<int> parents{-1, 0, 1, 99, 4};  // out of range, self-parent
  const std::vector<glm::vec3> too_few_colours{{1, 0, 0}};
  SkeletonDraw bad;
  bad.joints = joints;
  bad.parents = std::span<const int>(parents).first(4);  // fewer parents than joints
  bad.bone_colors = too_few_colours;                    // ignored: fewer than the joints
  bad.opacity = 7.0f;
  SkeletonDraw empty;
  SkeletonDraw negative = bad;
  negative.thickness = -3.0f;  // clamped to a thin figure
  negative.offset = {1e6f, 0, 0};
  const std::array skeletons{bad, empty, negative};
  OrbitCamera camera;
  camera.target = {0, 1, 0};
  const Image image = draw(camera, skeletons);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  // The one valid bone (joint 0 to 1) is drawn at the centre column.
  const Image nothing = draw(camera, {});
  int changed = 0;
  for (int y = 0; y < kHeight; ++y) changed += std::abs(brightness(image, kWidth / 2, y) - brightness(nothing, kWidth / 2, y)) > 60;
  EXPECT_GT(changed, 10);
}

TEST_F(SkeletonRendererTest, EmptySceneDrawsSkyAboveTheGround) {
  OrbitCamera camera;  // looks slightly down: sky near the horizon at the top, ground below
  const Image image = draw(camera, {});
  const std::uint8_t* top = image.pixel(kWidth / 2, 1);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(top[c], scene.sky_horizon[c] * 255, 14) << c;
  EXPECT_GT(brightness(image, kWidth / 2, 1), brightness(image, kWidth / 2, kHeight - 2) + 20);
}

// The sky and the ground each draw only their part of the viewport (split_sky_ground); between
// them every pixel is drawn, at any pitch, and each shows its own colour: the sky above the
// horizon line, the ground below it.
TEST_F(SkeletonRendererTest, SkyAndGroundTogetherDrawEveryPixel) {
  for (const float pitch : {-1.2f, -0.3f, 0.0f, 0.08f, 0.25f, 0.8f, 1.45f}) {
    SCOPED_TRACE(pitch);
    OrbitCamera camera;
    camera.pitch = pitch;
    camera.target = {0.0f, pitch < 0.0f ? 3.0f : 1.0f, 0.0f};
    const Image image = draw(camera, {});
    long magenta = 0;
    for (int y = 0; y < kHeight; ++y) {
      for (int x = 0; x < kWidth; ++x) {
        const std::uint8_t* p = image.pixel(x, y);
        magenta += (p[0] > 240 && p[1] < 20 && p[2] > 240) ? 1 : 0;
      }
    }
    EXPECT_EQ(magenta, 0);
  }
  // Level with the eye (pitch 0, the horizon across the middle row), no grid: the top row is
  // the sky's gradient (darker than the horizon), the rows just above the middle the horizon
  // colour, the bottom row the plain ground colour (near the eye: no fade yet).
  OrbitCamera level;
  level.pitch = 0.0f;
  level.target = {0.0f, 1.0f, 0.0f};
  scene.grid = false;
  const Image image = draw(level, {});
  const auto near_colour = [](const std::uint8_t* p, const glm::vec3& colour, int slack) {
    for (int c = 0; c < 3; ++c) {
      if (std::abs(p[c] - static_cast<int>(std::lround(colour[c] * 255.0f))) > slack) return false;
    }
    return true;
  };
  for (const int x : {2, kWidth / 2, kWidth - 3}) {
    SCOPED_TRACE(x);
    EXPECT_LT(brightness(image, x, 1), brightness(image, x, kHeight / 2 - 3) - 30);
    EXPECT_TRUE(near_colour(image.pixel(x, kHeight / 2 - 3), scene.sky_horizon, 3));
    EXPECT_TRUE(near_colour(image.pixel(x, kHeight - 2), scene.ground_color, 2));
  }
}

TEST(ScreenshotSkeleton, SyntheticWalkAtFixedFrames) {
  OffscreenContext context(640, 360);
  SkeletonRenderer renderer;
  SceneOptions scene;
  scene.metres_per_unit = kCentimetres;
  for (const int frame : {0, 15, 40}) {
    const Walk walk(frame);
    const std::array skeletons{walk.draw()};
    OrbitCamera camera;
    camera.frame(skeleton_bounds(skeletons[0], kCentimetres), 640.0f / 360.0f);
    renderer.render({0, 0, 640, 360}, camera, scene, skeletons);
    EXPECT_MATCHES_GOLDEN(context.read_pixels(), "skeleton_walk_frame" + std::to_string(frame), kScreenshotTolerance);
  }
}

// A stand-in for a reconstruction: the pose a few frames later, moved back onto the original's
// root, so the limbs are off by a visible, known amount.
struct Reconstruction {
  Walk original;
  Walk later;
  std::vector<glm::vec3> colours;
  Reconstruction(int frame, int frames_off) : original(frame), later(frame + frames_off) {
    const glm::vec3 shift = original.pose[0] - later.pose[0];
    for (glm::vec3& joint : later.pose) joint += shift;
    float largest = 1e-6f;
    for (std::size_t j = 0; j < original.pose.size(); ++j) {
      largest = std::max(largest, glm::distance(original.pose[j], later.pose[j]));
    }
    for (std::size_t j = 0; j < original.pose.size(); ++j) {
      colours.push_back(error_color(glm::distance(original.pose[j], later.pose[j]) / largest));
    }
  }
};

TEST(ScreenshotSkeleton, SideBySideWithErrorColours) {
  OffscreenContext context(640, 360);
  SkeletonRenderer renderer;
  SceneOptions scene;
  scene.metres_per_unit = kCentimetres;
  const Reconstruction r(20, 6);
  SkeletonDraw left = r.original.draw();
  SkeletonDraw right = r.later.draw();
  right.bone_colors = r.colours;
  right.joints_follow_bone_colors = true;
  right.offset = side_by_side_offset(skeleton_bounds(left, kCentimetres), kCentimetres);
  const std::array skeletons{left, right};
  Bounds box = skeleton_bounds(left, kCentimetres);
  box.add(skeleton_bounds(right, kCentimetres));
  OrbitCamera camera;
  camera.frame(box, 640.0f / 360.0f);
  renderer.render({0, 0, 640, 360}, camera, scene, skeletons);
  EXPECT_MATCHES_GOLDEN(context.read_pixels(), "skeleton_side_by_side", kScreenshotTolerance);
}

TEST(ScreenshotSkeleton, OverlaidGhostReconstruction) {
  OffscreenContext context(640, 360);
  SkeletonRenderer renderer;
  SceneOptions scene;
  scene.metres_per_unit = kCentimetres;
  const Reconstruction r(20, 6);
  SkeletonDraw original = r.original.draw();
  SkeletonDraw ghost = r.later.draw();
  ghost.bone_colors = r.colours;
  ghost.joints_follow_bone_colors = true;
  ghost.opacity = 0.45f;
  const std::array skeletons{original, ghost};
  OrbitCamera camera;
  camera.yaw = 1.2f;
  camera.frame(skeleton_bounds(original, kCentimetres), 640.0f / 360.0f);
  renderer.render({0, 0, 640, 360}, camera, scene, skeletons);
  EXPECT_MATCHES_GOLDEN(context.read_pixels(), "skeleton_overlay", kScreenshotTolerance);
}

}  // namespace
}  // namespace keyscope::render
