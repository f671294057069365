// SO(3) exp/log maps (Rodrigues' formula), method.md section 4.
#include "codec/geometry/rotation.h"

#include <algorithm>
#include <cmath>

namespace edmc {
namespace {

// Both precisions share one implementation so they cannot drift apart.
template <typename T>
Eigen::Matrix<T, 3, 3> ExpMap(const Eigen::Matrix<T, 3, 1>& w) {
  using Mat = Eigen::Matrix<T, 3, 3>;
  const T theta2 = w.squaredNorm();
  const T theta = std::sqrt(theta2);
  // a = sin(t)/t, b = (1 - cos(t))/t^2; their series avoid 0/0 and cancellation for small t.
  T a, b;
  if (theta < T(1e-4)) {
    a = T(1) - theta2 / T(6);
    b = T(0.5) - theta2 / T(24);
  } else {
    // 1 - cos(t) = 2 sin^2(t/2) keeps b accurate in float for small t (no cancellation).
    const T half_sin = std::sin(theta / T(2));
    a = std::sin(theta) / theta;
    b = T(2) * half_sin * half_sin / theta2;
  }
  Mat k;
  k << T(0), -w.z(), w.y(), w.z(), T(0), -w.x(), -w.y(), w.x(), T(0);
  return Mat::Identity() + a * k + b * (k * k);
}

template <typename T>
Eigen::Matrix<T, 3, 1> LogMap(const Eigen::Matrix<T, 3, 3>& r) {
  using Vec = Eigen::Matrix<T, 3, 1>;
  const T cos_theta = std::clamp((r.trace() - T(1)) / T(2), T(-1), T(1));
  const Vec axis_sin(r(2, 1) - r(1, 2), r(0, 2) - r(2, 0), r(1, 0) - r(0, 1));  // 2 sin(t) * axis
  const T sin2 = axis_sin.norm();                                                 // 2 sin(t)
  const T theta = std::atan2(sin2 / T(2), cos_theta);
  if (cos_theta > T(-0.99)) {
    // Away from pi the antisymmetric part is well conditioned; t/sin(t) -> 1 as t -> 0.
    const T scale = theta < T(1e-4) ? T(0.5) + theta * theta / T(12) : theta / sin2;
    return scale * axis_sin;
  }
  // Near pi, sin(t) ~ 0: take the axis from the symmetric part R + R^T = 2 cos(t) I + 2(1-cos(t)) a a^T.
  const Eigen::Matrix<T, 3, 3> s = (r + r.transpose()) / T(2) - cos_theta * Eigen::Matrix<T, 3, 3>::Identity();
  int col = 0;
  s.diagonal().maxCoeff(&col);
  Vec axis = s.col(col);
  const T len = axis.norm();
  if (!(len > T(0))) return Vec::Zero();
  axis /= len;
  // The symmetric part fixes the axis up to sign; the antisymmetric part picks the sign.
  if (axis.dot(axis_sin) < T(0)) axis = -axis;
  return theta * axis;
}

}  // namespace

Eigen::Matrix3f RotationFromVector(const Vec3& axis_angle) { return ExpMap<float>(axis_angle); }
Vec3 VectorFromRotation(const Eigen::Matrix3f& r) { return LogMap<float>(r); }
Eigen::Matrix3d RotationFromVectorD(const Eigen::Vector3d& axis_angle) { return ExpMap<double>(axis_angle); }
Eigen::Vector3d VectorFromRotationD(const Eigen::Matrix3d& r) { return LogMap<double>(r); }

Eigen::Matrix3d Skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d k;
  k << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return k;
}

}  // namespace edmc
