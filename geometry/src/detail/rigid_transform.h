#pragma once
// Internal helper of duet_geometry: is a transform a finite rigid motion?
#include <Eigen/Geometry>

namespace duet::geometry::detail {

/// True iff every entry is finite and the linear part is a rotation (orthonormal
/// within 1e-9 in the Frobenius norm, determinant > 0).
inline bool isRigidTransform(const Eigen::Isometry3d& t) {
  if (!t.matrix().allFinite()) return false;
  const Eigen::Matrix3d r = t.linear();
  return (r.transpose() * r - Eigen::Matrix3d::Identity()).norm() < 1e-9 && r.determinant() > 0.0;
}

}  // namespace duet::geometry::detail
