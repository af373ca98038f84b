// Which pixels of ImGui's picture change from one frame to the next (viewer/draw_damage.hpp), on
// draw data ImGui makes without GL (font atlas built, draw data left undrawn): a first frame is
// all damage, an unchanged one none, a changed text damages its glyphs and nothing far from
// them, a moved window both places.
#include <gtest/gtest.h>

#include <imgui.h>

#include <functional>
#include <string>
#include <vector>

#include "viewer/damage_boxes.hpp"
#include "viewer/draw_damage.hpp"

namespace kv = keyscope::viewer;

namespace {

constexpr int kWidth = 640;
constexpr int kHeight = 400;
const kv::PixelBox kScreen{0, 0, kWidth, kHeight};

// An ImGui context of its own whose frames run a body of widgets and give their draw data.
class Frames {
 public:
  Frames() : context_(ImGui::CreateContext()) {
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;
    io.LogFilename = nullptr;
    io.DisplaySize = ImVec2(kWidth, kHeight);
    io.DeltaTime = 1.0f / 60.0f;
    unsigned char* pixels = nullptr;
    int w = 0, h = 0;
    io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);  // what a renderer backend does
  }
  ~Frames() { ImGui::DestroyContext(context_); }
  Frames(const Frames&) = delete;
  Frames& operator=(const Frames&) = delete;

  // One frame of `body`. A window's first frame differs from the next ones (ImGui focuses it
  // then), so tests start tracking from the second.
  const ImDrawData& run(const std::function<void()>& body) {
    ImGui::SetCurrentContext(context_);
    ImGui::NewFrame();
    body();
    ImGui::Render();
    return *ImGui::GetDrawData();
  }

 private:
  ImGuiContext* context_;
};

// A fixed window at `pos` with two lines of text; the first line's rectangle goes to `first`.
std::function<void()> two_lines(ImVec2 pos, std::string first_line, kv::PixelBox* first = nullptr,
                                kv::PixelBox* second = nullptr) {
  return [=] {
    ImGui::SetNextWindowPos(pos);
    ImGui::SetNextWindowSize(ImVec2(220, 90));
    ImGui::Begin("lines", nullptr, ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoTitleBar);
    const auto item_box = [] {
      const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
      return kv::PixelBox{static_cast<int>(a.x), static_cast<int>(a.y), static_cast<int>(b.x), static_cast<int>(b.y)};
    };
    ImGui::TextUnformatted(first_line.c_str());
    if (first != nullptr) *first = item_box();
    ImGui::TextUnformatted("a line that stays the same");
    if (second != nullptr) *second = item_box();
    ImGui::End();
  };
}

long long covered(const kv::PixelBox& box, const std::vector<kv::PixelBox>& boxes) {
  long long area = 0;
  for (const kv::PixelBox& b : boxes) area += box.intersect(b).area();
  return area;
}

void expect_disjoint_inside_screen(const std::vector<kv::PixelBox>& boxes) {
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    EXPECT_EQ(boxes[i].intersect(kScreen), boxes[i]) << "box " << i << " leaves the framebuffer";
    for (std::size_t j = i + 1; j < boxes.size(); ++j) EXPECT_FALSE(boxes[i].overlaps(boxes[j]));
  }
}

}  // namespace

TEST(DrawDamage, AFirstFrameIsWholeAndAnUnchangedOneIsNothing) {
  Frames frames;
  kv::DrawDamageTracker tracker;
  const auto body = two_lines(ImVec2(40, 40), "frame 100");
  frames.run(body);
  const std::vector<kv::PixelBox> first = tracker.damage_boxes(frames.run(body), 1.0f, kWidth, kHeight);
  ASSERT_EQ(first.size(), 1u);
  EXPECT_EQ(first[0], kScreen);
  EXPECT_TRUE(tracker.damage_boxes(frames.run(body), 1.0f, kWidth, kHeight).empty());
  // Another scale or size, or forget(): the whole framebuffer again.
  const std::vector<kv::PixelBox> other_size = tracker.damage_boxes(frames.run(body), 1.0f, kWidth, kHeight - 10);
  ASSERT_EQ(other_size.size(), 1u);
  EXPECT_EQ(other_size[0], (kv::PixelBox{0, 0, kWidth, kHeight - 10}));
  tracker.damage_boxes(frames.run(body), 1.0f, kWidth, kHeight);
  tracker.forget();
  EXPECT_EQ(tracker.damage_boxes(frames.run(body), 1.0f, kWidth, kHeight), std::vector<kv::PixelBox>{kScreen});
}

