// Rigid alignment of an estimate's map frame onto the ground truth's, as evo's `-a` option:
// Umeyama's least-squares fit over the associated positions, rotation and translation only.
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "duloc/eval/association.hpp"

namespace duloc::eval {

/// T_map_estmap: the SE(3) transform minimising sum ||p_gt - T * p_est||^2 over the pairs
/// (Eigen::umeyama without scaling). Throws std::invalid_argument with fewer than 3 pairs or
/// when the estimate positions are (nearly) collinear, where the rotation about the line is
/// not determined (evo refuses the same "degenerate covariance rank").
Eigen::Isometry3d umeyamaAlignment(const std::vector<PosePair>& pairs);

/// Replaces every estimate pose T_estmap_imu by T_map_estmap * T_estmap_imu.
void applyAlignment(const Eigen::Isometry3d& T_map_estmap, std::vector<PosePair>& pairs);

}  // namespace duloc::eval
