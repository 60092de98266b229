// What the wheels feel on top of the smooth terrain: crane rails standing proud of the concrete
// and the roughness of the pavement. A height field over the `map` plane, so the same place gives
// the same bump to every vehicle on every day. Only the vehicle motion reads it (the LiDAR sees the
// rails as world objects; 5 mm of roughness is below its range noise).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace duloc::sim {

/// A straight rail the wheels cross: a raised-cosine bump across it.
struct RoadRail {
  Eigen::Vector2d start = Eigen::Vector2d::Zero();  ///< [m]
  Eigen::Vector2d end = Eigen::Vector2d::Zero();    ///< [m]
  double height = 0.05;                             ///< head above the concrete [m]
  /// Length of the bump a tyre rolls over: rail head plus the tyre's envelope of it [m].
  double bump_length = 0.6;
};

/// Pavement roughness: a Gaussian random field with covariance rms^2 exp(-(r / correlation)^2).
struct PavementParams {
  double rms = 0.005;               ///< height rms [m]
  double correlation_length = 3.0;  ///< distance at which the correlation falls to 1/e [m]
  std::uint64_t seed = 1;
  int waves = 32;  ///< cosines of the spectral sum (more: closer to Gaussian)
};

class RoadSurface {
 public:
  RoadSurface() = default;
  /// Throws std::invalid_argument naming a negative rms, a non-positive length or waves < 1.
  RoadSurface(std::vector<RoadRail> rails, const PavementParams& pavement);

  /// Height above the terrain [m] and its gradient [m/m] at (x, y) in `map`.
  double height(const Eigen::Vector2d& p) const;
  Eigen::Vector2d gradient(const Eigen::Vector2d& p) const;

  const std::vector<RoadRail>& rails() const { return rails_; }
  const PavementParams& pavement() const { return pavement_; }

 private:
  struct Wave {
    Eigen::Vector2d k = Eigen::Vector2d::Zero();  ///< [rad/m]
    double phase = 0.0;
  };
  std::vector<RoadRail> rails_;
  PavementParams pavement_;
  std::vector<Wave> waves_;
  double wave_amplitude_ = 0.0;
};

}  // namespace duloc::sim
