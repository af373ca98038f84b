// `keyscope compare --plot`: the chart drawing on known data against a golden, and the
// command's picture on a CMU clip: written, of the asked size, a curve of every method's colour.
#include <gtest/gtest.h>

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "cli_run.hpp"
#include "golden.hpp"
#include "keyscope/render/image.hpp"
#include "plot.hpp"

namespace {

using keyscope::render::Image;
using keyscope::render::Tolerance;
using keyscope::test::cmu;
using keyscope::test::run_keyscope;

// The chart font draw_charts loads when it is there (KEYSCOPE_PLOT_FONT, app/CMakeLists.txt).
#ifdef KEYSCOPE_PLOT_FONT
const char* const kPlotFont = KEYSCOPE_PLOT_FONT;
#else
const char* const kPlotFont = "";
#endif

// Pixels within `slack` of an RGB colour.
int pixels_of(const Image& image, int r, int g, int b, int slack = 12) {
  int count = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const auto* p = image.pixel(x, y);
      count += std::abs(p[0] - r) <= slack && std::abs(p[1] - g) <= slack && std::abs(p[2] - b) <= slack;
    }
  return count;
}

double non_white_fraction(const Image& image) {
  return 1.0 - static_cast<double>(pixels_of(image, 255, 255, 255, 3)) / (static_cast<double>(image.width) * image.height);
}

keyscope::plot::Chart known_chart(bool log_y) {
  keyscope::plot::Chart chart{log_y ? "Log axis" : "Linear axis", "key-frames", log_y ? "cm, log scale" : "E", log_y,
                              !log_y, {}};
  keyscope::plot::Series down{"falling", {}, {}}, flat{"flat", {}, {}};
  for (int i = 0; i < 10; ++i) {
    down.x.push_back(10.0 * (i + 1));
    down.y.push_back(100.0 / (i + 1));
    flat.x.push_back(10.0 * (i + 1));
    flat.y.push_back(5.0);
  }
  chart.series = {down, flat, {"one point", {55.0}, {20.0}}};
  return chart;
}

// Where a chart of draw_charts puts the point (x, y): its frame (plot.cpp: 4.5 lines in from the
// left, 2.6 down from the top, 1 in from the right, 3 up from the bottom, a line being the text
// font's size) spans the data's range padded by 3% in x and 6% in y (log10 of y on a log axis).
struct ChartMapping {
  float left, top, right, bottom;
  double x0, x1, y0, y1;
  bool log_y;
  ImVec2 at(double x, double y) const {
    const double ya = log_y ? std::log10(y) : y;
    return ImVec2(left + static_cast<float>((x - x0) / (x1 - x0)) * (right - left),
                  bottom - static_cast<float>((ya - y0) / (y1 - y0)) * (bottom - top));
  }
};

ChartMapping mapping_of(const keyscope::plot::Chart& chart, float cell_x, float cell_width, float height, float line) {
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (const keyscope::plot::Series& s : chart.series)
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      const double y = chart.log_y ? std::log10(s.y[i]) : s.y[i];
      x0 = std::min(x0, s.x[i]), x1 = std::max(x1, s.x[i]), y0 = std::min(y0, y), y1 = std::max(y1, y);
    }
  const double x_pad = 0.03 * (x1 - x0), y_pad = 0.06 * (y1 - y0);
  return {cell_x + 4.5f * line, 2.6f * line, cell_x + cell_width - line, height - 3.0f * line,
          x0 - x_pad, x1 + x_pad, y0 - y_pad, y1 + y_pad, chart.log_y};
}

// Whether the pixel under `at` has the colour (a marker covers it whole: a disc of radius 3, a
// diamond of 6).
::testing::AssertionResult marker_at(const Image& image, ImVec2 at, const int (&rgb)[3]) {
  const int x = static_cast<int>(std::floor(at.x)), y = static_cast<int>(std::floor(at.y));
  if (x < 0 || y < 0 || x >= image.width || y >= image.height)
    return ::testing::AssertionFailure() << "(" << x << ", " << y << ") is outside the picture";
  const auto* p = image.pixel(x, y);
  for (int c = 0; c < 3; ++c)
    if (std::abs(p[c] - rgb[c]) > 12)
      return ::testing::AssertionFailure() << "pixel (" << x << ", " << y << ") is " << int(p[0]) << "," << int(p[1])
                                           << "," << int(p[2]) << ", not " << rgb[0] << "," << rgb[1] << "," << rgb[2];
  return ::testing::AssertionSuccess();
}

