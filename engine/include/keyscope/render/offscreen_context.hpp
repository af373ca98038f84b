#pragma once
// An OpenGL 3.3+ core context with no display, through OSMesa (Mesa's llvmpipe). Creating one
// makes it current and loads keyscope::render's GL table through OSMesaGetProcAddress.
#include <cstdint>
#include <memory>
#include <vector>

#include "keyscope/render/image.hpp"

namespace keyscope::render {

class OffscreenContext {
 public:
  // A width x height RGBA8 default framebuffer with a 24-bit depth and 8-bit stencil buffer.
  // Throws std::runtime_error when OSMesa cannot give a 3.3 core context.
  OffscreenContext(int width, int height);
  ~OffscreenContext();
  OffscreenContext(const OffscreenContext&) = delete;
  OffscreenContext& operator=(const OffscreenContext&) = delete;

  int width() const { return width_; }
  int height() const { return height_; }

  // Makes this context current on the calling thread and reloads the GL table for it.
  void make_current();
  // A new size for the default framebuffer (its contents are lost). Keeps the context current.
  void resize(int width, int height);

  // Finishes all GL work and returns the default framebuffer, top row first.
  Image read_pixels();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int width_ = 0;
  int height_ = 0;
};

}  // namespace keyscope::render
