#pragma once
// Comparing a rendered picture with a golden one, within a tolerance chosen per test.
#include <cstddef>
#include <string>

#include "keyscope/render/image.hpp"

namespace keyscope::render {

struct Tolerance {
  // A pixel differs when any of its R, G, B, A differs by more than this (0..255).
  int max_channel_difference = 0;
  // The comparison passes when at most this fraction (0..1) of the pixels differ.
  double max_fraction_over = 0.0;
};

struct ImageComparison {
  bool same_size = false;
  int largest_difference = 0;       // over all pixels and channels
  std::size_t pixels_over = 0;      // pixels differing by more than max_channel_difference
  std::size_t pixel_count = 0;
  double fraction_over = 0.0;
  bool passed = false;
  // Where the pictures differ: the expected picture dimmed to grey, differing pixels in red
  // (brighter for larger differences). Empty when the sizes differ.
  Image diff;
  // One line: "passed" or what failed, with the numbers.
  std::string summary;
};

// Compares actual with expected. Pictures of different sizes never pass.
ImageComparison compare_images(const Image& actual, const Image& expected, const Tolerance& tolerance);

}  // namespace keyscope::render
