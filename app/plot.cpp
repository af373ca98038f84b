#include "plot.hpp"

#include <imgui.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "keyscope/render/gl.hpp"
#include "keyscope/render/imgui_backend.hpp"
#include "keyscope/render/offscreen_context.hpp"

namespace keyscope::plot {
namespace {

// Tableau's ten colours, which stay apart for most colour vision; series 0 dark grey.
constexpr ImU32 kPalette[] = {
    IM_COL32(40, 40, 40, 255),   IM_COL32(31, 119, 180, 255), IM_COL32(255, 127, 14, 255),
    IM_COL32(44, 160, 44, 255),  IM_COL32(214, 39, 40, 255),  IM_COL32(148, 103, 189, 255),
    IM_COL32(140, 86, 75, 255),  IM_COL32(227, 119, 194, 255), IM_COL32(188, 189, 34, 255),
    IM_COL32(23, 190, 207, 255),
};
constexpr ImU32 kInk = IM_COL32(30, 30, 30, 255);
constexpr ImU32 kGrid = IM_COL32(225, 225, 225, 255);
constexpr ImU32 kMuted = IM_COL32(90, 90, 90, 255);

ImU32 colour_of(std::size_t series) { return kPalette[series % (sizeof kPalette / sizeof kPalette[0])]; }

struct Fonts {
  ImFont* text = nullptr;
  ImFont* title = nullptr;
};

// DejaVu Sans (Debian's fonts-dejavu-core, scripts/packages.txt) when present, else ImGui's
// built-in bitmap font.
Fonts load_fonts(ImGuiIO& io) {
  Fonts fonts;
#ifdef KEYSCOPE_PLOT_FONT
  if (std::filesystem::exists(KEYSCOPE_PLOT_FONT)) {
    fonts.text = io.Fonts->AddFontFromFileTTF(KEYSCOPE_PLOT_FONT, 15.0f);
    fonts.title = io.Fonts->AddFontFromFileTTF(KEYSCOPE_PLOT_FONT, 18.0f);
  }
#endif
  if (fonts.text == nullptr || fonts.title == nullptr) {
    io.Fonts->Clear();
    fonts.text = io.Fonts->AddFontDefault();
    fonts.title = fonts.text;
  }
  return fonts;
}

// Tick values for [low, high]: steps of 1, 2 or 5 times a power of ten, about `target` of them.
std::vector<double> linear_ticks(double low, double high, int target) {
  const double raw = (high - low) / std::max(1, target);
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  double step = power;
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * power >= raw) {
      step = m * power;
      break;
    }
  std::vector<double> ticks;
  for (double v = std::ceil(low / step - 1e-9) * step; v <= high + 1e-9 * step; v += step)
    ticks.push_back(std::abs(v) < 1e-12 * step ? 0.0 : v);
  return ticks;
}

// Decades; with 2 and 5 between them when the range spans fewer than 2.5 decades.
std::vector<double> log_ticks(double low, double high) {
  std::vector<double> ticks;
  const int first = static_cast<int>(std::floor(std::log10(low)));
  const int last = static_cast<int>(std::ceil(std::log10(high)));
  const bool fine = std::log10(high / low) < 2.5;
  for (int e = first; e <= last; ++e)
    for (double m : fine ? std::vector<double>{1, 2, 5} : std::vector<double>{1}) {
      const double v = m * std::pow(10.0, e);
      if (v >= low * (1 - 1e-9) && v <= high * (1 + 1e-9)) ticks.push_back(v);
    }
  return ticks;
}

std::string tick_label(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", v);
  return buffer;
}

ImVec2 text_size(const ImFont* font, const std::string& text) {
  return font->CalcTextSizeA(font->FontSize, FLT_MAX, 0.0f, text.c_str());
}

void draw_text(ImDrawList* list, const ImFont* font, ImVec2 at, ImU32 colour, const std::string& text) {
  list->AddText(font, font->FontSize, ImVec2(std::round(at.x), std::round(at.y)), colour, text.c_str());
}

void draw_marker(ImDrawList* list, ImVec2 at, ImU32 colour, bool alone) {
  if (alone) {  // a diamond, larger: a point of its own, not on a curve
    const float r = 6.0f;
    list->AddQuadFilled(ImVec2(at.x, at.y - r), ImVec2(at.x + r, at.y), ImVec2(at.x, at.y + r), ImVec2(at.x - r, at.y),
                        colour);
  } else {
    list->AddCircleFilled(at, 3.0f, colour, 12);
  }
}

bool usable(double x, double y, bool log_y) { return std::isfinite(x) && std::isfinite(y) && (!log_y || y > 0.0); }

void draw_chart(ImDrawList* list, const Fonts& fonts, const Chart& chart, ImVec2 origin, ImVec2 size) {
  // The data's range, padded a little so no point sits on the frame.
  double x0 = DBL_MAX, x1 = -DBL_MAX, y0 = DBL_MAX, y1 = -DBL_MAX;
  for (const Series& s : chart.series)
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (!usable(s.x[i], s.y[i], chart.log_y)) continue;
      const double y = chart.log_y ? std::log10(s.y[i]) : s.y[i];
      x0 = std::min(x0, s.x[i]);
      x1 = std::max(x1, s.x[i]);
      y0 = std::min(y0, y);
      y1 = std::max(y1, y);
    }
  if (x0 > x1) x0 = 0, x1 = 1, y0 = 0, y1 = 1;  // nothing to draw: an empty frame
  if (x1 - x0 < 1e-12) x0 -= 1, x1 += 1;
  if (y1 - y0 < 1e-12) y0 -= 0.5, y1 += 0.5;
  const double x_pad = 0.03 * (x1 - x0), y_pad = 0.06 * (y1 - y0);
  x0 -= x_pad, x1 += x_pad, y0 -= y_pad, y1 += y_pad;

