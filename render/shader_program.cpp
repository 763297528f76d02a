#include "render/shader_program.h"

#include "core/util/error.h"

#include <filesystem>
#include <fstream>
#include <glm/gtc/type_ptr.hpp>
#include <sstream>
#include <vector>

namespace stylevo::render {

namespace fs = std::filesystem;

std::string shaderDirectory() {
  if (const char* env = std::getenv("STYLEVO_SHADER_DIR"); env && *env) return env;
  std::error_code ec;
  fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    fs::path beside = exe.parent_path() / "shaders";
    if (fs::is_directory(beside, ec)) return beside.string();
  }
  return STYLEVO_SHADER_DIR;
}

namespace {

std::string readSource(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "cannot open shader file");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

GLuint compile(GLenum type, const std::string& path) {
  std::string src = readSource(path);
  GLuint shader = glCreateShader(type);
  const char* text = src.c_str();
  glShaderSource(shader, 1, &text, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    GLint len = 0;
    glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &len);
    std::vector<char> log(static_cast<size_t>(std::max(len, 1)));
    glGetShaderInfoLog(shader, len, nullptr, log.data());
    glDeleteShader(shader);
    throw InputError(path, std::string("shader does not compile: ") + log.data());
  }
  return shader;
}

} // namespace

ShaderProgram::ShaderProgram(const std::string& vertex, const std::string& geometry, const std::string& fragment) {
  const std::string dir = shaderDirectory() + "/";
  std::vector<GLuint> shaders;
  try {
    shaders.push_back(compile(GL_VERTEX_SHADER, dir + vertex));
    if (!geometry.empty()) shaders.push_back(compile(GL_GEOMETRY_SHADER, dir + geometry));
    shaders.push_back(compile(GL_FRAGMENT_SHADER, dir + fragment));
  } catch (...) {
    for (GLuint s : shaders) glDeleteShader(s);
    throw;
  }
  program_ = glCreateProgram();
  for (GLuint s : shaders) glAttachShader(program_, s);
  glLinkProgram(program_);
  for (GLuint s : shaders) {
    glDetachShader(program_, s);
    glDeleteShader(s);
  }
  GLint ok = 0;
  glGetProgramiv(program_, GL_LINK_STATUS, &ok);
  if (!ok) {
    GLint len = 0;
    glGetProgramiv(program_, GL_INFO_LOG_LENGTH, &len);
    std::vector<char> log(static_cast<size_t>(std::max(len, 1)));
    glGetProgramInfoLog(program_, len, nullptr, log.data());
    glDeleteProgram(program_);
    program_ = 0;
    throw InputError(dir + vertex + " + " + fragment, std::string("program does not link: ") + log.data());
  }
}

ShaderProgram::~ShaderProgram() {
  if (program_) glDeleteProgram(program_);
}

GLint ShaderProgram::location(const char* name) {
  auto it = locations_.find(name);
  if (it != locations_.end()) return it->second;
  GLint loc = glGetUniformLocation(program_, name);
  locations_.emplace(name, loc);
  return loc;
}

void ShaderProgram::set(const char* name, int v) {
  glUniform1i(location(name), v);
}
void ShaderProgram::set(const char* name, float v) {
  glUniform1f(location(name), v);
}
void ShaderProgram::set(const char* name, const glm::vec2& v) {
  glUniform2fv(location(name), 1, glm::value_ptr(v));
}
void ShaderProgram::set(const char* name, const glm::vec3& v) {
  glUniform3fv(location(name), 1, glm::value_ptr(v));
}
void ShaderProgram::set(const char* name, const glm::vec4& v) {
  glUniform4fv(location(name), 1, glm::value_ptr(v));
}
void ShaderProgram::set(const char* name, const glm::mat3& v) {
  glUniformMatrix3fv(location(name), 1, GL_FALSE, glm::value_ptr(v));
}
void ShaderProgram::set(const char* name, const glm::mat4& v) {
  glUniformMatrix4fv(location(name), 1, GL_FALSE, glm::value_ptr(v));
}

} // namespace stylevo::render
