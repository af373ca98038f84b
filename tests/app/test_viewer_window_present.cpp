// The viewer's window presenting regions (render::PresentMode::Regions, `keyscope view --present
// regions`, the default under a software renderer): the host draws only what changed into a back
// buffer that is never swapped, and the window copies only the changed boxes to the screen. Under
// Xvfb, read back from the X server: after every kind of change the window shows exactly the
// frame the back buffer holds. Run by ctest through with_xvfb.sh.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "keyscope/render/gl.hpp"
#include "keyscope/render/readback.hpp"
#include "keyscope/render/window_context.hpp"
#include "viewer/library_bridge.hpp"
#include "viewer/viewer_host.hpp"
#include "viewer/viewer_state.hpp"

// Last: Xlib's macros (Success, None, Status...) would break the headers above.
#include <X11/Xlib.h>
#include <X11/Xutil.h>

namespace kv = keyscope::viewer;
using keyscope::render::Image;

namespace {

constexpr int kWidth = 1280;
constexpr int kHeight = 720;
const char* const kTitle = "KeyScope present-regions test";
const std::string kClip0101 = std::string(KEYSCOPE_CMU_DIR) + "/01_01.bvh";

// The X window with this title, found from the root on a connection of the test's own.
Window find_window(Display* display, Window under, const std::string& title) {
  char* name = nullptr;
  if (XFetchName(display, under, &name) != 0 && name != nullptr) {
    const bool found = title == name;
    XFree(name);
    if (found) return under;
  }
  Window root = 0, parent = 0;
  Window* children = nullptr;
  unsigned count = 0;
  if (XQueryTree(display, under, &root, &parent, &children, &count) == 0) return 0;
  Window result = 0;
  for (unsigned i = 0; i < count && result == 0; ++i) result = find_window(display, children[i], title);
  if (children != nullptr) XFree(children);
  return result;
}

// What the X server shows in the window, top row first, RGBA (alpha 255).
Image window_pixels(Display* display, Window window) {
  XImage* picture = XGetImage(display, window, 0, 0, kWidth, kHeight, AllPlanes, ZPixmap);
  Image out(kWidth, kHeight);
  if (picture == nullptr) return Image(0, 0);
  const auto channel = [](unsigned long pixel, unsigned long mask) {
    int shift = 0;
    while (mask != 0 && (mask & 1UL) == 0) {
      mask >>= 1;
      ++shift;
    }
    return static_cast<std::uint8_t>(((pixel >> shift) & mask) * 255 / (mask == 0 ? 1 : mask));
  };
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      const unsigned long pixel = XGetPixel(picture, x, y);
      std::uint8_t* at = out.rgba.data() + (static_cast<std::size_t>(y) * kWidth + static_cast<std::size_t>(x)) * 4;
      at[0] = channel(pixel, picture->red_mask);
      at[1] = channel(pixel, picture->green_mask);
      at[2] = channel(pixel, picture->blue_mask);
      at[3] = 255;
    }
  XDestroyImage(picture);
  return out;
}

long long differing_pixels(const Image& a, const Image& b) {
  if (a.width != b.width || a.height != b.height) return -1;
  long long count = 0;
  for (std::size_t i = 0; i < a.rgba.size(); i += 4)
    if (a.rgba[i] != b.rgba[i] || a.rgba[i + 1] != b.rgba[i + 1] || a.rgba[i + 2] != b.rgba[i + 2]) ++count;
  return count;
}

class WindowPresentRegions : public ::testing::Test {
 protected:
  void SetUp() override {
    keyscope::render::WindowOptions options;
    options.width = kWidth;
    options.height = kHeight;
    options.title = kTitle;
    options.visible = true;  // the X server keeps no pixels of an unmapped window
    options.vsync = false;
    window = std::make_unique<keyscope::render::WindowContext>(options);
    ASSERT_EQ(window->framebuffer_width(), kWidth);
    ASSERT_TRUE(window->can_present_regions()) << "Mesa's GLX under Xvfb has GLX_MESA_copy_sub_buffer";
    EXPECT_TRUE(window->software_renderer()) << keyscope::render::gl_renderer_string();
    display = XOpenDisplay(nullptr);
    ASSERT_NE(display, nullptr);
    x_window = find_window(display, DefaultRootWindow(display), kTitle);
    ASSERT_NE(x_window, 0u) << "no X window titled \"" << kTitle << "\"";
    ASSERT_TRUE(state.open(kClip0101)) << state.load_error();
    state.playback().seek(400);
    ui.prefs.path_field = "01_01.bvh";
    ui.prefs.hide_timings = true;
    host = std::make_unique<kv::ViewerHost>(state, ui);
    host->set_persistent_framebuffer(true);
  }
  void TearDown() override {
    host.reset();
    if (display != nullptr) XCloseDisplay(display);
  }

