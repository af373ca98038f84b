#pragma once
// Screenshot tests against golden PNGs in tests/golden/ (for render and app tests alike).
//
//   EXPECT_MATCHES_GOLDEN(image, "skeleton_walk_frame0", (Tolerance{16, 0.002}));
//
// Every call writes the picture to <build>/screenshots/<name>.png. A missing golden fails and
// says how to make it; a mismatch fails and writes <build>/screenshots/<name>.diff.png.
// Refresh the goldens on purpose (then look at them and commit them):
//   KEYSCOPE_UPDATE_GOLDENS=1 ctest --test-dir build -R Screenshot     (or scripts/update-goldens.sh)
// Name screenshot test suites Screenshot* so that -R Screenshot finds them.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "keyscope/render/image.hpp"
#include "keyscope/render/image_compare.hpp"

namespace keyscope::test {

// tests/golden/ of the source tree.
std::filesystem::path golden_dir();
// <build>/screenshots/.
std::filesystem::path screenshot_dir();
// True when KEYSCOPE_UPDATE_GOLDENS is set to something other than "" or "0".
bool updating_goldens();

// Compares image with golden_dir/name.png (name: letters, digits, '_', '-'), writing the
// picture and on failure the diff into output_dir. In update mode, writes the golden instead.
::testing::AssertionResult matches_golden_in(const std::filesystem::path& golden_folder,
                                             const std::filesystem::path& output_dir,
                                             const render::Image& image, const std::string& name,
                                             const render::Tolerance& tolerance, bool update);

inline ::testing::AssertionResult matches_golden(const render::Image& image, const std::string& name,
                                                 const render::Tolerance& tolerance) {
  return matches_golden_in(golden_dir(), screenshot_dir(), image, name, tolerance, updating_goldens());
}

}  // namespace keyscope::test

#define EXPECT_MATCHES_GOLDEN(image, name, tolerance) \
  EXPECT_TRUE(::keyscope::test::matches_golden((image), (name), (tolerance)))
#define ASSERT_MATCHES_GOLDEN(image, name, tolerance) \
  ASSERT_TRUE(::keyscope::test::matches_golden((image), (name), (tolerance)))
