// The GLFW window path (run under Xvfb by ctest): the same GL table loaded through
// glfwGetProcAddress serves the renderer and ImGui's OpenGL3 backend, with the GLFW platform
// backend of libimgui.a, and the window shows exactly what the offscreen context renders.
#include <gtest/gtest.h>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <array>
#include <string>

#include "golden.hpp"
#include "imgui_test_context.hpp"
#include "keyscope/render/gl.hpp"
#include "keyscope/render/imgui_backend.hpp"
#include "keyscope/render/offscreen_context.hpp"
#include "keyscope/render/readback.hpp"
#include "keyscope/render/skeleton_renderer.hpp"
#include "keyscope/render/window_context.hpp"
#include "synthetic_figure.hpp"

#include <backends/imgui_impl_glfw.h>

namespace keyscope::render {
namespace {

constexpr int kWidth = 480;
constexpr int kHeight = 270;

WindowOptions hidden_window() {
  WindowOptions options;
  options.width = kWidth;
  options.height = kHeight;
  options.visible = false;
  options.vsync = false;
  return options;
}

Image draw_walk(SkeletonRenderer& renderer, int width, int height) {
  const test::SyntheticFigure figure = test::synthetic_figure();
  const std::vector<glm::vec3> pose = test::synthetic_walk_pose(figure, 25);
  SkeletonDraw skeleton;
  skeleton.joints = pose;
  skeleton.parents = figure.parents;
  SceneOptions scene;
  scene.metres_per_unit = 0.01f;
  OrbitCamera camera;
  camera.frame(skeleton_bounds(skeleton, scene.metres_per_unit), static_cast<float>(width) / static_cast<float>(height));
  const std::array skeletons{skeleton};
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  renderer.render({0, 0, width, height}, camera, scene, skeletons);
  return read_framebuffer(width, height, true);
}

TEST(WindowContext, LoadsTheTableFromGlxNotOSMesa) {
  WindowContext window(hidden_window());
  GLint major = 0;
  GLint minor = 0;
  glGetIntegerv(GL_MAJOR_VERSION, &major);
  glGetIntegerv(GL_MINOR_VERSION, &minor);
  EXPECT_GE(major * 10 + minor, 33) << gl_version_string();
  const std::string origin = gl_function_origin();
  EXPECT_EQ(origin.find("OSMesa"), std::string::npos) << origin;
  EXPECT_FALSE(origin.empty());
  std::cout << "window GL: " << gl_version_string() << " / " << gl_renderer_string() << ", functions from " << origin
            << "\n";
}

TEST(ScreenshotWindow, ShowsExactlyWhatTheOffscreenContextRenders) {
  Image offscreen;
  {
    OffscreenContext context(kWidth, kHeight);
    SkeletonRenderer renderer;
    offscreen = draw_walk(renderer, kWidth, kHeight);
  }
  WindowContext window(hidden_window());
  ASSERT_EQ(window.framebuffer_width(), kWidth);
  SkeletonRenderer renderer;
  const Image windowed = draw_walk(renderer, kWidth, kHeight);
  write_png(test::screenshot_dir() / "window_walk_frame25.png", windowed);
  const ImageComparison same = compare_images(windowed, offscreen, {2, 0.0005});
  EXPECT_TRUE(same.passed) << same.summary;
  EXPECT_MATCHES_GOLDEN(windowed, "window_walk_frame25", (Tolerance{16, 0.002}));
}

TEST(ImGuiWindow, GlfwPlatformAndKeyScopesOpenGL3BackendRenderAFrame) {
  WindowContext window(hidden_window());
  test::ImGuiTestContext imgui(kWidth, kHeight);
  ASSERT_TRUE(ImGui_ImplGlfw_InitForOpenGL(window.handle(), true));
  imgui.platform_new_frame = ImGui_ImplGlfw_NewFrame;
  imgui.platform_shutdown = ImGui_ImplGlfw_Shutdown;
  for (int frame = 0; frame < 2; ++frame) {  // the first frame builds the font texture
    imgui.frame(
        [] {
          ImGui::SetNextWindowPos(ImVec2(10, 10));
          ImGui::SetNextWindowSize(ImVec2(200, 100));
          ImGui::Begin("In a window");
          ImGui::TextUnformatted("GLFW + OpenGL3");
          ImGui::End();
        },
        true);
  }
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  const Image image = read_framebuffer(window.framebuffer_width(), window.framebuffer_height(), true);
  write_png(test::screenshot_dir() / "window_imgui.png", image);
  const ImVec4 title = ImGui::GetStyle().Colors[ImGuiCol_TitleBgActive];
  const std::uint8_t* bar = image.pixel(150, 18);
  EXPECT_NEAR(bar[0], title.x * 255, 3);
  EXPECT_NEAR(bar[1], title.y * 255, 3);
  EXPECT_NEAR(bar[2], title.z * 255, 3);
}

}  // namespace
}  // namespace keyscope::render
