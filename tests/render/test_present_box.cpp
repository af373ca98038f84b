// PresentMode::Regions' one copy: the bounding box of the changed boxes, clipped to the
// framebuffer. (That the window then shows the frame is WindowPresentRegions.UnderXvfb's test.)
#include <gtest/gtest.h>

#include <vector>

#include "keyscope/render/window_context.hpp"

using keyscope::render::FramebufferBox;
using keyscope::render::present_box;

TEST(PresentBox, NothingChangedCopiesNothing) {
  EXPECT_TRUE(present_box({}, 1280, 720).empty());
  const std::vector<FramebufferBox> outside{{1300, 0, 1400, 50}, {10, -40, 20, 0}, {5, 5, 5, 60}};
  EXPECT_TRUE(present_box(outside, 1280, 720).empty());
}

TEST(PresentBox, CoversEveryChangedBoxInOneCopy) {
  const std::vector<FramebufferBox> changed{{300, 20, 1100, 500}, {10, 600, 40, 610}, {1200, 700, 1210, 716}};
  const FramebufferBox box = present_box(changed, 1280, 720);
  EXPECT_EQ(box, (FramebufferBox{10, 20, 1210, 716}));
  for (const FramebufferBox& b : changed)
    EXPECT_TRUE(box.x0 <= b.x0 && box.y0 <= b.y0 && b.x1 <= box.x1 && b.y1 <= box.y1);
}

TEST(PresentBox, ClipsToTheFramebufferAndSkipsEmptyBoxes) {
  const std::vector<FramebufferBox> changed{{-20, 100, 50, 900}, {600, 300, 600, 400}, {700, 10, 2000, 20}};
  EXPECT_EQ(present_box(changed, 1280, 720), (FramebufferBox{0, 10, 1280, 720}));
  const std::vector<FramebufferBox> one{{100, 200, 140, 260}};
  EXPECT_EQ(present_box(one, 1280, 720), one.front());
}