TEST(ScreenshotComparePlot, KnownSeriesMatchTheGolden) {
  const std::vector<keyscope::plot::Chart> charts{known_chart(false), known_chart(true)};
  const Image image = keyscope::plot::draw_charts(charts, 800, 360);
  ASSERT_EQ(image.width, 800);
  ASSERT_EQ(image.height, 360);
  // Series 0 dark grey, 1 blue, 2 orange (the palette of plot.cpp).
  EXPECT_GT(pixels_of(image, 40, 40, 40), 400);
  EXPECT_GT(pixels_of(image, 31, 119, 180), 400);
  EXPECT_GT(pixels_of(image, 255, 127, 14), 40);
  // Every point of every series at the pixel its value maps to, on both axes' kinds: a moved
  // point fails here whatever the golden's tolerance lets through.
  const int palette[][3] = {{40, 40, 40}, {31, 119, 180}, {255, 127, 14}};
  const float line = std::filesystem::exists(kPlotFont) ? 15.0f : 13.0f;  // DejaVu Sans 15, else ImGui's 13
  int points = 0;
  for (std::size_t c = 0; c < charts.size(); ++c) {
    const ChartMapping map = mapping_of(charts[c], 400.0f * static_cast<float>(c), 400.0f, 360.0f, line);
    for (std::size_t s = 0; s < charts[c].series.size(); ++s)
      for (std::size_t i = 0; i < charts[c].series[s].x.size(); ++i, ++points)
        EXPECT_TRUE(marker_at(image, map.at(charts[c].series[s].x[i], charts[c].series[s].y[i]), palette[s]))
            << charts[c].title << ", " << charts[c].series[s].name << " point " << i;
  }
  EXPECT_EQ(points, 2 * 21);
  EXPECT_MATCHES_GOLDEN(image, "compare_plot_known_series", (Tolerance{24, 0.002}));
}

TEST(ScreenshotComparePlot, CompareWritesThePictureOfEveryMethod) {
  const auto path = std::filesystem::temp_directory_path() / "keyscope_compare_plot_01_01.png";
  std::filesystem::remove(path);
  const auto run = run_keyscope("compare " + cmu("01_01.bvh") + " --plot " + path.string() + " --plot-size 1200x450", false);
  ASSERT_EQ(run.code, 0) << run.out;
  EXPECT_NE(run.out.find("plot: "), std::string::npos);
  const Image image = keyscope::render::read_png(path);
  EXPECT_EQ(image.width, 1200);
  EXPECT_EQ(image.height, 450);
  const double ink = non_white_fraction(image);
  EXPECT_GT(ink, 0.03);
  EXPECT_LT(ink, 0.5);
  // optimal (dark grey), then uniform, saliency, minimax, simplify, kmeans, isodata's point.
  const int palette[][3] = {{40, 40, 40}, {31, 119, 180}, {255, 127, 14}, {44, 160, 44},
                            {214, 39, 40}, {148, 103, 189}, {140, 86, 75}};
  for (const auto& c : palette) EXPECT_GT(pixels_of(image, c[0], c[1], c[2]), 30) << c[0] << "," << c[1] << "," << c[2];
  // 0.2% of the pixels (1,080 of 1200x450) may be off by more than 32: a curve drawn elsewhere
  // moves more. Measured: the same picture as the golden, bit for bit, in 5 runs (3 of them
  // beside other builds).
  EXPECT_MATCHES_GOLDEN(image, "compare_plot_01_01", (Tolerance{32, 0.002}));
}

TEST(ScreenshotComparePlot, BadPlotSizeExitsTwo) {
  const auto path = std::filesystem::temp_directory_path() / "keyscope_compare_plot_bad.png";
  for (const char* size : {"12x400", "800", "800x", "x400", "800x400x2", "9000x400", "-800x400"})
    EXPECT_EQ(run_keyscope("compare " + cmu("01_01.bvh") + " --plot " + path.string() + " --plot-size " + size, false).code, 2)
        << size;
  EXPECT_FALSE(std::filesystem::exists(path));
}

}  // namespace
