// Where the renderer finds its shaders (keyscope/render/shaders.hpp): KEYSCOPE_SHADER_DIR when
// set, refused when it has no shaders, else the installed folder or the source tree's.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>

#include "keyscope/render/shaders.hpp"

namespace keyscope::render {
namespace {

// Sets KEYSCOPE_SHADER_DIR (or unsets it) for one test and puts the old value back.
class ShaderDirVariable {
 public:
  explicit ShaderDirVariable(const std::optional<std::string>& value) {
    if (const char* old = std::getenv("KEYSCOPE_SHADER_DIR")) old_ = old;
    if (value) setenv("KEYSCOPE_SHADER_DIR", value->c_str(), 1);
    else unsetenv("KEYSCOPE_SHADER_DIR");
  }
  ~ShaderDirVariable() {
    if (old_) setenv("KEYSCOPE_SHADER_DIR", old_->c_str(), 1);
    else unsetenv("KEYSCOPE_SHADER_DIR");
  }
  ShaderDirVariable(const ShaderDirVariable&) = delete;
  ShaderDirVariable& operator=(const ShaderDirVariable&) = delete;

 private:
  std::optional<std::string> old_;
};

const std::filesystem::path kSourceShaders = std::filesystem::path(KEYSCOPE_SOURCE_DIR) / "shaders";

TEST(Shaders, TheVariableWinsWhenItsFolderHasTheShaders) {
  const ShaderDirVariable variable(kSourceShaders.string());
  EXPECT_EQ(find_shader_dir(), kSourceShaders);
}

TEST(Shaders, AVariableWithoutShadersIsAnErrorNamingIt) {
  const ShaderDirVariable variable(std::filesystem::temp_directory_path().string());
  try {
    (void)find_shader_dir();
    FAIL() << "no error";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("KEYSCOPE_SHADER_DIR="), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("skeleton.vert"), std::string::npos) << error.what();
  }
}

TEST(Shaders, WithoutTheVariableTheSourceTreesFolderServesATestBuild) {
  const ShaderDirVariable variable(std::nullopt);  // a test binary has no share/keyscope/shaders beside it
  const std::filesystem::path found = find_shader_dir();
  EXPECT_TRUE(std::filesystem::is_regular_file(found / "skeleton.vert")) << found;
  EXPECT_TRUE(std::filesystem::equivalent(found, kSourceShaders)) << found;
}

}  // namespace
}  // namespace keyscope::render
