#include "keyscope/render/image_compare.hpp"

#include <algorithm>
#include <cstdlib>
#include <sstream>

namespace keyscope::render {

ImageComparison compare_images(const Image& actual, const Image& expected, const Tolerance& tolerance) {
  ImageComparison result;
  result.same_size = actual.width == expected.width && actual.height == expected.height &&
                     actual.rgba.size() == expected.rgba.size();
  if (!result.same_size) {
    std::ostringstream text;
    text << "size differs: actual " << actual.width << "x" << actual.height << ", expected " << expected.width << "x"
         << expected.height;
    result.summary = text.str();
    return result;
  }
  result.pixel_count = static_cast<std::size_t>(actual.width) * actual.height;
  result.diff = Image(actual.width, actual.height);
  const int threshold = std::clamp(tolerance.max_channel_difference, 0, 255);
  for (std::size_t i = 0; i < result.pixel_count; ++i) {
    const std::uint8_t* a = actual.rgba.data() + i * 4;
    const std::uint8_t* e = expected.rgba.data() + i * 4;
    int largest = 0;
    for (int c = 0; c < 4; ++c) largest = std::max(largest, std::abs(int{a[c]} - int{e[c]}));
    result.largest_difference = std::max(result.largest_difference, largest);
    std::uint8_t* d = result.diff.rgba.data() + i * 4;
    if (largest > threshold) {
      ++result.pixels_over;
      d[0] = static_cast<std::uint8_t>(std::min(255, 128 + largest));
      d[1] = 0;
      d[2] = 0;
    } else {
      // The expected picture as a dim grey background, so the red stands out.
      const auto grey = static_cast<std::uint8_t>((int{e[0]} * 3 + int{e[1]} * 6 + int{e[2]}) / 30 + 20);
      d[0] = d[1] = d[2] = grey;
    }
    d[3] = 255;
  }
  result.fraction_over =
      result.pixel_count == 0 ? 0.0 : static_cast<double>(result.pixels_over) / static_cast<double>(result.pixel_count);
  result.passed = result.fraction_over <= tolerance.max_fraction_over;
  std::ostringstream text;
  text << (result.passed ? "passed" : "differs") << ": " << result.pixels_over << " of " << result.pixel_count
       << " pixels (" << result.fraction_over * 100.0 << "%) differ by more than " << threshold << " (allowed "
       << tolerance.max_fraction_over * 100.0 << "%), largest channel difference " << result.largest_difference;
  result.summary = text.str();
  return result;
}

}  // namespace keyscope::render
