// The viewer's panels at a laptop's size and up (suite ViewerLayout): at 1024x600, and at every
// size above it the tests try, nothing falls off a panel and every label is whole. Checked on
// ImGui's own measures after a frame of the real panels (ui_driver.hpp, no GL): each window lies
// in the display and its items end inside its work rectangle (a window that cannot scroll, also
// at its bottom), each table column holds its widest cell and header, each tab shows its whole
// label; and the toolbar's controls answer the mouse inside the toolbar. On CMU 01_01.
#include <gtest/gtest.h>

#include <imgui.h>
#include <imgui_internal.h>

#include <algorithm>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "ui_driver.hpp"
#include "viewer/library_bridge.hpp"

namespace kv = keyscope::viewer;
using keyscope::test::UiDriver;

namespace {

const std::string kClip0101 = std::string(KEYSCOPE_CMU_DIR) + "/01_01.bvh";

// Half a pixel of room for ImGui's rounding of positions.
constexpr float kSlack = 0.5f;

std::shared_ptr<const kv::LoadedClip> clip_0101() {
  static const std::shared_ptr<const kv::LoadedClip> clip = [] {
    kv::LoadResult loaded = kv::load_clip_file(kClip0101);
    EXPECT_TRUE(loaded.clip) << loaded.error;
    return loaded.clip;
  }();
  return clip;
}

std::string where(const ImGuiWindow& w) { return std::string("window \"") + w.Name + "\""; }

// What the last frame cut off, one line each (empty: nothing), for a display of width x height.
std::vector<std::string> cut_off(float width, float height) {
  ImGuiContext& g = *ImGui::GetCurrentContext();
  std::vector<std::string> found;
  const auto add = [&](std::string what) { found.push_back(std::move(what)); };
  for (ImGuiWindow* w : g.Windows) {
    if (!w->Active || w->Hidden) continue;
    // Its content area (ImGui may make a window taller than asked, to its minimum size: the
    // background past the display is no loss).
    const ImRect visible = w->InnerClipRect;
    if (visible.Min.x < -kSlack || visible.Min.y < -kSlack || visible.Max.x > width + kSlack ||
        visible.Max.y > height + kSlack)
      add(where(*w) + " shows content outside the display");
    // The work rectangle is the visible content area, but for the height of a window that
    // scrolls (then it spans the content): items past it are cut.
    if (w->DC.CursorMaxPos.x > w->WorkRect.Max.x + kSlack)
      add(where(*w) + ": items reach x " + std::to_string(w->DC.CursorMaxPos.x) + ", past its right edge at " +
          std::to_string(w->WorkRect.Max.x));
    if (w->DC.CursorMaxPos.y > w->WorkRect.Max.y + kSlack)
      add(where(*w) + ": items reach y " + std::to_string(w->DC.CursorMaxPos.y) + ", past its bottom at " +
          std::to_string(w->WorkRect.Max.y) + " and it does not scroll");
  }
  for (int n = 0; n < g.Tables.GetMapSize(); ++n) {
    ImGuiTable* table = g.Tables.TryGetMapData(n);
    if (table == nullptr || table->LastFrameActive != g.FrameCount) continue;
    for (int c = 0; c < table->ColumnsCount; ++c) {
      const ImGuiTableColumn& column = table->Columns[c];
      if (!column.IsEnabled) continue;
      const float widest = std::max({column.ContentMaxXFrozen, column.ContentMaxXUnfrozen, column.ContentMaxXHeadersIdeal});
      if (widest > column.WorkMaxX + kSlack)
        add(std::string("table in ") + where(*table->OuterWindow) + ": column " + std::to_string(c) + " (" +
            ImGui::TableGetColumnName(table, c) + ") needs " + std::to_string(widest - column.WorkMinX) + " px, has " +
            std::to_string(column.WorkMaxX - column.WorkMinX));
    }
  }
  for (int n = 0; n < g.TabBars.GetMapSize(); ++n) {
    ImGuiTabBar* bar = g.TabBars.TryGetMapData(n);
    if (bar == nullptr || bar->CurrFrameVisible != g.FrameCount) continue;
    for (const ImGuiTabItem& tab : bar->Tabs)
      if (tab.Width + kSlack < tab.ContentWidth)
        add(std::string("tab \"") + bar->GetTabName(&tab) + "\" shrunk to " + std::to_string(tab.Width) + " of " +
            std::to_string(tab.ContentWidth) + " px");
  }
  return found;
}

std::string lines(const std::vector<std::string>& all) {
  std::string out;
  for (const std::string& line : all) out += "\n  " + line;
  return out;
}

// The states whose panels are widest: the paper's method, the error budget (its row in the
// results), the comparison of every method, weights of the user's own ("custom").
enum class Panels { Isodata, Budget, Comparison, CustomWeights };

class ViewerLayout : public ::testing::TestWithParam<std::pair<int, int>> {
 protected:
  void show(Panels panels, int width, int height) {
    ASSERT_TRUE(clip_0101());
    driver.reset();  // one ImGui context at a time
    state = std::make_unique<kv::ViewerState>(kv::load_clip_file, kv::library_extractor());
    state->set_clip(clip_0101());
    state->playback().seek(2750);  // the widest frame counter: four digits over four
    ui = std::make_unique<kv::UiState>();
    ui->prefs.path_field = kClip0101;
    if (panels == Panels::Budget) state->set_error_budget(2.0, false);
    if (panels == Panels::Comparison) {
      state->compare_methods();
      ui->requests.select_analysis_tab = 1;
    }
    if (panels == Panels::CustomWeights) state->set_joint_weight(2, 0.5);
    driver = std::make_unique<UiDriver>(*state, *ui, width, height);
    for (int i = 0; i < 3; ++i) driver->frame();  // tables and tabs measure on their first frames
  }

