#include "keyscope/render/offscreen_context.hpp"

// gl.hpp first: it turns osmesa.h's include of GL/gl.h into a no-op.
#include "keyscope/render/gl.hpp"
#include "keyscope/render/readback.hpp"

// osmesa.h for its types and constants only: libOSMesa is not linked but loaded on the first
// context (see osmesa()).
#include <GL/osmesa.h>

#include <dlfcn.h>

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>

// Set by engine/CMakeLists.txt from the library pkg-config finds.
#ifndef KEYSCOPE_OSMESA_SONAME
#error "KEYSCOPE_OSMESA_SONAME (e.g. libOSMesa.so.8) must be defined"
#endif
#ifndef KEYSCOPE_OSMESA_PATH
#error "KEYSCOPE_OSMESA_PATH (the library's full path) must be defined"
#endif

namespace keyscope::render {

namespace {

// The four OSMesa functions KeyScope calls, taken from libOSMesa with dlsym.
struct OsMesaLibrary {
  decltype(&OSMesaCreateContextAttribs) create_context_attribs = nullptr;
  decltype(&OSMesaMakeCurrent) make_current = nullptr;
  decltype(&OSMesaGetProcAddress) get_proc_address = nullptr;
  decltype(&OSMesaDestroyContext) destroy_context = nullptr;
  std::string error;  // why the library or a function is missing; empty when all loaded
};

std::string last_dl_error() {
  const char* text = dlerror();
  return text != nullptr ? text : "unknown error";
}

// dlsym gives an object pointer; converting it to a function pointer is conditionally supported
// and works on every POSIX system.
template <typename Function>
bool take(void* handle, const char* name, Function& function, std::string& error) {
  dlerror();
  function = reinterpret_cast<Function>(dlsym(handle, name));
  if (function != nullptr) return true;
  error = "OSMesa could not be loaded: " KEYSCOPE_OSMESA_SONAME " has no " + std::string(name) + " (" +
          last_dl_error() + ")";
  return false;
}

OsMesaLibrary load_osmesa() {
  OsMesaLibrary library;
  // RTLD_LOCAL: libOSMesa's own gl* symbols stay out of the global scope (GL comes only through
  // the table), so they cannot clash with a window's libGL.
  void* handle = dlopen(KEYSCOPE_OSMESA_SONAME, RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    const std::string by_soname = last_dl_error();
    // The soname is what the runtime package installs; the configure-time path is a last resort.
    handle = dlopen(KEYSCOPE_OSMESA_PATH, RTLD_NOW | RTLD_LOCAL);
    if (handle == nullptr) {
      // dlerror's text starts with the file it tried.
      library.error = "OSMesa could not be loaded: " + by_soname + "; " + last_dl_error();
      return library;
    }
  }
  // Never dlclosed: LeakSanitizer's suppressions (tests/sanitize) match Mesa's leaks by module,
  // which needs the library still mapped at exit.
  take(handle, "OSMesaCreateContextAttribs", library.create_context_attribs, library.error) &&
      take(handle, "OSMesaMakeCurrent", library.make_current, library.error) &&
      take(handle, "OSMesaGetProcAddress", library.get_proc_address, library.error) &&
      take(handle, "OSMesaDestroyContext", library.destroy_context, library.error);
  return library;
}

// libOSMesa brings libLLVM: linked, it cost every process tens of ms of relocations at start-up,
// though only offscreen drawing needs it. Loaded once, on the first context (a function-local
// static: thread-safe); a failure is kept and thrown by every later context too.
const OsMesaLibrary& osmesa() {
  static const OsMesaLibrary library = load_osmesa();
  if (!library.error.empty()) throw std::runtime_error(library.error);
  return library;
}

void check_size(int width, int height) {
  if (width <= 0 || height <= 0 || width > 16384 || height > 16384) {
    throw std::runtime_error("offscreen context: bad size " + std::to_string(width) + "x" +
                             std::to_string(height) + " (1 to 16384 pixels each way)");
  }
}
}  // namespace

struct OffscreenContext::Impl {
  const OsMesaLibrary* osmesa = nullptr;
  OSMesaContext context = nullptr;
  std::vector<std::uint8_t> buffer;  // OSMesa's colour buffer, bottom row first
};

OffscreenContext::OffscreenContext(int width, int height) : impl_(std::make_unique<Impl>()) {
  check_size(width, height);
  impl_->osmesa = &osmesa();
  const int attributes[] = {OSMESA_FORMAT,     OSMESA_RGBA,         OSMESA_DEPTH_BITS,
                            24,                OSMESA_STENCIL_BITS, 8,
                            OSMESA_PROFILE,    OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION,
                            3,                 OSMESA_CONTEXT_MINOR_VERSION, 3,
                            0};
  impl_->context = impl_->osmesa->create_context_attribs(attributes, nullptr);
  if (impl_->context == nullptr) {
    throw std::runtime_error("OSMesa could not create an OpenGL 3.3 core context");
  }
  resize(width, height);
}

OffscreenContext::~OffscreenContext() {
  if (impl_ && impl_->context != nullptr) impl_->osmesa->destroy_context(impl_->context);
}

void OffscreenContext::make_current() {
  if (impl_->osmesa->make_current(impl_->context, impl_->buffer.data(), GL_UNSIGNED_BYTE, width_, height_) == 0) {
    throw std::runtime_error("OSMesaMakeCurrent failed for a " + std::to_string(width_) + "x" +
                             std::to_string(height_) + " buffer");
  }
  load_gl(impl_->osmesa->get_proc_address);
}

void OffscreenContext::resize(int width, int height) {
  check_size(width, height);
  width_ = width;
  height_ = height;
  impl_->buffer.assign(static_cast<std::size_t>(width) * height * 4, 0);
  make_current();
}

Image OffscreenContext::read_pixels() {
  GLint framebuffer = 0;
  glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &framebuffer);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  Image image = read_framebuffer(width_, height_);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(framebuffer));
  return image;
}

}  // namespace keyscope::render
