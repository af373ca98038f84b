#pragma once
// A GLSL program compiled and linked from a vertex and a fragment file of shaders/.
#include <filesystem>
#include <string>

#include "keyscope/render/gl.hpp"

namespace keyscope::render::detail {

class ShaderProgram {
 public:
  ShaderProgram() = default;
  // Throws std::runtime_error naming the file and carrying GL's log when a stage fails.
  ShaderProgram(const std::filesystem::path& vertex_file, const std::filesystem::path& fragment_file);
  ~ShaderProgram();
  ShaderProgram(ShaderProgram&& other) noexcept : program_(other.program_) { other.program_ = 0; }
  ShaderProgram& operator=(ShaderProgram&& other) noexcept;
  ShaderProgram(const ShaderProgram&) = delete;
  ShaderProgram& operator=(const ShaderProgram&) = delete;

  GLuint id() const { return program_; }
  void use() const { glUseProgram(program_); }
  // -1 when the program has no such (active) uniform; GL ignores sets to -1.
  GLint uniform(const char* name) const { return glGetUniformLocation(program_, name); }

 private:
  GLuint program_ = 0;
};

}  // namespace keyscope::render::detail
