#pragma once
// An RGBA8 picture in memory (top row first, as PNG stores it) and its PNG reading and writing.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace keyscope::render {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;  // width * height * 4 bytes, row 0 is the top row

  Image() = default;
  Image(int w, int h) : width(w), height(h), rgba(static_cast<std::size_t>(w) * h * 4, 0) {}

  bool empty() const { return width <= 0 || height <= 0; }
  std::uint8_t* pixel(int x, int y) { return rgba.data() + (static_cast<std::size_t>(y) * width + x) * 4; }
  const std::uint8_t* pixel(int x, int y) const {
    return rgba.data() + (static_cast<std::size_t>(y) * width + x) * 4;
  }
};

// A PNG that cannot be read or written: the message names the file and the reason.
class ImageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Writes a PNG atomically (a temporary file in the same folder, then a rename): a crash never
// leaves a half-written picture. Creates the parent folder. Throws ImageError.
void write_png(const std::filesystem::path& path, const Image& image);

// Reads any PNG as RGBA8. Throws ImageError naming the file and what is wrong with it.
Image read_png(const std::filesystem::path& path);

// The PNG bytes of an image (what write_png writes).
std::vector<std::uint8_t> encode_png(const Image& image);

}  // namespace keyscope::render
