#include "keyscope/render/imgui_backend.hpp"

#include <stdexcept>

#include "keyscope/render/gl.hpp"

// Defined in imgui_opengl3_marker.cpp, compiled into keyscope_imgui_opengl3 next to the backend:
// referencing it pulls that archive member in, so the linker takes this build of
// ImGui_ImplOpenGL3_* and never libimgui.a's (a mix would be a duplicate-symbol error).
extern "C" int keyscope_imgui_opengl3_custom_loader;

namespace keyscope::render {

bool imgui_renderer_uses_keyscope_loader() { return keyscope_imgui_opengl3_custom_loader == 1; }

void init_imgui_renderer() {
  if (!gl_loaded()) throw std::runtime_error("ImGui renderer: no GL context is current (load_gl first)");
  if (ImGui::GetCurrentContext() == nullptr) throw std::runtime_error("ImGui renderer: no ImGui context");
  if (!ImGui_ImplOpenGL3_Init(kImGuiGlslVersion)) {
    throw std::runtime_error("ImGui renderer: ImGui_ImplOpenGL3_Init failed");
  }
}

}  // namespace keyscope::render
