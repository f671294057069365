// Ray-sphere picking (see picking.h): the closed-form ray/sphere intersection per node; a few
// thousand nodes at most, so a linear scan is fast enough and needs no acceleration structure.
#include "render/picking.h"

#include <cmath>

namespace edmc::render {
namespace {

// Entry distance of the ray into the sphere, or a negative value on a miss.
float EntryDistance(const Ray& ray, const glm::vec3& center, float radius) {
  const glm::vec3 oc = center - ray.origin;
  const float along = glm::dot(oc, ray.direction);
  const float off2 = glm::dot(oc, oc) - along * along;  // squared distance of the centre from the ray line
  const float r2 = radius * radius;
  if (off2 > r2) return -1.0f;
  const float half_chord = std::sqrt(r2 - off2);
  if (along + half_chord < 0.0f) return -1.0f;  // entirely behind the origin
  return std::fmax(along - half_chord, 0.0f);
}

}  // namespace

SphereHit PickSphere(const Ray& ray, const float* centers_xyz, std::size_t count, const float* radii,
                     float default_radius) {
  SphereHit best;
  if (centers_xyz == nullptr) return best;
  for (std::size_t i = 0; i < count; ++i) {
    const glm::vec3 c(centers_xyz[3 * i], centers_xyz[3 * i + 1], centers_xyz[3 * i + 2]);
    const float r = radii ? radii[i] : default_radius;
    if (!std::isfinite(c.x) || !std::isfinite(c.y) || !std::isfinite(c.z) || !(r > 0.0f) || !std::isfinite(r)) continue;
    const float t = EntryDistance(ray, c, r);
    if (t < 0.0f) continue;
    if (best.index < 0 || t < best.distance) best = {static_cast<int>(i), t};
  }
  return best;
}

}  // namespace edmc::render
