// OffscreenContext when libOSMesa cannot be loaded (this executable's offscreen_context.cpp asks
// for a soname and a path that do not exist): a std::runtime_error that names the library and
// says why, every time, and no context.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "keyscope/render/gl.hpp"
#include "keyscope/render/offscreen_context.hpp"

namespace keyscope::render {
namespace {

std::string construction_error() {
  try {
    OffscreenContext context(16, 16);
  } catch (const std::runtime_error& error) {
    return error.what();
  }
  return {};
}

TEST(OffscreenContextWithoutOsmesa, ThrowsNamingTheLibraryAndTheReason) {
  const std::string what = construction_error();
  ASSERT_FALSE(what.empty()) << "made a context without libOSMesa";
  EXPECT_NE(what.find("OSMesa could not be loaded"), std::string::npos) << what;
  // Both tries, the soname and then the full path, each with dlerror's text.
  EXPECT_NE(what.find("libkeyscope_no_osmesa.so.0: cannot open shared object file"), std::string::npos) << what;
  EXPECT_NE(what.find("/nonexistent/libkeyscope_no_osmesa.so.0"), std::string::npos) << what;
  // The failure is kept: a second context fails the same way, and no GL was loaded.
  EXPECT_EQ(construction_error(), what);
  EXPECT_FALSE(gl_loaded());
}

TEST(OffscreenContextWithoutOsmesa, BadSizesAreStillRefusedFirst) {
  try {
    OffscreenContext context(0, 16);
    FAIL() << "made a 0x16 context";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("bad size"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace keyscope::render
