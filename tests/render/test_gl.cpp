// The one GL table (keyscope/render/gl.hpp): a loader that finds nothing is refused and leaves
// the table that was loaded before.
#include <gtest/gtest.h>

#include <stdexcept>

#include "keyscope/render/gl.hpp"
#include "keyscope/render/offscreen_context.hpp"

namespace keyscope::render {
namespace {

TEST(GlLoader, RejectsAGetProcAddressThatFindsNothing) {
  OffscreenContext context(8, 8);
  const auto nothing = [](const char*) -> GlProc { return nullptr; };
  EXPECT_THROW(load_gl(nothing), std::runtime_error);
  // The table of the context is still in place after a failed load.
  EXPECT_TRUE(gl_loaded());
  EXPECT_NE(gl_table.glClear_, nullptr);
}

TEST(GlLoader, TheContextsTableNamesItsVersionAndRenderer) {
  OffscreenContext context(8, 8);
  ASSERT_TRUE(gl_loaded());
  EXPECT_FALSE(gl_version_string().empty());
  EXPECT_FALSE(gl_renderer_string().empty());
  EXPECT_FALSE(gl_function_origin().empty());
}

}  // namespace
}  // namespace keyscope::render
