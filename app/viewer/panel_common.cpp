#include "panel_common.hpp"

namespace keyscope::viewer {

void begin_panel(const char* title, const PixelRect& r, ImGuiWindowFlags extra) {
  ImGui::SetNextWindowPos(ImVec2(r.x, r.y));
  ImGui::SetNextWindowSize(ImVec2(r.width, r.height));
  ImGui::Begin(title, nullptr, kPanelFlags | extra);
}

void add_background_around(const ImVec2& hole_min, const ImVec2& hole_max) {
  const ImVec2 pos = ImGui::GetWindowPos(), size = ImGui::GetWindowSize();
  const ImVec2 lo(pos.x, pos.y + ImGui::GetFrameHeight()), hi(pos.x + size.x, pos.y + size.y);
  ImDrawList* under = ImGui::GetBackgroundDrawList();
  const ImU32 bg = ImGui::GetColorU32(ImGuiCol_WindowBg);
  if (hole_max.x <= hole_min.x || hole_max.y <= hole_min.y) {
    under->AddRectFilled(lo, hi, bg);
    return;
  }
  under->AddRectFilled(lo, ImVec2(hi.x, hole_min.y), bg);
  under->AddRectFilled(ImVec2(lo.x, hole_max.y), hi, bg);
  under->AddRectFilled(ImVec2(lo.x, hole_min.y), ImVec2(hole_min.x, hole_max.y), bg);
  under->AddRectFilled(ImVec2(hole_max.x, hole_min.y), ImVec2(hi.x, hole_max.y), bg);
}

void draw_window_border() {
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const ImVec2 pos = ImGui::GetWindowPos(), size = ImGui::GetWindowSize();
  dl->PushClipRectFullScreen();
  dl->AddRect(pos, ImVec2(pos.x + size.x, pos.y + size.y), ImGui::GetColorU32(ImGuiCol_Border), 0.0f, 0,
              ImGui::GetStyle().WindowBorderSize);
  dl->PopClipRect();
}

void same_line_if_fits(float width) {
  const float next_x = ImGui::GetItemRectMax().x + ImGui::GetStyle().ItemSpacing.x;
  const float right = ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x;
  if (next_x + width <= right) ImGui::SameLine();
}

float small_button_width(const char* label) {
  return ImGui::CalcTextSize(label, nullptr, true).x + 2.0f * ImGui::GetStyle().FramePadding.x;
}

bool begin_table(const char* id, std::initializer_list<const char*> columns, float height) {
  constexpr ImGuiTableFlags flags = ImGuiTableFlags_ScrollY | ImGuiTableFlags_RowBg |
                                    ImGuiTableFlags_BordersInnerV | ImGuiTableFlags_SizingStretchProp;
  if (!ImGui::BeginTable(id, static_cast<int>(columns.size()), flags, ImVec2(0, height))) return false;
  ImGui::TableSetupScrollFreeze(0, 1);
  for (const char* column : columns) ImGui::TableSetupColumn(column);
  ImGui::TableHeadersRow();
  return true;
}

}  // namespace keyscope::viewer