  // One frame, presented as `keyscope view` presents it: its changed boxes only.
  void frame_and_present() {
    host->frame(kWidth, kHeight, 0.0);
    std::vector<keyscope::render::FramebufferBox> changed;
    for (const kv::PixelBox& box : host->changed_boxes()) changed.push_back({box.x0, box.y0, box.x1, box.y1});
    window->present(keyscope::render::PresentMode::Regions, changed);
    glFinish();
  }

  void expect_window_shows_the_frame(const char* when) {
    XSync(display, False);
    const Image shown = window_pixels(display, x_window);
    const Image frame = keyscope::render::read_framebuffer(kWidth, kHeight, /*opaque=*/true);
    EXPECT_EQ(differing_pixels(shown, frame), 0) << when << ": the window does not show the back buffer's frame";
  }

  std::unique_ptr<keyscope::render::WindowContext> window;
  Display* display = nullptr;
  Window x_window = 0;
  kv::ViewerState state{kv::load_clip_file, kv::library_extractor()};
  kv::UiState ui;
  std::unique_ptr<kv::ViewerHost> host;
};

}  // namespace

TEST_F(WindowPresentRegions, TheWindowShowsEveryFrameWholeFromItsChangedBoxes) {
  frame_and_present();  // the first frame: everything
  expect_window_shows_the_frame("first");
  frame_and_present();  // ImGui settles its windows' sizes in the first frames
  frame_and_present();
  expect_window_shows_the_frame("settled");
  frame_and_present();
  ASSERT_EQ(host->changed_boxes().size(), 1u) << "a frame without change presents the viewport alone";
  expect_window_shows_the_frame("still");

  for (int f = 0; f < 5; ++f) {
    state.playback().seek(401 + f);
    frame_and_present();
  }
  expect_window_shows_the_frame("playing");

  state.select_cluster(4);
  frame_and_present();
  expect_window_shows_the_frame("cluster");

  const int joint = kv::first_turning_joint(state.clip()->motion);
  ASSERT_GE(joint, 0);
  state.set_joint_weight(joint, state.request().joint_weights[static_cast<std::size_t>(joint)] * 0.5);
  ASSERT_FALSE(state.added_keys().empty() && state.removed_keys().empty()) << "the weight change moved no key";
  frame_and_present();
  expect_window_shows_the_frame("weight change");

  ui.prefs.scene.reconstruction_view = kv::ReconstructionView::Overlay;
  state.set_method("uniform");
  frame_and_present();
  frame_and_present();
  expect_window_shows_the_frame("method and overlay");

  EXPECT_FALSE(state.open("/no/such/clip.bvh"));
  frame_and_present();
  expect_window_shows_the_frame("a bad file's error");
}

// Swapping instead leaves the back buffer undefined, and the host then keeps its panels in a
// layer: the frame after a swap is still whole.
TEST_F(WindowPresentRegions, SwappingWithTheLayerPathShowsTheFrameToo) {
  host->set_persistent_framebuffer(false);
  for (int f = 0; f < 3; ++f) {
    state.playback().seek(700 + f);
    host->frame(kWidth, kHeight, 0.0);
    EXPECT_EQ(host->changed_boxes().size(), 1u) << "without a persistent framebuffer every frame is whole";
    window->present(keyscope::render::PresentMode::Swap);
  }
  // The frame just presented is the front buffer now; draw the same state again and compare
  // what the window shows with it.
  host->frame(kWidth, kHeight, 0.0);
  const Image frame = keyscope::render::read_framebuffer(kWidth, kHeight, /*opaque=*/true);
  XSync(display, False);
  EXPECT_EQ(differing_pixels(window_pixels(display, x_window), frame), 0);
}
