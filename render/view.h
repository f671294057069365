// What a draw call needs to know about the view: matrices and the viewport size in pixels
// (the wireframe's line width is in pixels). One per view; build it from the view's camera.
#pragma once

#include <glm/glm.hpp>

#include "render/camera.h"

namespace edmc::render {

struct ViewParams {
  glm::mat4 view{1.0f};
  glm::mat4 projection{1.0f};
  glm::ivec2 viewport{1, 1};
};

inline ViewParams MakeViewParams(const Camera& camera, int width, int height) {
  const int w = width > 0 ? width : 1;
  const int h = height > 0 ? height : 1;
  return {camera.View(), camera.Projection(float(w) / float(h)), {w, h}};
}

}  // namespace edmc::render
