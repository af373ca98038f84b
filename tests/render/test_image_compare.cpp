// The image comparison: tolerance = the largest channel difference allowed and the fraction of
// pixels allowed to exceed it; a diff picture marks where the pictures differ.
#include <gtest/gtest.h>

#include "keyscope/render/image_compare.hpp"

namespace keyscope::render {
namespace {

Image filled(int w, int h, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  Image image(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = image.pixel(x, y);
      p[0] = r;
      p[1] = g;
      p[2] = b;
      p[3] = 255;
    }
  }
  return image;
}

TEST(ImageCompare, IdenticalPicturesPassWithZeroTolerance) {
  const Image a = filled(10, 10, 10, 20, 30);
  const ImageComparison result = compare_images(a, a, {0, 0.0});
  EXPECT_TRUE(result.passed);
  EXPECT_EQ(result.largest_difference, 0);
  EXPECT_EQ(result.pixels_over, 0u);
  EXPECT_EQ(result.pixel_count, 100u);
}

TEST(ImageCompare, DifferencesWithinTheChannelToleranceDoNotCount) {
  const Image a = filled(10, 10, 100, 100, 100);
  const Image b = filled(10, 10, 104, 97, 100);
  EXPECT_TRUE(compare_images(a, b, {4, 0.0}).passed);
  const ImageComparison strict = compare_images(a, b, {3, 0.0});
  EXPECT_FALSE(strict.passed);
  EXPECT_EQ(strict.largest_difference, 4);
  EXPECT_EQ(strict.pixels_over, 100u);
}

TEST(ImageCompare, TheFractionOfDifferingPixelsDecides) {
  const Image a = filled(10, 10, 0, 0, 0);
  Image b = a;
  for (int x = 0; x < 5; ++x) b.pixel(x, 0)[1] = 200;  // 5 of 100 pixels
  const ImageComparison result = compare_images(b, a, {10, 0.05});
  EXPECT_TRUE(result.passed) << result.summary;
  EXPECT_EQ(result.pixels_over, 5u);
  EXPECT_DOUBLE_EQ(result.fraction_over, 0.05);
  EXPECT_EQ(result.largest_difference, 200);
  EXPECT_FALSE(compare_images(b, a, {10, 0.04}).passed);
}

TEST(ImageCompare, AlphaCounts) {
  const Image a = filled(4, 4, 0, 0, 0);
  Image b = a;
  b.pixel(1, 1)[3] = 0;
  EXPECT_EQ(compare_images(b, a, {0, 0.0}).pixels_over, 1u);
}

TEST(ImageCompare, DiffMarksDifferingPixelsRed) {
  const Image a = filled(8, 8, 50, 50, 50);
  Image b = a;
  b.pixel(3, 4)[0] = 250;
  const ImageComparison result = compare_images(b, a, {0, 0.0});
  ASSERT_EQ(result.diff.width, 8);
  const std::uint8_t* marked = result.diff.pixel(3, 4);
  EXPECT_GE(marked[0], 200);
  EXPECT_EQ(marked[1], 0);
  const std::uint8_t* same = result.diff.pixel(0, 0);
  EXPECT_EQ(same[0], same[1]);  // grey
  EXPECT_NE(result.summary.find("1 of 64"), std::string::npos) << result.summary;
}

TEST(ImageCompare, DifferentSizesNeverPass) {
  const ImageComparison result = compare_images(filled(4, 4, 0, 0, 0), filled(4, 5, 0, 0, 0), {255, 1.0});
  EXPECT_FALSE(result.passed);
  EXPECT_FALSE(result.same_size);
  EXPECT_NE(result.summary.find("4x4"), std::string::npos);
  EXPECT_NE(result.summary.find("4x5"), std::string::npos);
}

}  // namespace
}  // namespace keyscope::render
