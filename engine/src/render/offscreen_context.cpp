#include "keyscope/render/offscreen_context.hpp"

// gl.hpp first: it turns osmesa.h's include of GL/gl.h into a no-op.
#include "keyscope/render/gl.hpp"
#include "keyscope/render/readback.hpp"

#include <GL/osmesa.h>

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>

namespace keyscope::render {

struct OffscreenContext::Impl {
  OSMesaContext context = nullptr;
  std::vector<std::uint8_t> buffer;  // OSMesa's colour buffer, bottom row first
};

namespace {
void check_size(int width, int height) {
  if (width <= 0 || height <= 0 || width > 16384 || height > 16384) {
    throw std::runtime_error("offscreen context: bad size " + std::to_string(width) + "x" +
                             std::to_string(height) + " (1 to 16384 pixels each way)");
  }
}
}  // namespace

OffscreenContext::OffscreenContext(int width, int height) : impl_(std::make_unique<Impl>()) {
  check_size(width, height);
  const int attributes[] = {OSMESA_FORMAT,     OSMESA_RGBA,         OSMESA_DEPTH_BITS,
                            24,                OSMESA_STENCIL_BITS, 8,
                            OSMESA_PROFILE,    OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION,
                            3,                 OSMESA_CONTEXT_MINOR_VERSION, 3,
                            0};
  impl_->context = OSMesaCreateContextAttribs(attributes, nullptr);
  if (impl_->context == nullptr) {
    throw std::runtime_error("OSMesa could not create an OpenGL 3.3 core context");
  }
  resize(width, height);
}

OffscreenContext::~OffscreenContext() {
  if (impl_ && impl_->context != nullptr) OSMesaDestroyContext(impl_->context);
}

void OffscreenContext::make_current() {
  if (OSMesaMakeCurrent(impl_->context, impl_->buffer.data(), GL_UNSIGNED_BYTE, width_, height_) == 0) {
    throw std::runtime_error("OSMesaMakeCurrent failed for a " + std::to_string(width_) + "x" +
                             std::to_string(height_) + " buffer");
  }
  load_gl(&OSMesaGetProcAddress);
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
