// MountCorrection algebra on SO(3) x R^3.
#include "duloc/mapbuild/mount_correction.hpp"

#include "duloc/core/so3.hpp"

namespace duloc::mapbuild {

Eigen::Matrix3d MountCorrection::rotation() const { return core::expSO3(rotation_rad); }

Eigen::Isometry3d MountCorrection::transform() const {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = rotation();
  T.translation() = translation_m;
  return T;
}

MountCorrection MountCorrection::plus(const Vector6d& delta) const {
  MountCorrection out;
  out.rotation_rad = core::logSO3(rotation() * core::expSO3(delta.head<3>()));
  out.translation_m = translation_m + delta.tail<3>();
  return out;
}

RowVector6d mountJacobian(const Eigen::Vector3d& normal_nominal, const Eigen::Vector3d& p_head,
                          const Eigen::Matrix3d& R) {
  RowVector6d J;
  J.head<3>() = p_head.cross(R.transpose() * normal_nominal).transpose();
  J.tail<3>() = normal_nominal.transpose();
  return J;
}

}  // namespace duloc::mapbuild
