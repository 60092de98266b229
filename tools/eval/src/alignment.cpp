// Umeyama SE(3) alignment over associated positions.
#include "duloc/eval/alignment.hpp"

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <stdexcept>
#include <string>

namespace duloc::eval {
namespace {

/// Relative size of the second singular value of the centred positions below which they are
/// taken as collinear (a line leaves the rotation about itself free).
constexpr double kCollinearRatio = 1e-9;

void requireNonCollinear(const Eigen::Matrix3Xd& points) {
  const Eigen::Matrix3Xd centred = points.colwise() - points.rowwise().mean();
  const Eigen::Vector3d singular = Eigen::JacobiSVD<Eigen::Matrix3Xd>(centred).singularValues();
  if (!(singular(1) > kCollinearRatio * singular(0))) {
    throw std::invalid_argument(
        "alignment is degenerate: the estimate positions lie on a line (or a point), so the "
        "rotation about it is not determined; evaluate without alignment");
  }
}

}  // namespace

Eigen::Isometry3d umeyamaAlignment(const std::vector<PosePair>& pairs) {
  if (pairs.size() < 3) {
    throw std::invalid_argument("alignment needs at least 3 associated poses, got " +
                                std::to_string(pairs.size()));
  }
  const auto n = static_cast<Eigen::Index>(pairs.size());
  Eigen::Matrix3Xd p_estmap(3, n);
  Eigen::Matrix3Xd p_map(3, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    p_estmap.col(i) = pairs[static_cast<std::size_t>(i)].est.position;
    p_map.col(i) = pairs[static_cast<std::size_t>(i)].gt.position;
  }
  requireNonCollinear(p_estmap);
  Eigen::Isometry3d T_map_estmap = Eigen::Isometry3d::Identity();
  T_map_estmap.matrix() = Eigen::umeyama(p_estmap, p_map, /*with_scaling=*/false);
  return T_map_estmap;
}

void applyAlignment(const Eigen::Isometry3d& T_map_estmap, std::vector<PosePair>& pairs) {
  for (PosePair& pair : pairs) {
    pair.est = StampedPose::fromTransform(pair.est.stamp, T_map_estmap * pair.est.transform());
  }
}

}  // namespace duloc::eval
