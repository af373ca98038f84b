// The viewer's keys through the real GLFW platform backend, in a (hidden) window under Xvfb: the
// key map the input tests assume (ui_driver.hpp) is the backend's, and a key event as GLFW
// delivers it reaches the playback through the panels. Run by ctest through with_xvfb.sh.
#include <gtest/gtest.h>

#include <backends/imgui_impl_glfw.h>

#include <memory>
#include <string>

#include "keyscope/render/window_context.hpp"
#include "ui_driver.hpp"
#include "viewer/library_bridge.hpp"

namespace kv = keyscope::viewer;

namespace {

const std::string kClip0101 = std::string(KEYSCOPE_CMU_DIR) + "/01_01.bvh";

class ViewerWindowInput : public ::testing::Test {
 protected:
  void SetUp() override {
    keyscope::render::WindowOptions options;
    options.visible = false;
    options.vsync = false;
    window = std::make_unique<keyscope::render::WindowContext>(options);
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;
    unsigned char* pixels = nullptr;
    int w = 0, h = 0;
    io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);  // no renderer backend: nothing is drawn
    ASSERT_TRUE(ImGui_ImplGlfw_InitForOpenGL(window->handle(), true));
    ASSERT_TRUE(state.open(kClip0101)) << state.load_error();
    frame();
  }
  void TearDown() override {
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
  }
  void frame() {
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    kv::draw_ui(state, ui);
    ImGui::Render();
  }
  // A key's press and release as GLFW reports them to the callback the backend installed.
  void key(int glfw_key) {
    ImGui_ImplGlfw_KeyCallback(window->handle(), glfw_key, 0, GLFW_PRESS, 0);
    frame();
    ImGui_ImplGlfw_KeyCallback(window->handle(), glfw_key, 0, GLFW_RELEASE, 0);
    frame();
  }

  std::unique_ptr<keyscope::render::WindowContext> window;
  kv::ViewerState state{kv::load_clip_file, kv::library_extractor()};
  kv::UiState ui;
};

}  // namespace

TEST_F(ViewerWindowInput, TheDriversKeyMapIsTheBackends) {
  ImGuiIO driver_io;
  keyscope::test::UiDriver::install_glfw_key_map(driver_io);
  const ImGuiIO& backend = ImGui::GetIO();
  for (int k = 0; k < ImGuiKey_COUNT; ++k) EXPECT_EQ(driver_io.KeyMap[k], backend.KeyMap[k]) << "ImGuiKey " << k;
}

TEST_F(ViewerWindowInput, GlfwKeyEventsDriveThePlayback) {
  state.playback().seek(100);
  key(GLFW_KEY_RIGHT);
  EXPECT_EQ(state.frame(), 101);
  key(GLFW_KEY_LEFT);
  key(GLFW_KEY_LEFT);
  EXPECT_EQ(state.frame(), 99);
  key(GLFW_KEY_END);
  EXPECT_EQ(state.frame(), state.clip()->frame_count() - 1);
  key(GLFW_KEY_HOME);
  EXPECT_EQ(state.frame(), 0);
  key(GLFW_KEY_PAGE_DOWN);
  EXPECT_EQ(state.frame(), state.extraction().keys.at(state.extraction().keys.front() == 0 ? 1 : 0));
  key(GLFW_KEY_SPACE);
  EXPECT_TRUE(state.playback().playing());
  key(GLFW_KEY_SPACE);
  EXPECT_FALSE(state.playback().playing());
}
