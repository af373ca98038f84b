// Dear ImGui renders under OSMesa through KeyScope's build of the OpenGL3 backend (custom
// loader on the one GL table) — the prebuilt backend of libimgui.a fails there.
#include <gtest/gtest.h>

#include <array>

#include "golden.hpp"
#include "imgui_test_context.hpp"
#include "keyscope/render/gl.hpp"
#include "keyscope/render/imgui_backend.hpp"
#include "keyscope/render/offscreen_context.hpp"
#include "keyscope/render/skeleton_renderer.hpp"
#include "synthetic_figure.hpp"

namespace keyscope::render {
namespace {

void draw_panel() {
  ImGui::SetNextWindowPos(ImVec2(20, 20));
  ImGui::SetNextWindowSize(ImVec2(260, 140));
  ImGui::Begin("KeyScope panel", nullptr, ImGuiWindowFlags_NoSavedSettings);
  ImGui::TextUnformatted("ImGui under OSMesa");
  static float weight = 0.5f;
  ImGui::SliderFloat("weight", &weight, 0.0f, 1.0f);
  ImGui::Button("Extract");
  ImGui::End();
}

TEST(ImGuiOffscreen, UsesKeyScopesBackendBuild) { EXPECT_TRUE(imgui_renderer_uses_keyscope_loader()); }

TEST(ImGuiOffscreen, RendersAFrameUnderOSMesa) {
  OffscreenContext context(320, 200);
  test::ImGuiTestContext imgui(320, 200);
  imgui.frame(draw_panel, true);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  const Image image = context.read_pixels();
  // The title bar has the dark style's active-title colour, the window body its background
  // colour, and outside the window the clear colour stays black.
  const ImVec4 title = ImGui::GetStyle().Colors[ImGuiCol_TitleBgActive];
  const std::uint8_t* bar = image.pixel(200, 28);
  EXPECT_NEAR(bar[0], title.x * 255, 3);
  EXPECT_NEAR(bar[1], title.y * 255, 3);
  EXPECT_NEAR(bar[2], title.z * 255, 3);
  const std::uint8_t* outside = image.pixel(300, 190);
  EXPECT_EQ(outside[0] + outside[1] + outside[2], 0);
  // Text was drawn: the title row holds near-white pixels (the glyphs).
  int white = 0;
  for (int y = 20; y < 36; ++y) {
    for (int x = 20; x < 200; ++x) white += image.pixel(x, y)[0] > 200 ? 1 : 0;
  }
  EXPECT_GT(white, 20);
}

TEST(ScreenshotImGui, PanelOverTheSkeletonViewport) {
  OffscreenContext context(480, 270);
  test::ImGuiTestContext imgui(480, 270);
  SkeletonRenderer renderer;
  const test::SyntheticFigure figure = test::synthetic_figure();
  const std::vector<glm::vec3> pose = test::synthetic_walk_pose(figure, 12);
  SkeletonDraw skeleton;
  skeleton.joints = pose;
  skeleton.parents = figure.parents;
  SceneOptions scene;
  scene.metres_per_unit = 0.01f;
  OrbitCamera camera;
  camera.frame(skeleton_bounds(skeleton, scene.metres_per_unit), 480.0f / 270.0f);
  const std::array skeletons{skeleton};
  renderer.render({0, 0, 480, 270}, camera, scene, skeletons);
  imgui.frame(draw_panel);
  EXPECT_MATCHES_GOLDEN(context.read_pixels(), "imgui_panel_over_viewport", (Tolerance{16, 0.002}));
}

}  // namespace
}  // namespace keyscope::render
