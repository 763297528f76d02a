#pragma once
// A linked GLSL program built from files in the shader directory (vertex, optional geometry, fragment).
// Compile and link errors throw stylevo::Error naming the file and quoting the driver's log.
#include "render/gl.h"

#include <glm/glm.hpp>
#include <string>
#include <unordered_map>

namespace stylevo::render {

// Folder holding the .vert/.geom/.frag files: $STYLEVO_SHADER_DIR if set, else a `shaders` folder next to the
// executable if it exists, else the source tree's shaders/ (compile-time STYLEVO_SHADER_DIR).
std::string shaderDirectory();

class ShaderProgram {
public:
  // Names are file names inside shaderDirectory(); geometry may be empty.
  ShaderProgram(const std::string& vertex, const std::string& geometry, const std::string& fragment);
  ~ShaderProgram();
  ShaderProgram(const ShaderProgram&) = delete;
  ShaderProgram& operator=(const ShaderProgram&) = delete;

  void use() const { glUseProgram(program_); }
  GLuint id() const { return program_; }

  // Setters on the current program (call use() first). Unknown names are ignored (the driver may drop unused
  // uniforms).
  void set(const char* name, int v);
  void set(const char* name, float v);
  void set(const char* name, const glm::vec2& v);
  void set(const char* name, const glm::vec3& v);
  void set(const char* name, const glm::vec4& v);
  void set(const char* name, const glm::mat3& v);
  void set(const char* name, const glm::mat4& v);

private:
  GLint location(const char* name);

  GLuint program_ = 0;
  std::unordered_map<std::string, GLint> locations_;
};

} // namespace stylevo::render
