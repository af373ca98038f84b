// PNG writing (atomic) and reading.
#include <gtest/gtest.h>

#include <fstream>

#include "keyscope/render/image.hpp"

namespace keyscope::render {
namespace {

std::filesystem::path scratch_dir(const std::string& name) {
  const auto dir = std::filesystem::path(KEYSCOPE_BINARY_DIR) / "test_scratch" / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

Image gradient(int w, int h) {
  Image image(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = image.pixel(x, y);
      p[0] = static_cast<std::uint8_t>(x * 255 / (w - 1));
      p[1] = static_cast<std::uint8_t>(y * 255 / (h - 1));
      p[2] = static_cast<std::uint8_t>((x + y) % 256);
      p[3] = static_cast<std::uint8_t>(255 - x);
    }
  }
  return image;
}

TEST(Png, RoundTripsExactly) {
  const auto dir = scratch_dir("png_round_trip");
  const Image image = gradient(33, 17);
  write_png(dir / "nested" / "picture.png", image);  // makes the folder
  const Image back = read_png(dir / "nested" / "picture.png");
  EXPECT_EQ(back.width, 33);
  EXPECT_EQ(back.height, 17);
  EXPECT_EQ(back.rgba, image.rgba);
}

TEST(Png, WriteLeavesNoTemporaryFiles) {
  const auto dir = scratch_dir("png_atomic");
  write_png(dir / "a.png", gradient(8, 8));
  write_png(dir / "a.png", gradient(16, 8));  // replaces
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    ++files;
    EXPECT_EQ(entry.path().filename(), "a.png");
  }
  EXPECT_EQ(files, 1);
  EXPECT_EQ(read_png(dir / "a.png").width, 16);
}

TEST(Png, WriteIntoAFileInsteadOfAFolderFailsAndKeepsTheOldPicture) {
  const auto dir = scratch_dir("png_fail");
  { std::ofstream(dir / "file") << "x"; }
  EXPECT_THROW(write_png(dir / "file" / "a.png", gradient(4, 4)), ImageError);
  write_png(dir / "keep.png", gradient(4, 4));
  Image bad;  // empty: refused before anything is written
  EXPECT_THROW(write_png(dir / "keep.png", bad), ImageError);
  EXPECT_EQ(read_png(dir / "keep.png").width, 4);
}

TEST(Png, ReadErrorsNameTheFile) {
  const auto dir = scratch_dir("png_read");
  try {
    read_png(dir / "missing.png");
    FAIL();
  } catch (const ImageError& error) {
    EXPECT_NE(std::string(error.what()).find("missing.png"), std::string::npos);
  }
  { std::ofstream(dir / "text.png") << "not a png at all"; }
  try {
    read_png(dir / "text.png");
    FAIL();
  } catch (const ImageError& error) {
    EXPECT_NE(std::string(error.what()).find("text.png"), std::string::npos);
    EXPECT_NE(std::string(error.what()).find("not a readable PNG"), std::string::npos);
  }
  { std::ofstream(dir / "empty.png"); }
  EXPECT_THROW(read_png(dir / "empty.png"), ImageError);
}

TEST(Png, TruncatedFileIsAnError) {
  const auto dir = scratch_dir("png_truncated");
  const auto bytes = encode_png(gradient(64, 64));
  {
    std::ofstream out(dir / "cut.png", std::ios::binary);
    out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size() / 2));
  }
  EXPECT_THROW(read_png(dir / "cut.png"), ImageError);
}

}  // namespace
}  // namespace keyscope::render