TEST(DrawDamage, AChangedTextDamagesItsGlyphsOnly) {
  Frames frames;
  kv::DrawDamageTracker tracker;
  kv::PixelBox line, other;
  tracker.damage_boxes(frames.run(two_lines(ImVec2(40, 40), "frame 100", &line, &other)), 1.0f, kWidth, kHeight);
  tracker.damage_boxes(frames.run(two_lines(ImVec2(40, 40), "frame 100", &line, &other)), 1.0f, kWidth, kHeight);
  const std::vector<kv::PixelBox> boxes =
      tracker.damage_boxes(frames.run(two_lines(ImVec2(40, 40), "frame 101", &line, &other)), 1.0f, kWidth, kHeight);
  ASSERT_FALSE(boxes.empty());
  expect_disjoint_inside_screen(boxes);
  // Only the last glyph changed: everything damaged lies in its cell (with the pixel of room
  // a triangle's box has and a pixel of rounding), and something there is.
  const int glyph_width = (line.x1 - line.x0) / 9;
  const kv::PixelBox last_cell{line.x1 - glyph_width - 2, line.y0 - 2, line.x1 + 2, line.y1 + 2};
  EXPECT_GT(covered(last_cell, boxes), 0);
  for (const kv::PixelBox& b : boxes) EXPECT_EQ(b.intersect(last_cell), b) << "damage away from the changed glyph";
  EXPECT_EQ(covered(other, boxes), 0) << "the unchanged line was damaged";
}

TEST(DrawDamage, AMovedWindowDamagesWhereItWasAndWhereItIs) {
  Frames frames;
  kv::DrawDamageTracker tracker;
  tracker.damage_boxes(frames.run(two_lines(ImVec2(40, 40), "frame 1")), 1.0f, kWidth, kHeight);
  tracker.damage_boxes(frames.run(two_lines(ImVec2(40, 40), "frame 1")), 1.0f, kWidth, kHeight);
  const std::vector<kv::PixelBox> boxes =
      tracker.damage_boxes(frames.run(two_lines(ImVec2(300, 250), "frame 1")), 1.0f, kWidth, kHeight);
  expect_disjoint_inside_screen(boxes);
  const kv::PixelBox before{40, 40, 260, 130}, after{300, 250, 520, 340};
  EXPECT_EQ(covered(before, boxes), before.area());
  EXPECT_EQ(covered(after, boxes), after.area());
  EXPECT_LT(covered(kScreen, boxes), kScreen.area() / 2) << "the boxes should stay near the two places";
}

TEST(DrawDamage, OtherDamageJoinsAndTheTrianglesAreKeptForTheirScaleOnly) {
  Frames frames;
  kv::DrawDamageTracker tracker;
  const auto body = two_lines(ImVec2(40, 40), "frame 7");
  frames.run(body);
  tracker.damage_boxes(frames.run(body), 1.0f, kWidth, kHeight);
  const kv::PixelBox picture{400, 300, 464, 340};
  const ImDrawData& data = frames.run(body);
  const std::vector<kv::PixelBox> boxes = tracker.damage_boxes(data, 1.0f, kWidth, kHeight, {picture, {630, 390, 700, 450}});
  EXPECT_EQ(covered(picture, boxes), picture.area());
  EXPECT_EQ(covered(kScreen, boxes), picture.area() + 100) << "the draw data did not change: the given damage only";
  EXPECT_EQ(covered(kv::PixelBox{630, 390, 640, 400}, boxes), 100) << "damage beyond the edge is cut to it";
  expect_disjoint_inside_screen(boxes);
  ASSERT_GT(data.CmdListsCount, 0);
  const ImDrawList* list = data.CmdLists[0];
  EXPECT_NE(tracker.known_triangles(list, 1.0f, kHeight), nullptr);
  EXPECT_EQ(tracker.known_triangles(list, 2.0f, kHeight), nullptr);
  EXPECT_EQ(tracker.known_triangles(list, 1.0f, kHeight + 1), nullptr);
  tracker.forget();
  EXPECT_EQ(tracker.known_triangles(list, 1.0f, kHeight), nullptr);
}
