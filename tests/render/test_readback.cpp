// Reading the bound framebuffer back (keyscope/render/readback.hpp): the picture's top row
// first, alpha made opaque when asked, nothing for an empty size.
#include <gtest/gtest.h>

#include "keyscope/render/gl.hpp"
#include "keyscope/render/offscreen_context.hpp"
#include "keyscope/render/readback.hpp"

namespace keyscope::render {
namespace {

TEST(Readback, TopRowFirstAndAlphaAsDrawnOrOpaque) {
  OffscreenContext context(6, 4);
  glClearColor(0, 0, 1, 0);  // blue, fully transparent
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_SCISSOR_TEST);
  glScissor(0, 3, 6, 1);  // GL's top row (y = 3 from the bottom): red
  glClearColor(1, 0, 0, 0.5f);
  glClear(GL_COLOR_BUFFER_BIT);
  glDisable(GL_SCISSOR_TEST);
  const Image drawn = read_framebuffer(6, 4);
  ASSERT_EQ(drawn.width, 6);
  ASSERT_EQ(drawn.height, 4);
  EXPECT_EQ(drawn.pixel(3, 0)[0], 255);  // the picture's row 0 is GL's top row
  EXPECT_NEAR(drawn.pixel(3, 0)[3], 128, 1);
  EXPECT_EQ(drawn.pixel(3, 3)[2], 255);
  EXPECT_EQ(drawn.pixel(3, 3)[3], 0);
  const Image opaque = read_framebuffer(6, 4, true);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 6; ++x) EXPECT_EQ(opaque.pixel(x, y)[3], 255) << x << ", " << y;
  EXPECT_EQ(opaque.pixel(3, 0)[0], 255);
}

TEST(Readback, AnEmptySizeReadsNothing) {
  OffscreenContext context(4, 4);
  EXPECT_TRUE(read_framebuffer(0, 4).empty());
  EXPECT_TRUE(read_framebuffer(4, -1).empty());
}

}  // namespace
}  // namespace keyscope::render
