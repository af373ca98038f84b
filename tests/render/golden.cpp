#include "golden.hpp"

#include <cstdlib>
#include <string_view>

namespace keyscope::test {

std::filesystem::path golden_dir() { return std::filesystem::path(KEYSCOPE_SOURCE_DIR) / "tests" / "golden"; }

std::filesystem::path screenshot_dir() { return std::filesystem::path(KEYSCOPE_BINARY_DIR) / "screenshots"; }

bool updating_goldens() {
  const char* value = std::getenv("KEYSCOPE_UPDATE_GOLDENS");
  return value != nullptr && std::string_view(value) != "" && std::string_view(value) != "0";
}

namespace {
bool valid_name(const std::string& name) {
  if (name.empty()) return false;
  for (const char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
    if (!ok) return false;
  }
  return true;
}
}  // namespace

::testing::AssertionResult matches_golden_in(const std::filesystem::path& golden_folder,
                                             const std::filesystem::path& output_dir, const render::Image& image,
                                             const std::string& name, const render::Tolerance& tolerance,
                                             bool update) {
  if (!valid_name(name)) return ::testing::AssertionFailure() << "bad golden name '" << name << "'";
  if (image.empty()) return ::testing::AssertionFailure() << name << ": the picture is empty";
  const std::filesystem::path golden = golden_folder / (name + ".png");
  const std::filesystem::path actual_file = output_dir / (name + ".png");
  const std::filesystem::path diff_file = output_dir / (name + ".diff.png");
  try {
    render::write_png(actual_file, image);
    std::filesystem::remove(diff_file);
    if (update) {
      render::write_png(golden, image);
      return ::testing::AssertionSuccess() << "updated golden " << golden;
    }
    if (!std::filesystem::exists(golden)) {
      return ::testing::AssertionFailure()
             << "golden missing: " << golden.string() << " (the picture is " << actual_file.string()
             << "; look at it, then make the golden with KEYSCOPE_UPDATE_GOLDENS=1 ctest -R Screenshot)";
    }
    const render::Image expected = render::read_png(golden);
    const render::ImageComparison comparison = render::compare_images(image, expected, tolerance);
    if (comparison.passed) return ::testing::AssertionSuccess() << comparison.summary;
    if (!comparison.diff.empty()) render::write_png(diff_file, comparison.diff);
    return ::testing::AssertionFailure() << name << " does not match " << golden.string() << ": " << comparison.summary
                                         << "\n  actual: " << actual_file.string()
                                         << (comparison.diff.empty() ? "" : "\n  diff:   " + diff_file.string());
  } catch (const std::exception& error) {
    return ::testing::AssertionFailure() << name << ": " << error.what();
  }
}

}  // namespace keyscope::test
