#include "keyscope/render/image.hpp"

#include <stb_image.h>
#include <stb_image_write.h>

#include <algorithm>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <memory>
#include <string_view>

#include "keyscope/io/atomic_file.hpp"

namespace keyscope::render {

namespace {
void append_bytes(void* context, void* data, int size) {
  auto* out = static_cast<std::vector<std::uint8_t>*>(context);
  const auto* bytes = static_cast<const std::uint8_t*>(data);
  out->insert(out->end(), bytes, bytes + size);
}
}  // namespace

std::vector<std::uint8_t> encode_png(const Image& image) {
  if (image.empty() || image.rgba.size() != static_cast<std::size_t>(image.width) * image.height * 4) {
    throw ImageError("encode_png: the image is empty or its buffer does not match " +
                     std::to_string(image.width) + "x" + std::to_string(image.height));
  }
  std::vector<std::uint8_t> png;
  if (stbi_write_png_to_func(append_bytes, &png, image.width, image.height, 4, image.rgba.data(),
                             image.width * 4) == 0) {
    throw ImageError("encode_png: stb_image_write failed");
  }
  return png;
}

void write_png(const std::filesystem::path& path, const Image& image) {
  const std::vector<std::uint8_t> png = encode_png(image);
  try {
    const std::filesystem::path parent = path.parent_path();
    if (!parent.empty()) std::filesystem::create_directories(parent);
    io::write_file_atomic(path, std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
  } catch (const std::exception& error) {
    throw ImageError(path.string() + ": cannot write the PNG: " + error.what());
  }
}

Image read_png(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ImageError(path.string() + ": cannot open the file");
  const std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (bytes.empty()) throw ImageError(path.string() + ": the file is empty (a PNG was expected)");
  if (bytes.size() > static_cast<std::size_t>(INT32_MAX)) throw ImageError(path.string() + ": the file is too large");
  int width = 0;
  int height = 0;
  int channels = 0;
  std::unique_ptr<stbi_uc, void (*)(void*)> pixels(
      stbi_load_from_memory(bytes.data(), static_cast<int>(bytes.size()), &width, &height, &channels, 4),
      stbi_image_free);
  if (!pixels) {
    throw ImageError(path.string() + ": not a readable PNG (" + stbi_failure_reason() + ")");
  }
  Image image(width, height);
  std::copy_n(pixels.get(), image.rgba.size(), image.rgba.begin());
  return image;
}

}  // namespace keyscope::render
