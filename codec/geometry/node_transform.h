// One key node's motion in a P-frame (method.md 3): what the stream carries per node, and what
// the deformation operator GT, the solver D and the R/T coder all exchange.
#pragma once

#include "codec/geometry/mesh.h"

namespace edmc {

// Rotation as axis * angle (radians, built into a matrix only by codec/geometry/rotation.h),
// translation in mesh units.
struct NodeTransform {
  Vec3 rotation = Vec3::Zero();
  Vec3 translation = Vec3::Zero();
};

}  // namespace edmc
