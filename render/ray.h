// A ray in world space, e.g. through a pixel (Camera::PixelRay) for picking.
#pragma once

#include <glm/glm.hpp>

namespace edmc::render {

struct Ray {
  glm::vec3 origin{0.0f};
  glm::vec3 direction{0.0f, 0.0f, -1.0f};  // unit length
};

}  // namespace edmc::render
