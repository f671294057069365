// Gradient background: one full-screen triangle generated from gl_VertexID (background.vert).
#include "render/background.h"

#include <utility>

#include "render/gl.h"

namespace edmc::render {

Result<Background> Background::Create() {
  Result<GlProgram> program = GlProgram::FromShaders({"background.vert", "background.frag"});
  if (!program) return Error{program.error()};
  Background bg;
  bg.program_ = std::move(*program);
  glGenVertexArrays(1, &bg.vao_);
  return bg;
}

Background::Background(Background&& other) noexcept
    : program_(std::move(other.program_)), vao_(std::exchange(other.vao_, 0)) {}

Background& Background::operator=(Background&& other) noexcept {
  if (this != &other) {
    if (vao_) glDeleteVertexArrays(1, &vao_);
    program_ = std::move(other.program_);
    vao_ = std::exchange(other.vao_, 0);
  }
  return *this;
}

Background::~Background() {
  if (vao_) glDeleteVertexArrays(1, &vao_);
}

void Background::Draw(const glm::vec3& top, const glm::vec3& bottom) {
  glDisable(GL_DEPTH_TEST);
  glDepthMask(GL_FALSE);
  glDisable(GL_BLEND);
  program_.Use();
  program_.Set("u_top", top);
  program_.Set("u_bottom", bottom);
  glBindVertexArray(vao_);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glBindVertexArray(0);
  glDepthMask(GL_TRUE);
}

}  // namespace edmc::render
