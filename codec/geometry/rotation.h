// Rotations as 3-vectors (axis * angle): the exp and log maps of SO(3) (method.md section 4:
// each R_j is kept a true rotation and sent as 3 values). This header is the ONE place rotations
// are built from their transmitted values, so the encoder and decoder cannot disagree.
#pragma once

#include <Eigen/Core>

#include "codec/geometry/mesh.h"

namespace edmc {

// Rodrigues' formula; uses Taylor series below a small angle so the result stays accurate and
// finite at (and near) zero. Deterministic: the decoder calls this with the decoded floats.
Eigen::Matrix3f RotationFromVector(const Vec3& axis_angle);
// Inverse of RotationFromVector for angles in [0, pi]. Accepts slightly non-orthonormal input
// (it reads the antisymmetric part and the trace), and handles angles near pi.
Vec3 VectorFromRotation(const Eigen::Matrix3f& r);

// Double-precision versions for the solver's internal arithmetic.
Eigen::Matrix3d RotationFromVectorD(const Eigen::Vector3d& axis_angle);
Eigen::Vector3d VectorFromRotationD(const Eigen::Matrix3d& r);

// [v]x: the matrix with Skew(v) * u == v.cross(u).
Eigen::Matrix3d Skew(const Eigen::Vector3d& v);

}  // namespace edmc
