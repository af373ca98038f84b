#pragma once
// Where the GLSL of shaders/ is found at start-up.
#include <filesystem>

namespace keyscope::render {

// The first folder holding KeyScope's shaders, in this order:
//   1. $KEYSCOPE_SHADER_DIR, when set (an error if it lacks the shaders);
//   2. <folder of the executable>/../share/keyscope/shaders (the installed layout);
//   3. the source tree's shaders/ (a build that is run where it was built).
// Throws std::runtime_error listing the folders tried when none has them.
std::filesystem::path find_shader_dir();

}  // namespace keyscope::render
