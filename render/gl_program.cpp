// Compile/link of GLSL programs with the driver's info log turned into the error message.
#include "render/gl_program.h"

#include <glm/gtc/type_ptr.hpp>

#include <utility>

#include "render/gl.h"
#include "render/shader_source.h"

namespace edmc::render {
namespace {

GLenum GlStage(ShaderStage stage) {
  switch (stage) {
    case ShaderStage::kVertex: return GL_VERTEX_SHADER;
    case ShaderStage::kGeometry: return GL_GEOMETRY_SHADER;
    case ShaderStage::kFragment: return GL_FRAGMENT_SHADER;
  }
  return GL_VERTEX_SHADER;
}

const char* StageName(ShaderStage stage) {
  switch (stage) {
    case ShaderStage::kVertex: return "vertex";
    case ShaderStage::kGeometry: return "geometry";
    case ShaderStage::kFragment: return "fragment";
  }
  return "?";
}

std::string ShaderLog(GLuint shader) {
  GLint len = 0;
  glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &len);
  std::string log(static_cast<size_t>(len > 0 ? len : 0), '\0');
  if (len > 0) glGetShaderInfoLog(shader, len, nullptr, log.data());
  while (!log.empty() && (log.back() == '\0' || log.back() == '\n')) log.pop_back();
  return log;
}

std::string ProgramLog(GLuint program) {
  GLint len = 0;
  glGetProgramiv(program, GL_INFO_LOG_LENGTH, &len);
  std::string log(static_cast<size_t>(len > 0 ? len : 0), '\0');
  if (len > 0) glGetProgramInfoLog(program, len, nullptr, log.data());
  while (!log.empty() && (log.back() == '\0' || log.back() == '\n')) log.pop_back();
  return log;
}

Result<GLuint> Compile(const ShaderCode& code) {
  const GLuint shader = glCreateShader(GlStage(code.stage));
  if (shader == 0) return Error{"glCreateShader failed for " + code.label + " (no current GL context?)"};
  const char* text = code.source.c_str();
  const GLint len = static_cast<GLint>(code.source.size());
  glShaderSource(shader, 1, &text, &len);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    std::string log = ShaderLog(shader);
    glDeleteShader(shader);
    return Error{std::string(StageName(code.stage)) + " shader " + code.label + " failed to compile:\n" + log};
  }
  return shader;
}

Result<ShaderStage> StageFromName(std::string_view name) {
  auto ends = [&](std::string_view ext) { return name.size() > ext.size() && name.substr(name.size() - ext.size()) == ext; };
  if (ends(".vert")) return ShaderStage::kVertex;
  if (ends(".geom")) return ShaderStage::kGeometry;
  if (ends(".frag")) return ShaderStage::kFragment;
  return Error{"shader '" + std::string(name) + "': extension must be .vert, .geom or .frag"};
}

}  // namespace

Result<GlProgram> GlProgram::Build(const std::vector<ShaderCode>& stages) {
  std::string labels;
  for (const ShaderCode& s : stages) labels += (labels.empty() ? "" : "+") + s.label;
  std::vector<GLuint> shaders;
  auto release = [&] {
    for (GLuint s : shaders) glDeleteShader(s);
  };
  for (const ShaderCode& code : stages) {
    Result<GLuint> shader = Compile(code);
    if (!shader) {
      release();
      return Error{shader.error()};
    }
    shaders.push_back(*shader);
  }
  GlProgram program;
  program.id_ = glCreateProgram();
  for (GLuint s : shaders) glAttachShader(program.id_, s);
  glLinkProgram(program.id_);
  for (GLuint s : shaders) glDetachShader(program.id_, s);
  release();
  GLint ok = GL_FALSE;
  glGetProgramiv(program.id_, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) return Error{"program " + labels + " failed to link:\n" + ProgramLog(program.id_)};
  return program;
}

Result<GlProgram> GlProgram::FromShaders(std::initializer_list<std::string_view> names, std::string_view defines) {
  std::vector<ShaderCode> stages;
  for (std::string_view name : names) {
    Result<ShaderStage> stage = StageFromName(name);
    if (!stage) return Error{stage.error()};
    Result<std::string> text = PreprocessShader(name, defines);
    if (!text) return Error{text.error()};
    stages.push_back({*stage, std::string(name), std::move(*text)});
  }
  return Build(stages);
}

GlProgram::GlProgram(GlProgram&& other) noexcept
    : id_(std::exchange(other.id_, 0)), locations_(std::move(other.locations_)) {}

GlProgram& GlProgram::operator=(GlProgram&& other) noexcept {
  if (this != &other) {
    if (id_ != 0) glDeleteProgram(id_);
    id_ = std::exchange(other.id_, 0);
    locations_ = std::move(other.locations_);
  }
  return *this;
}

GlProgram::~GlProgram() {
  if (id_ != 0) glDeleteProgram(id_);
}

void GlProgram::Use() const { glUseProgram(id_); }

int GlProgram::Location(const char* name) {
  auto it = locations_.find(name);
  if (it != locations_.end()) return it->second;
  const int loc = glGetUniformLocation(id_, name);
  locations_.emplace(name, loc);
  return loc;
}

void GlProgram::Set(const char* name, int v) { glUniform1i(Location(name), v); }
void GlProgram::Set(const char* name, float v) { glUniform1f(Location(name), v); }
void GlProgram::Set(const char* name, const glm::vec2& v) { glUniform2fv(Location(name), 1, glm::value_ptr(v)); }
void GlProgram::Set(const char* name, const glm::vec3& v) { glUniform3fv(Location(name), 1, glm::value_ptr(v)); }
void GlProgram::Set(const char* name, const glm::vec4& v) { glUniform4fv(Location(name), 1, glm::value_ptr(v)); }
void GlProgram::Set(const char* name, const glm::mat3& v) { glUniformMatrix3fv(Location(name), 1, GL_FALSE, glm::value_ptr(v)); }
void GlProgram::Set(const char* name, const glm::mat4& v) { glUniformMatrix4fv(Location(name), 1, GL_FALSE, glm::value_ptr(v)); }

}  // namespace edmc::render
