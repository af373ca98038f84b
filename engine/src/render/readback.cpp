#include "keyscope/render/readback.hpp"

#include <algorithm>
#include <cstddef>

#include "keyscope/render/gl.hpp"

namespace keyscope::render {

Image read_framebuffer(int width, int height, bool opaque) {
  if (width <= 0 || height <= 0) return {};
  Image image(width, height);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glFinish();
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba.data());
  // GL's rows go bottom-up; PNG's top-down.
  const auto row = static_cast<std::ptrdiff_t>(width) * 4;
  for (int y = 0; y < height / 2; ++y) {
    std::swap_ranges(image.rgba.begin() + y * row, image.rgba.begin() + (y + 1) * row,
                     image.rgba.begin() + (height - 1 - y) * row);
  }
  if (opaque) {
    for (std::size_t i = 3; i < image.rgba.size(); i += 4) image.rgba[i] = 255;
  }
  return image;
}

}  // namespace keyscope::render
