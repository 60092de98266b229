// The ground of the simulated port: a smooth height field z = h(x, y) in the `map` frame with a
// gentle grade (drainage slope towards the quay) and undulations of a few centimetres, so that
// height matters to the estimator. Analytic, so vehicles get exact slopes and curvatures.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>

namespace duloc::sim {

struct TerrainParams {
  double grade_x = 0.002;              ///< mean slope along x [m/m]
  double grade_y = -0.004;             ///< mean slope along y (towards the quay at y = 0) [m/m]
  double undulation_amplitude = 0.04;  ///< amplitude of each of the undulation waves [m]
  double min_wavelength = 25.0;        ///< [m]
  double max_wavelength = 90.0;        ///< [m]
};

class Terrain {
 public:
  /// Deterministic for a seed: the same seed gives the same ground for survey and drive.
  Terrain(const TerrainParams& params, std::uint64_t seed);

  double height(double x, double y) const;             ///< [m]
  Eigen::Vector2d gradient(double x, double y) const;  ///< [m/m]
  Eigen::Matrix2d hessian(double x, double y) const;   ///< [1/m]
  /// Unit up-normal of the ground.
  Eigen::Vector3d normal(double x, double y) const;

 private:
  static constexpr int kWaves = 4;
  struct Wave {
    Eigen::Vector2d k;  ///< wave vector [rad/m]
    double phase = 0.0;
    double amplitude = 0.0;
  };
  TerrainParams params_;
  std::array<Wave, kWaves> waves_{};
};

}  // namespace duloc::sim