  const float line = fonts.text->FontSize;
  const ImVec2 frame_min(origin.x + 4.5f * line, origin.y + 2.6f * line);
  const ImVec2 frame_max(origin.x + size.x - 1.0f * line, origin.y + size.y - 3.0f * line);
  const auto px = [&](double x) {
    return frame_min.x + static_cast<float>((x - x0) / (x1 - x0)) * (frame_max.x - frame_min.x);
  };
  const auto py = [&](double y_axis) {  // y in axis units (log10 on a log axis)
    return frame_max.y - static_cast<float>((y_axis - y0) / (y1 - y0)) * (frame_max.y - frame_min.y);
  };

  // Title and the y label above the frame, the x label under it.
  draw_text(list, fonts.title, ImVec2(frame_min.x, origin.y + 0.2f * line), kInk, chart.title);
  draw_text(list, fonts.text, ImVec2(frame_min.x, origin.y + 1.45f * line), kMuted, chart.y_label);
  const ImVec2 x_label = text_size(fonts.text, chart.x_label);
  draw_text(list, fonts.text, ImVec2((frame_min.x + frame_max.x - x_label.x) / 2, frame_max.y + 1.6f * line), kMuted,
            chart.x_label);

  // Grid and ticks.
  for (double v : linear_ticks(x0, x1, 8)) {
    const float x = px(v);
    list->AddLine(ImVec2(x, frame_min.y), ImVec2(x, frame_max.y), kGrid);
    list->AddLine(ImVec2(x, frame_max.y), ImVec2(x, frame_max.y + 5), kInk);
    const std::string label = tick_label(v);
    draw_text(list, fonts.text, ImVec2(x - text_size(fonts.text, label).x / 2, frame_max.y + 6), kInk, label);
  }
  const std::vector<double> y_ticks =
      chart.log_y ? log_ticks(std::pow(10.0, y0), std::pow(10.0, y1)) : linear_ticks(y0, y1, 6);
  for (double v : y_ticks) {
    const float y = py(chart.log_y ? std::log10(v) : v);
    list->AddLine(ImVec2(frame_min.x, y), ImVec2(frame_max.x, y), kGrid);
    list->AddLine(ImVec2(frame_min.x - 5, y), ImVec2(frame_min.x, y), kInk);
    const std::string label = tick_label(v);
    const ImVec2 extent = text_size(fonts.text, label);
    draw_text(list, fonts.text, ImVec2(frame_min.x - 8 - extent.x, y - extent.y / 2), kInk, label);
  }
  list->AddRect(frame_min, frame_max, kInk);

