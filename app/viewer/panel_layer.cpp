#include "panel_layer.hpp"

#include <stdexcept>

namespace keyscope::viewer {

PanelLayer::~PanelLayer() {
  if (colour_ != 0) glDeleteTextures(1, &colour_);
  if (framebuffer_ != 0) glDeleteFramebuffers(1, &framebuffer_);
}

bool PanelLayer::ensure(int width, int height) {
  if (framebuffer_ != 0 && width == width_ && height == height_) return false;
  if (colour_ != 0) glDeleteTextures(1, &colour_);
  if (framebuffer_ == 0) glGenFramebuffers(1, &framebuffer_);
  glGenTextures(1, &colour_);
  glBindTexture(GL_TEXTURE_2D, colour_);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glBindTexture(GL_TEXTURE_2D, 0);
  GLint previous = 0;
  glGetIntegerv(GL_FRAMEBUFFER_BINDING, &previous);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, colour_, 0);
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(previous));
  if (status != GL_FRAMEBUFFER_COMPLETE) throw std::runtime_error("viewer: the panel layer's framebuffer is incomplete");
  width_ = width;
  height_ = height;
  damage.forget();
  return true;
}

void PanelLayer::copy_into(GLuint target, const std::vector<PixelBox>& boxes) const {
  glDisable(GL_SCISSOR_TEST);  // the scissor would cut the copy too
  glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, target);
  for (const PixelBox& b : boxes) {
    if (b.empty()) continue;
    const int y0 = height_ - b.y1, y1 = height_ - b.y0;  // GL rows from the bottom
    glBlitFramebuffer(b.x0, y0, b.x1, y1, b.x0, y0, b.x1, y1, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  }
  glBindFramebuffer(GL_FRAMEBUFFER, target);
}

}  // namespace keyscope::viewer
