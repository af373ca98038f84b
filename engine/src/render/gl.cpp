#include "keyscope/render/gl.hpp"

#include <dlfcn.h>

#include <stdexcept>
#include <string>

namespace keyscope::render {

GlFunctionTable gl_table;

namespace {
bool loaded = false;

std::string gl_string(GLenum name) {
  if (!loaded) return {};
  const auto* text = reinterpret_cast<const char*>(glGetString(name));
  return text ? text : "";
}
}  // namespace

void load_gl(GetProcAddress get_proc_address) {
  if (get_proc_address == nullptr) throw std::runtime_error("load_gl: no get-proc-address function");
  GlFunctionTable table;
  // Function pointers of different types convert only through reinterpret_cast; the GL ABI
  // guarantees the pointer returned for a name has that name's signature.
#define KEYSCOPE_GL_LOAD(type, name, required)                                              \
  table.name##_ = reinterpret_cast<type>(get_proc_address(#name));                          \
  if ((required) && table.name##_ == nullptr) {                                             \
    throw std::runtime_error("load_gl: the current GL context has no " #name                \
                             " (an OpenGL 3.3 core context is needed)");                    \
  }
  KEYSCOPE_GL_FUNCTIONS(KEYSCOPE_GL_LOAD)
#undef KEYSCOPE_GL_LOAD
  gl_table = table;
  loaded = true;
}

bool gl_loaded() { return loaded; }

std::string gl_function_origin() {
  if (!loaded) return {};
  Dl_info info{};
  // dladdr takes an object pointer; converting a function pointer to void* is conditionally
  // supported and works on every POSIX system.
  if (dladdr(reinterpret_cast<void*>(gl_table.glGetString_), &info) == 0 || info.dli_fname == nullptr) {
    return {};
  }
  return info.dli_fname;
}

std::string gl_version_string() { return gl_string(GL_VERSION); }
std::string gl_renderer_string() { return gl_string(GL_RENDERER); }

}  // namespace keyscope::render
