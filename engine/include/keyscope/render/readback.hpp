#pragma once
// Reading pixels back from GL as an Image (top row first), from any context.
#include "keyscope/render/image.hpp"

namespace keyscope::render {

// Finishes GL work and reads width x height RGBA8 pixels from the origin of the bound read
// framebuffer (for a window: its back buffer, before the swap). Rows are flipped so row 0 is
// the top; alpha is forced to 255 when opaque is true (a window's alpha means nothing).
Image read_framebuffer(int width, int height, bool opaque = false);

}  // namespace keyscope::render
