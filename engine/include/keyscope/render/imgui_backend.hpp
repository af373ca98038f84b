#pragma once
// Dear ImGui's OpenGL3 renderer backend, built from Debian's source
// (/usr/share/doc/libimgui-dev/examples/backends/imgui_impl_opengl3.cpp) with
// IMGUI_IMPL_OPENGL_LOADER_CUSTOM against keyscope::render's GL table. Debian's prebuilt
// libimgui.a has the same backend with its own gl3w loader, which asks GLX for the functions
// and fails under OSMesa; this one works in a GLFW window and offscreen alike, because the table
// is loaded from whichever context is current (WindowContext or OffscreenContext).
//
// Use the ImGui_ImplOpenGL3_* functions as usual (after a context is current), with
// kImGuiGlslVersion. The GLFW platform backend (imgui_impl_glfw.h) comes from libimgui.a.
#include <imgui.h>

#include <backends/imgui_impl_opengl3.h>

namespace keyscope::render {

inline constexpr const char* kImGuiGlslVersion = "#version 330 core";

// ImGui_ImplOpenGL3_Init(kImGuiGlslVersion) after checking that a context is current and the GL
// table loaded. Throws std::runtime_error otherwise or when the backend fails.
void init_imgui_renderer();

// True when the ImGui OpenGL3 backend linked in is KeyScope's (custom loader) build, not the
// prebuilt one of libimgui.a: the test and `keyscope render` check it.
bool imgui_renderer_uses_keyscope_loader();

}  // namespace keyscope::render
