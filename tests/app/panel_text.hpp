#pragma once
// The text a panel of the viewer printed in the last frame, read back from ImGui's draw lists:
// every glyph quad is mapped back to its character through the font atlas (its texture
// coordinates are the glyph's own) and placed by its pen position, so a test reads what a user
// sees, text drawn straight into a draw list (the threshold curve's label) included. ui.cpp needs
// no hook for it.
//
// Why not ImGui's logging (LogToBuffer): in Dear ImGui 1.86 every End() of a window that is not a
// child window calls LogFinish(), which empties the buffer, so a log begun before draw_ui() ends
// with the toolbar, the first panel, and holds nothing.
//
// Lines run top to bottom, each left to right; the words of a line (one widget's text, a table
// cell) are joined by a single space whatever the gap between them, so a line reads like
// "E (Eq. 7) 2.6930". A glyph cut by a clip rectangle is read from the part that shows; a
// glyph clipped away whole is not there to read.
#include <imgui.h>
#include <imgui_internal.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace keyscope::test {

namespace panel_text_detail {

struct Glyph {
  float pen_x = 0, pen_y = 0, advance = 0;
  unsigned codepoint = 0;
};

inline void append_utf8(std::string& out, unsigned c) {
  if (c < 0x80) {
    out += static_cast<char>(c);
  } else if (c < 0x800) {
    out += static_cast<char>(0xC0 | (c >> 6));
    out += static_cast<char>(0x80 | (c & 0x3F));
  } else {
    out += static_cast<char>(0xE0 | (c >> 12));
    out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (c & 0x3F));
  }
}

// The glyphs of one draw list: quads whose four corners carry texture coordinates inside one
// glyph's rectangle of the atlas, in the order ImFont::RenderText writes them (top left, top
// right, bottom right, bottom left). A glyph cut by a clip rectangle keeps the part of its
// rectangle that shows (ImGui moves its corners and texture coordinates alike), which gives back
// where the whole glyph, and so the pen, was.
inline void read_glyphs(const ImDrawList& list, const ImFont& font, std::vector<Glyph>& out) {
  std::vector<const ImFontGlyph*> glyphs;
  for (const ImFontGlyph& g : font.Glyphs)
    if (g.Visible && g.U1 > g.U0 && g.V1 > g.V0) glyphs.push_back(&g);
  const ImVector<ImDrawVert>& v = list.VtxBuffer;
  for (int i = 0; i + 3 < v.Size; ++i) {
    const ImVec2 a = v[i].uv, b = v[i + 2].uv;  // the quad's texture corners
    if (!(a.x < b.x && a.y < b.y)) continue;   // a flat fill (the white pixel), a line
    if (v[i + 1].uv.x != b.x || v[i + 1].uv.y != a.y || v[i + 3].uv.x != a.x || v[i + 3].uv.y != b.y) continue;
    const ImFontGlyph* glyph = nullptr;
    for (const ImFontGlyph* g : glyphs)
      if (a.x >= g->U0 && b.x <= g->U1 && a.y >= g->V0 && b.y <= g->V1) {
        glyph = g;
        break;
      }
    if (glyph == nullptr) continue;
    const ImFontGlyph& g = *glyph;
    // The whole glyph's top left corner (scale 1: the viewer draws its font at its own size),
    // then the pen: the corner less the glyph's offset.
    const float left = v[i].pos.x - (a.x - g.U0) / (g.U1 - g.U0) * (g.X1 - g.X0);
    const float top = v[i].pos.y - (a.y - g.V0) / (g.V1 - g.V0) * (g.Y1 - g.Y0);
    out.push_back({left - g.X0, top - g.Y0, g.AdvanceX, g.Codepoint});
    i += 3;
  }
}

}  // namespace panel_text_detail

// The lines of text of the window `window_name` and of its child windows (a scrolling table, the
// weights list) in the current ImGui context's last frame; empty when there is no such window.
inline std::vector<std::string> printed_lines(const char* window_name) {
  using panel_text_detail::Glyph;
  ImGuiContext& g = *ImGui::GetCurrentContext();
  ImGuiWindow* panel = ImGui::FindWindowByName(window_name);
  if (panel == nullptr || g.IO.Fonts->Fonts.empty()) return {};
  const ImFont& font = *(g.IO.FontDefault != nullptr ? g.IO.FontDefault : g.IO.Fonts->Fonts[0]);
  std::vector<Glyph> glyphs;
  for (ImGuiWindow* window : g.Windows)
    if (window->Active && window->RootWindow == panel)
      panel_text_detail::read_glyphs(*window->DrawList, font, glyphs);
  std::sort(glyphs.begin(), glyphs.end(), [](const Glyph& a, const Glyph& b) {
    return a.pen_y != b.pen_y ? a.pen_y < b.pen_y : a.pen_x < b.pen_x;
  });
  // One line: glyphs whose pens lie within half a line of the line's first (a table's cells and
  // a widget's label share a row, a frame's text sits a few pixels lower than plain text).
  const float half_line = 0.5f * font.FontSize;
  const ImFontGlyph* space = font.FindGlyphNoFallback(' ');
  const float word_gap = 0.5f * (space != nullptr ? space->AdvanceX : font.FontSize * 0.5f);
  std::vector<std::string> lines;
  for (std::size_t begin = 0; begin < glyphs.size();) {
    std::size_t end = begin + 1;
    while (end < glyphs.size() && glyphs[end].pen_y - glyphs[begin].pen_y < half_line) ++end;
    std::sort(glyphs.begin() + static_cast<std::ptrdiff_t>(begin), glyphs.begin() + static_cast<std::ptrdiff_t>(end),
              [](const Glyph& a, const Glyph& b) { return a.pen_x < b.pen_x; });
    std::string line;
    float next_pen = glyphs[begin].pen_x;
    for (std::size_t i = begin; i < end; ++i) {
      if (i > begin && glyphs[i].pen_x - next_pen >= word_gap) line += ' ';
      panel_text_detail::append_utf8(line, glyphs[i].codepoint);
      next_pen = glyphs[i].pen_x + glyphs[i].advance;
    }
    lines.push_back(line);
    begin = end;
  }
  return lines;
}

// The first printed line that starts with `prefix`, or "" (with the prefix's words as printed:
// single spaces).
inline std::string line_starting(const std::vector<std::string>& lines, const std::string& prefix) {
  for (const std::string& line : lines)
    if (line.rfind(prefix, 0) == 0) return line;
  return "";
}

}  // namespace keyscope::test
