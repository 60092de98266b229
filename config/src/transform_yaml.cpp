// Rigid transforms in configuration files (see transform_yaml.hpp).
#include "transform_yaml.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "duloc/common/angles.hpp"

namespace duloc::config {

namespace {

Eigen::Matrix3d fromRotationMatrix(YamlMap& map) {
  const std::vector<double> v = map.numbers("rotation_matrix", 9);
  Eigen::Matrix3d R;
  R << v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8];
  const double error = (R.transpose() * R - Eigen::Matrix3d::Identity()).norm();
  if (error > kRotationTolerance) {
    map.fail("rotation_matrix", fmt::format("not orthonormal (|R^T R - I| = {:.3g})", error));
  }
  if (R.determinant() < 0.0)
    map.fail("rotation_matrix", "a reflection (det R = -1), not a rotation");
  return R;
}

Eigen::Matrix3d fromQuaternion(YamlMap& map) {
  const std::vector<double> v = map.numbers("quaternion", 4);
  const Eigen::Quaterniond q(v[3], v[0], v[1], v[2]);  // file order x, y, z, w
  if (std::abs(q.norm() - 1.0) > kRotationTolerance) {
    map.fail("quaternion", fmt::format("not of unit length (|q| = {:.9g})", q.norm()));
  }
  return q.normalized().toRotationMatrix();
}

Eigen::Matrix3d fromRpyDeg(YamlMap& map) {
  const std::vector<double> v = map.numbers("rpy_deg", 3);
  for (std::size_t i = 0; i < 3; ++i) {
    if (std::abs(v[i]) > 360.0)
      map.fail("rpy_deg", fmt::format("[{}] = {} deg is outside +-360 deg", i, v[i]));
  }
  return (Eigen::AngleAxisd(v[2] / kDegPerRad, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(v[1] / kDegPerRad, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(v[0] / kDegPerRad, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

}  // namespace

Eigen::Vector3d rollPitchYaw(const Eigen::Matrix3d& R) {
  const double pitch = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
  return {std::atan2(R(2, 1), R(2, 2)), pitch, std::atan2(R(1, 0), R(0, 0))};
}

Eigen::Isometry3d readTransform(YamlMap& parent, const std::string& key) {
  YamlMap map = parent.map(key);
  const std::vector<double> t = map.numbers("translation", 3);
  const Eigen::Vector3d translation(t[0], t[1], t[2]);
  if (translation.norm() > kMaxTranslationM) {
    map.fail("translation",
             fmt::format("{:.3f} m from the origin: beyond {} m (millimetres for metres?)",
                         translation.norm(), kMaxTranslationM));
  }
  const char* forms[] = {"rotation_matrix", "quaternion", "rpy_deg"};
  int given = 0;
  for (const char* form : forms) given += map.has(form) ? 1 : 0;
  if (given != 1) {
    failAt(
        map.file(), map.path(),
        fmt::format("needs exactly one of rotation_matrix, quaternion, rpy_deg ({} given)", given));
  }
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = translation;
  if (map.has("rotation_matrix")) T.linear() = fromRotationMatrix(map);
  if (map.has("quaternion")) T.linear() = fromQuaternion(map);
  if (map.has("rpy_deg")) T.linear() = fromRpyDeg(map);
  map.finish();
  return T;
}

void writeTransform(YamlText& out, const std::string& key, const Eigen::Isometry3d& T,
                    const std::string& comment) {
  out.begin(key, comment);
  const Eigen::Vector3d t = T.translation();
  out.list("translation", {t.x(), t.y(), t.z()}, "[m]");
  // Rounded to 1e-10 deg (2e-12 rad): 45 deg is written as 45, not 45.00000000000001.
  // (+ 0.0 turns a rounded -0 into 0.)
  const Eigen::Vector3d rpy =
      ((rollPitchYaw(T.linear()) * kDegPerRad * 1e10).array().round() / 1e10 + 0.0).matrix();
  out.list("rpy_deg", {rpy.x(), rpy.y(), rpy.z()},
           "[deg] roll, pitch, yaw: R = Rz(yaw) Ry(pitch) Rx(roll)");
  out.end();
}

}  // namespace duloc::config