  // The series: a polyline and its points, inside the frame.
  list->PushClipRect(frame_min, frame_max, true);
  for (std::size_t s = 0; s < chart.series.size(); ++s) {
    const Series& series = chart.series[s];
    std::vector<ImVec2> points;
    for (std::size_t i = 0; i < series.x.size() && i < series.y.size(); ++i)
      if (usable(series.x[i], series.y[i], chart.log_y))
        points.emplace_back(px(series.x[i]), py(chart.log_y ? std::log10(series.y[i]) : series.y[i]));
    const ImU32 colour = colour_of(s);
    if (points.size() > 1) list->AddPolyline(points.data(), static_cast<int>(points.size()), colour, 0, s == 0 ? 2.5f : 1.8f);
    for (const ImVec2& p : points) draw_marker(list, p, colour, series.x.size() == 1);
  }
  list->PopClipRect();

  if (!chart.legend) return;
  // Legend: top right inside the frame, on white.
  float widest = 0;
  for (const Series& s : chart.series) widest = std::max(widest, text_size(fonts.text, s.name).x);
  const float row = line * 1.25f, sample = 1.8f * line;
  const ImVec2 box_max(frame_max.x - 8, frame_min.y + 8 + row * static_cast<float>(chart.series.size()) + 8);
  const ImVec2 box_min(box_max.x - (sample + widest + 24), frame_min.y + 8);
  list->AddRectFilled(box_min, box_max, IM_COL32(255, 255, 255, 235));
  list->AddRect(box_min, box_max, kGrid);
  for (std::size_t s = 0; s < chart.series.size(); ++s) {
    const float y = box_min.y + 8 + row * (static_cast<float>(s) + 0.5f);
    const ImVec2 a(box_min.x + 8, y), b(box_min.x + 8 + sample, y);
    const ImU32 colour = colour_of(s);
    if (chart.series[s].x.size() == 1) {
      draw_marker(list, ImVec2((a.x + b.x) / 2, y), colour, true);
    } else {
      list->AddLine(a, b, colour, s == 0 ? 2.5f : 1.8f);
      draw_marker(list, ImVec2((a.x + b.x) / 2, y), colour, false);
    }
    draw_text(list, fonts.text, ImVec2(b.x + 8, y - line / 2), kInk, chart.series[s].name);
  }
}

}  // namespace

render::Image draw_charts(const std::vector<Chart>& charts, int width, int height) {
  render::OffscreenContext context(width, height);
  IMGUI_CHECKVERSION();
  ImGuiContext* previous = ImGui::GetCurrentContext();
  ImGuiContext* imgui = ImGui::CreateContext();
  ImGui::SetCurrentContext(imgui);
  render::Image picture;
  try {
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;
    io.LogFilename = nullptr;
    io.DisplaySize = ImVec2(static_cast<float>(width), static_cast<float>(height));
    io.DeltaTime = 1.0f / 60.0f;
    const Fonts fonts = load_fonts(io);
    render::init_imgui_renderer();
    ImGui_ImplOpenGL3_NewFrame();
    ImGui::NewFrame();
    ImDrawList* list = ImGui::GetBackgroundDrawList();
    const float cell = static_cast<float>(width) / static_cast<float>(std::max<std::size_t>(1, charts.size()));
    for (std::size_t c = 0; c < charts.size(); ++c)
      draw_chart(list, fonts, charts[c], ImVec2(cell * static_cast<float>(c), 0.0f),
                 ImVec2(cell, static_cast<float>(height)));
    ImGui::Render();
    glViewport(0, 0, width, height);
    glClearColor(1.0f, 1.0f, 1.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    picture = context.read_pixels();
    ImGui_ImplOpenGL3_Shutdown();
  } catch (...) {
    ImGui::DestroyContext(imgui);
    ImGui::SetCurrentContext(previous);
    throw;
  }
  ImGui::DestroyContext(imgui);
  ImGui::SetCurrentContext(previous);
  return picture;
}

bool parse_size(const std::string& text, int& width, int& height, int min_side) {
  const auto x = text.find_first_of("xX");
  if (x == std::string::npos || x == 0 || x + 1 >= text.size()) return false;
  for (std::size_t i = 0; i < text.size(); ++i)
    if (i != x && (text[i] < '0' || text[i] > '9')) return false;
  if (x > 5 || text.size() - x - 1 > 5) return false;
  width = std::stoi(text.substr(0, x));
  height = std::stoi(text.substr(x + 1));
  return width >= min_side && height >= min_side && width <= 8192 && height <= 8192;
}

}  // namespace keyscope::plot
