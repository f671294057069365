// Where the shared camera starts: facing the person, slightly from their right, the whole
// sequence in view. Captures do not say which way the person faces, so it is guessed from the
// feet: toes reach further forward than ankles.
#pragma once

#include <optional>

#include "codec/geometry/mesh.h"
#include "render/camera.h"

namespace edmc::studio {

// The horizontal direction (y up) a standing person faces, from how the lowest vertices (toes
// and soles) sit relative to the ankle band above them; nullopt when the feet do not say
// (a sphere, a figure lying down, feet cut off).
std::optional<Vec3> FacingDirection(const Mesh& mesh);

// Resets `camera` to look at the front of `first` (when FacingDirection knows it; else from +z)
// in a three-quarter view and fits `box`. The result is also what Camera::Reset returns to, up
// to the direction.
void HomeCamera(render::Camera& camera, const Aabb& box, const Mesh* first);

}  // namespace edmc::studio
