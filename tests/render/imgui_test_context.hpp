#pragma once
// One Dear ImGui context with KeyScope's OpenGL3 backend for a test, torn down after it, and one
// whole ImGui frame drawn into the current framebuffer: the set-up the offscreen (OSMesa) and
// the window (GLFW, under Xvfb) tests share. Needs a current GL context with the table loaded.
#include <imgui.h>

#include <functional>

#include "keyscope/render/gl.hpp"
#include "keyscope/render/imgui_backend.hpp"

namespace keyscope::test {

class ImGuiTestContext {
 public:
  // width, height: the display size ImGui lays out for (a platform backend may set it itself).
  ImGuiTestContext(int width, int height) {
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;  // no imgui.ini written by tests
    io.DisplaySize = ImVec2(static_cast<float>(width), static_cast<float>(height));
    io.DeltaTime = 1.0f / 60.0f;
    ImGui::StyleColorsDark();
    render::init_imgui_renderer();
  }
  ~ImGuiTestContext() {
    if (platform_shutdown) platform_shutdown();
    ImGui_ImplOpenGL3_Shutdown();
    ImGui::DestroyContext();
  }
  ImGuiTestContext(const ImGuiTestContext&) = delete;
  ImGuiTestContext& operator=(const ImGuiTestContext&) = delete;

  // A platform backend's per-frame and shut-down calls (GLFW's in the window test).
  std::function<void()> platform_new_frame;
  std::function<void()> platform_shutdown;

  // One frame: the backends' NewFrame, `draw` (ImGui calls), Render, and the draw data into the
  // bound framebuffer, cleared to black first when asked.
  void frame(const std::function<void()>& draw, bool clear_to_black = false) {
    ImGui_ImplOpenGL3_NewFrame();
    if (platform_new_frame) platform_new_frame();
    ImGui::NewFrame();
    draw();
    ImGui::Render();
    if (clear_to_black) {
      glClearColor(0, 0, 0, 1);
      glClear(GL_COLOR_BUFFER_BIT);
    }
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  }
};

}  // namespace keyscope::test