  std::unique_ptr<kv::ViewerState> state;
  std::unique_ptr<kv::UiState> ui;
  std::unique_ptr<UiDriver> driver;
};

}  // namespace

TEST_P(ViewerLayout, NothingIsCutOff) {
  const auto [width, height] = GetParam();
  for (const Panels panels : {Panels::Isodata, Panels::Budget, Panels::Comparison, Panels::CustomWeights}) {
    show(panels, width, height);
    EXPECT_EQ(lines(cut_off(static_cast<float>(width), static_cast<float>(height))), "")
        << width << "x" << height << ", panels " << static_cast<int>(panels);
  }
}

INSTANTIATE_TEST_SUITE_P(FromALaptopUp, ViewerLayout,
                         ::testing::Values(std::pair{1024, 600}, std::pair{1100, 640}, std::pair{1200, 700},
                                           std::pair{1279, 720}, std::pair{1280, 720}, std::pair{1366, 768},
                                           std::pair{1920, 1080}),
                         [](const ::testing::TestParamInfo<std::pair<int, int>>& size) {
                           return std::to_string(size.param.first) + "x" + std::to_string(size.param.second);
                         });

// A weight change turns the presets' row to "custom": the list of sliders stays where it was (it
// must not move under the mouse that drags one).
TEST_P(ViewerLayout, AWeightChangeMovesNoSlider) {
  const auto [width, height] = GetParam();
  show(Panels::Isodata, width, height);
  const auto list_top = [] {
    ImGuiWindow* panel = ImGui::FindWindowByName("Joint weights (Eq. 1)");
    return panel != nullptr && !panel->DC.ChildWindows.empty() ? panel->DC.ChildWindows.front()->Pos.y : -1.0f;
  };
  const float before = list_top();
  ASSERT_GT(before, 0.0f);
  state->set_joint_weight(2, 0.5);
  ASSERT_EQ(state->weight_preset(), kv::WeightPreset::Custom);
  driver->frame();
  EXPECT_EQ(list_top(), before);
}

// The toolbar's every control answers the mouse where ImGui put it, whole inside the toolbar's
// work rectangle (a control cut by its edge would answer up to the edge) and the display.
TEST(ViewerLayoutAt1024x600, EveryToolbarControlLiesInsideTheWindow) {
  ASSERT_TRUE(clip_0101());
  kv::ViewerState state(kv::load_clip_file, kv::library_extractor());
  state.set_clip(clip_0101());
  kv::UiState ui;
  ui.prefs.path_field = kClip0101;
  UiDriver driver(state, ui, 1024, 600);
  driver.frame();
  const ImGuiWindow* toolbar = ImGui::FindWindowByName("##toolbar");
  ASSERT_NE(toolbar, nullptr);
  const ImRect work = toolbar->WorkRect;
  for (const char* control : {"##path", "Open", "|<", "##back", "Play", "##fwd", ">|", "##speed", "Loop",
                              "Export keys", "##export", "Screenshot"}) {
    const auto found = driver.find(UiDriver::id_of("##toolbar", control), UiDriver::rect_of("##toolbar"));
    ASSERT_TRUE(found) << control << " does not answer the mouse in the toolbar";
    EXPECT_GE(found->Min.x, work.Min.x - kSlack) << control;
    EXPECT_GE(found->Min.y, work.Min.y - kSlack) << control;
    EXPECT_LE(found->Max.x, work.Max.x + kSlack) << control << " is cut by the toolbar's right edge";
    EXPECT_LE(found->Max.y, work.Max.y + kSlack) << control << " is cut by the toolbar's bottom";
    EXPECT_LE(found->Max.x, 1024.0f) << control;
    EXPECT_LE(found->Max.y, 600.0f) << control;
  }
}
