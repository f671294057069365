#include "app/studio/camera_home.h"

#include <algorithm>
#include <cmath>

namespace edmc::studio {

std::optional<Vec3> FacingDirection(const Mesh& mesh) {
  const Aabb box = BoundingBox(mesh);
  const float h = box.extent().y();
  if (!(h > 0) || box.extent().y() < 1.5f * std::max(box.extent().x(), box.extent().z())) return std::nullopt;
  Vec3 sole = Vec3::Zero(), ankle = Vec3::Zero();
  int ns = 0, na = 0;
  for (const Vec3& p : mesh.positions) {
    const float t = (p.y() - box.min.y()) / h;
    if (t < 0.03f) sole += p, ++ns;
    else if (t > 0.06f && t < 0.14f) ankle += p, ++na;
  }
  if (ns < 8 || na < 8) return std::nullopt;
  Vec3 d = sole / float(ns) - ankle / float(na);
  d.y() = 0;
  if (d.norm() < 0.01f * h) return std::nullopt;  // no clear toe direction
  return Vec3(d.normalized());
}

void HomeCamera(render::Camera& camera, const Aabb& box, const Mesh* first) {
  camera = render::Camera();  // y up; the default pitch and a three-quarter yaw of 0.35 rad
  if (first) {
    if (std::optional<Vec3> f = FacingDirection(*first)) {
      // The eye sits at (sin yaw, cos yaw) in x, z; put it in front, turned as by default.
      const float yaw = std::atan2(f->x(), f->z()) + camera.yaw();
      camera.set_orbit(yaw, camera.pitch(), camera.distance());
    }
  }
  if (box.valid()) camera.Fit({box.min.x(), box.min.y(), box.min.z()}, {box.max.x(), box.max.y(), box.max.z()});
}

}  // namespace edmc::studio
