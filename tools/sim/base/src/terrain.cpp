// Analytic port ground: linear grade plus a few sinusoidal undulations.
#include "duloc/sim/terrain.hpp"

#include <cmath>
#include <random>

namespace duloc::sim {

Terrain::Terrain(const TerrainParams& params, std::uint64_t seed) : params_(params) {
  std::mt19937_64 rng(seed ^ 0x7e77a1e5ULL);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (Wave& wave : waves_) {
    const double wavelength =
        params.min_wavelength + (params.max_wavelength - params.min_wavelength) * unit(rng);
    const double direction = 2.0 * M_PI * unit(rng);
    const double k = 2.0 * M_PI / wavelength;
    wave.k = Eigen::Vector2d(k * std::cos(direction), k * std::sin(direction));
    wave.phase = 2.0 * M_PI * unit(rng);
    wave.amplitude = params.undulation_amplitude * (0.5 + 0.5 * unit(rng));
  }
}

double Terrain::height(double x, double y) const {
  double z = params_.grade_x * x + params_.grade_y * y;
  for (const Wave& wave : waves_)
    z += wave.amplitude * std::sin(wave.k.x() * x + wave.k.y() * y + wave.phase);
  return z;
}

Eigen::Vector2d Terrain::gradient(double x, double y) const {
  Eigen::Vector2d g(params_.grade_x, params_.grade_y);
  for (const Wave& wave : waves_) {
    g += wave.amplitude * std::cos(wave.k.x() * x + wave.k.y() * y + wave.phase) * wave.k;
  }
  return g;
}

Eigen::Matrix2d Terrain::hessian(double x, double y) const {
  Eigen::Matrix2d h = Eigen::Matrix2d::Zero();
  for (const Wave& wave : waves_) {
    h -= wave.amplitude * std::sin(wave.k.x() * x + wave.k.y() * y + wave.phase) *
         (wave.k * wave.k.transpose());
  }
  return h;
}

Eigen::Vector3d Terrain::normal(double x, double y) const {
  const Eigen::Vector2d g = gradient(x, y);
  return Eigen::Vector3d(-g.x(), -g.y(), 1.0).normalized();
}

}  // namespace duloc::sim
