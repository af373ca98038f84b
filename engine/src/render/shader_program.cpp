#include "shader_program.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

namespace keyscope::render::detail {

namespace {
std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error(file.string() + ": cannot open the shader");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// GL's log of a shader or of a program: the two have the same pair of queries.
template <typename GetParameter, typename GetLog>
std::string info_log(GLuint object, GetParameter get_parameter, GetLog get_log) {
  GLint log_length = 0;
  get_parameter(object, GL_INFO_LOG_LENGTH, &log_length);
  std::vector<char> log(static_cast<std::size_t>(std::max(log_length, 1)), '\0');
  get_log(object, static_cast<GLsizei>(log.size()), nullptr, log.data());
  return log.data();
}

// One stage (vertex or fragment) from its file, for every stage alike.
GLuint compile(GLenum stage, const std::filesystem::path& file) {
  const std::string source = read_text(file);
  const GLuint shader = glCreateShader(stage);
  const char* text = source.c_str();
  const auto length = static_cast<GLint>(source.size());
  glShaderSource(shader, 1, &text, &length);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    const std::string log = info_log(shader, glGetShaderiv, glGetShaderInfoLog);
    glDeleteShader(shader);
    throw std::runtime_error(file.string() + ": the shader does not compile:\n" + log);
  }
  return shader;
}
}  // namespace

ShaderProgram::ShaderProgram(const std::filesystem::path& vertex_file, const std::filesystem::path& fragment_file) {
  const std::pair<GLenum, const std::filesystem::path*> stages[] = {{GL_VERTEX_SHADER, &vertex_file},
                                                                     {GL_FRAGMENT_SHADER, &fragment_file}};
  std::vector<GLuint> shaders;
  try {
    for (const auto& [stage, file] : stages) shaders.push_back(compile(stage, *file));
  } catch (...) {
    for (GLuint shader : shaders) glDeleteShader(shader);
    throw;
  }
  program_ = glCreateProgram();
  for (GLuint shader : shaders) glAttachShader(program_, shader);
  glLinkProgram(program_);
  for (GLuint shader : shaders) {
    glDetachShader(program_, shader);
    glDeleteShader(shader);
  }
  GLint ok = GL_FALSE;
  glGetProgramiv(program_, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    const std::string log = info_log(program_, glGetProgramiv, glGetProgramInfoLog);
    glDeleteProgram(program_);
    program_ = 0;
    throw std::runtime_error(vertex_file.string() + " + " + fragment_file.filename().string() +
                             ": the program does not link:\n" + log);
  }
}

ShaderProgram::~ShaderProgram() {
  if (program_ != 0) glDeleteProgram(program_);
}

ShaderProgram& ShaderProgram::operator=(ShaderProgram&& other) noexcept {
  if (this != &other) {
    if (program_ != 0) glDeleteProgram(program_);
    program_ = other.program_;
    other.program_ = 0;
  }
  return *this;
}

}  // namespace keyscope::render::detail
