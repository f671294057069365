// A full-view vertical gradient behind the meshes, softer on the eye than a flat fill.
#pragma once

#include <glm/glm.hpp>

#include "render/gl_program.h"
#include "render/palette.h"
#include "render/result.h"

namespace edmc::render {

// Needs a current GL 3.3+ context for every call, including the destructor. Move-only.
class Background {
 public:
  static Result<Background> Create();

  Background() = default;
  Background(Background&& other) noexcept;
  Background& operator=(Background&& other) noexcept;
  ~Background();

  // Fills the bound target's colour (depth untouched; clear it before drawing meshes), sRGB colours.
  void Draw(const glm::vec3& top = palette::kBackgroundTop, const glm::vec3& bottom = palette::kBackgroundBottom);

 private:
  GlProgram program_;
  unsigned vao_ = 0;  // core profile needs a VAO bound even for attribute-less draws
};

}  // namespace edmc::render
