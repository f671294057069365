// Picking on the CPU from plain arrays: which key-node sphere does a ray (from a pixel) hit?
#pragma once

#include <cstddef>

#include "render/ray.h"

namespace edmc::render {

struct SphereHit {
  int index = -1;        // -1: no sphere hit
  float distance = 0.0f;  // along the ray to the entry point (0 if the origin is inside)
};

// The sphere the ray enters first. centers_xyz holds count x 3 floats; radii holds count floats or
// is null (then every sphere has default_radius). Spheres behind the ray origin are not hit;
// equal distances go to the lower index. Non-finite centres or radii are skipped.
SphereHit PickSphere(const Ray& ray, const float* centers_xyz, std::size_t count, const float* radii,
                     float default_radius);

}  // namespace edmc::render
