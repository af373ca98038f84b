// Compiled into the same object as Debian's imgui_impl_opengl3.cpp (see engine/CMakeLists.txt):
// a symbol libimgui.a does not have, so that pulling it in pulls KeyScope's backend build in.
#include "imgui_impl_opengl3.cpp"  // NOLINT: the backend source, from Debian's doc folder

extern "C" {
int keyscope_imgui_opengl3_custom_loader = 1;
}
