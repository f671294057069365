// A linked GLSL program: compile and link with the info log returned as the error.
#pragma once

#include <glm/glm.hpp>

#include <initializer_list>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "render/result.h"

namespace edmc::render {

enum class ShaderStage { kVertex, kGeometry, kFragment };

struct ShaderCode {
  ShaderStage stage;
  std::string label;   // named in error messages, e.g. "mesh.frag"
  std::string source;  // complete GLSL text
};

// Owns one GL program object. Needs a current GL 3.3+ context for every call, including the
// destructor. Move-only.
class GlProgram {
 public:
  // Compiles each stage and links them. On failure the error names the stage's label and carries
  // the driver's info log.
  static Result<GlProgram> Build(const std::vector<ShaderCode>& stages);
  // Builds from embedded shaders/ files; the stage follows the extension (.vert, .geom, .frag),
  // and `defines` is inserted after each file's #version (see PreprocessShader).
  static Result<GlProgram> FromShaders(std::initializer_list<std::string_view> names, std::string_view defines = {});

  GlProgram() = default;
  GlProgram(GlProgram&& other) noexcept;
  GlProgram& operator=(GlProgram&& other) noexcept;
  GlProgram(const GlProgram&) = delete;
  GlProgram& operator=(const GlProgram&) = delete;
  ~GlProgram();

  unsigned id() const { return id_; }
  void Use() const;

  // Uniform setters for the program in use (call Use() first). A name the linker optimised away
  // is ignored, as GL does for location -1.
  void Set(const char* name, int v);
  void Set(const char* name, float v);
  void Set(const char* name, const glm::vec2& v);
  void Set(const char* name, const glm::vec3& v);
  void Set(const char* name, const glm::vec4& v);
  void Set(const char* name, const glm::mat3& v);
  void Set(const char* name, const glm::mat4& v);

 private:
  int Location(const char* name);

  unsigned id_ = 0;
  std::unordered_map<std::string, int> locations_;
};

}  // namespace edmc::render
