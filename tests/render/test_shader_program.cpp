// ShaderProgram (engine/src/render/shader_program.cpp): both stages through the one compile
// path, each failure naming its file with GL's log, a link failure naming the pair.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <tuple>

#include "../../engine/src/render/shader_program.hpp"
#include "keyscope/render/offscreen_context.hpp"

namespace keyscope::render::detail {
namespace {

namespace fs = std::filesystem;

const char* const kVertex = "#version 330 core\nlayout(location = 0) in vec3 p;\nout vec3 colour;\n"
                            "void main() { colour = p; gl_Position = vec4(p, 1.0); }\n";
const char* const kFragment = "#version 330 core\nin vec3 colour;\nout vec4 pixel;\n"
                              "void main() { pixel = vec4(colour, 1.0); }\n";

fs::path write_shader(const std::string& name, const std::string& text) {
  const fs::path folder = fs::path(KEYSCOPE_BINARY_DIR) / "test_scratch" / "shader_program";
  fs::create_directories(folder);
  std::ofstream(folder / name, std::ios::binary) << text;
  return folder / name;
}

std::string error_of(const fs::path& vertex, const fs::path& fragment) {
  try {
    ShaderProgram program(vertex, fragment);
  } catch (const std::runtime_error& error) {
    return error.what();
  }
  return "";
}

TEST(ShaderProgram, CompilesAndLinksBothStages) {
  OffscreenContext context(8, 8);
  const ShaderProgram program(write_shader("good.vert", kVertex), write_shader("good.frag", kFragment));
  EXPECT_NE(program.id(), 0u);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST(ShaderProgram, EachStageFailureNamesItsFile) {
  OffscreenContext context(8, 8);
  const fs::path good_vertex = write_shader("good.vert", kVertex);
  const fs::path good_fragment = write_shader("good.frag", kFragment);
  const fs::path bad_vertex = write_shader("bad.vert", "#version 330 core\nvoid main() { nonsense; }\n");
  const fs::path bad_fragment = write_shader("bad.frag", "#version 330 core\nvoid main() { nonsense; }\n");
  for (const auto& [vertex, fragment, named] :
       {std::tuple{bad_vertex, good_fragment, bad_vertex}, std::tuple{good_vertex, bad_fragment, bad_fragment}}) {
    const std::string error = error_of(vertex, fragment);
    EXPECT_EQ(error.rfind(named.string() + ": the shader does not compile:\n", 0), 0u) << error;
    EXPECT_GT(error.size(), named.string().size() + 32) << "GL's log is missing: " << error;
  }
  const std::string missing = error_of(good_vertex, good_fragment.string() + ".missing");
  EXPECT_NE(missing.find("cannot open the shader"), std::string::npos) << missing;
}

TEST(ShaderProgram, LinkFailureNamesThePair) {
  OffscreenContext context(8, 8);
  // Each stage compiles; the fragment stage has no main(), which only linking finds.
  const fs::path vertex = write_shader("plain.vert", "#version 330 core\nvoid main() { gl_Position = vec4(0.0); }\n");
  const fs::path fragment = write_shader("needs.frag", "#version 330 core\nout vec4 pixel;\n"
                                                       "void helper() { pixel = vec4(1.0); }\n");
  const std::string error = error_of(vertex, fragment);
  EXPECT_NE(error.find(vertex.string() + " + needs.frag: the program does not link:\n"), std::string::npos) << error;
}

}  // namespace
}  // namespace keyscope::render::detail
