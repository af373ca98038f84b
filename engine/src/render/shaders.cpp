#include "keyscope/render/shaders.hpp"

#include <unistd.h>

#include <cstdlib>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

namespace keyscope::render {

namespace {
// One file every complete shader folder has.
constexpr const char* kMarker = "skeleton.vert";

bool has_shaders(const std::filesystem::path& dir) {
  std::error_code error;
  return std::filesystem::is_regular_file(dir / kMarker, error);
}

std::filesystem::path executable_dir() {
  std::error_code error;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", error);
  return error ? std::filesystem::path{} : exe.parent_path();
}
}  // namespace

std::filesystem::path find_shader_dir() {
  if (const char* env = std::getenv("KEYSCOPE_SHADER_DIR"); env != nullptr && *env != '\0') {
    if (has_shaders(env)) return env;
    throw std::runtime_error(std::string("KEYSCOPE_SHADER_DIR=") + env + " has no " + kMarker);
  }
  std::vector<std::filesystem::path> tried;
  if (const auto exe_dir = executable_dir(); !exe_dir.empty()) {
    tried.push_back(exe_dir.parent_path() / "share" / "keyscope" / "shaders");
  }
  tried.emplace_back(KEYSCOPE_SHADER_SOURCE_DIR);
  std::string list;
  for (const auto& dir : tried) {
    if (has_shaders(dir)) return dir;
    list += "\n  " + dir.string();
  }
  throw std::runtime_error("cannot find KeyScope's shaders (" + std::string(kMarker) + ") in:" + list +
                           "\nset KEYSCOPE_SHADER_DIR to the shaders/ folder");
}

}  // namespace keyscope::render
