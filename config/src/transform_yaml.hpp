// A rigid transform in a configuration file: `translation: [x, y, z]` [m] and exactly one of
// `rotation_matrix` (9 values, row-major), `quaternion: [x, y, z, w]` or `rpy_deg: [r, p, y]`
// (R = Rz(yaw) Ry(pitch) Rx(roll), as ROS). Private to duloc_config.
#pragma once

#include <Eigen/Geometry>
#include <string>

#include "yaml_map.hpp"
#include "yaml_text.hpp"

namespace duloc::config {

/// [m] a mount farther than this from its frame's origin is refused (a unit mistake: mm for m).
inline constexpr double kMaxTranslationM = 100.0;
/// Orthonormality of a rotation matrix and unit length of a quaternion.
inline constexpr double kRotationTolerance = 1e-6;

/// Reads the transform under `key` of `parent`; throws ConfigError naming the key at fault.
Eigen::Isometry3d readTransform(YamlMap& parent, const std::string& key);

/// Writes it as translation and rpy_deg (the form a drawing gives).
void writeTransform(YamlText& out, const std::string& key, const Eigen::Isometry3d& T,
                    const std::string& comment);

/// (roll, pitch, yaw) [rad] of R = Rz(yaw) Ry(pitch) Rx(roll).
Eigen::Vector3d rollPitchYaw(const Eigen::Matrix3d& R);

}  // namespace duloc::config
