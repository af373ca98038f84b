// `keyscope compare --plot`: the chart drawing on known data against a golden, and the
// command's picture on a CMU clip: written, of the asked size, a curve of every method's colour.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "cli_run.hpp"
#include "golden.hpp"
#include "keyscope/render/image.hpp"
#include "plot.hpp"

namespace {

using keyscope::render::Image;
using keyscope::render::Tolerance;
using keyscope::test::cmu;
using keyscope::test::run_keyscope;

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

TEST(ScreenshotComparePlot, KnownSeriesMatchTheGolden) {
  const Image image = keyscope::plot::draw_charts({known_chart(false), known_chart(true)}, 800, 360);
  ASSERT_EQ(image.width, 800);
  ASSERT_EQ(image.height, 360);
  // Series 0 dark grey, 1 blue, 2 orange (the palette of plot.cpp).
  EXPECT_GT(pixels_of(image, 40, 40, 40), 400);
  EXPECT_GT(pixels_of(image, 31, 119, 180), 400);
  EXPECT_GT(pixels_of(image, 255, 127, 14), 40);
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
  EXPECT_MATCHES_GOLDEN(image, "compare_plot_01_01", (Tolerance{32, 0.01}));
}

TEST(ScreenshotComparePlot, BadPlotSizeExitsTwo) {
  const auto path = std::filesystem::temp_directory_path() / "keyscope_compare_plot_bad.png";
  for (const char* size : {"12x400", "800", "800x", "x400", "800x400x2", "9000x400", "-800x400"})
    EXPECT_EQ(run_keyscope("compare " + cmu("01_01.bvh") + " --plot " + path.string() + " --plot-size " + size, false).code, 2)
        << size;
  EXPECT_FALSE(std::filesystem::exists(path));
}

}  // namespace
