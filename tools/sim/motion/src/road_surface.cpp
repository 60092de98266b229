// Rails as raised-cosine bumps across their line; pavement as a spectral sum of cosines whose wave
// vectors are drawn from the Gaussian spectrum of the Gaussian covariance (Shinozuka's method):
// h = rms sqrt(2 / N) sum cos(k_i . p + phi_i), k_i ~ N(0, (2 / correlation^2) I), so that
// E[h(p) h(p + r)] = rms^2 exp(-|r|^2 / correlation^2).
#include "duloc/sim/motion/road_surface.hpp"

#include <fmt/format.h>

#include <cmath>
#include <random>
#include <stdexcept>

namespace duloc::sim {
namespace {

/// Signed distance across the rail and whether p lies within its length.
bool acrossRail(const RoadRail& rail, const Eigen::Vector2d& p, double& across,
                Eigen::Vector2d& normal) {
  const Eigen::Vector2d delta = rail.end - rail.start;
  const double length = delta.norm();
  if (length <= 0.0) return false;
  const Eigen::Vector2d along = delta / length;
  const double s = along.dot(p - rail.start);
  if (s < 0.0 || s > length) return false;
  normal = Eigen::Vector2d(-along.y(), along.x());
  across = normal.dot(p - rail.start);
  return std::abs(across) < 0.5 * rail.bump_length;
}

}  // namespace

RoadSurface::RoadSurface(std::vector<RoadRail> rails, const PavementParams& pavement)
    : rails_(std::move(rails)), pavement_(pavement) {
  if (!(pavement.rms >= 0.0) || !(pavement.correlation_length > 0.0) || pavement.waves < 1) {
    throw std::invalid_argument(fmt::format(
        "PavementParams: rms {} m must be >= 0, correlation_length {} m > 0 and waves {} >= 1",
        pavement.rms, pavement.correlation_length, pavement.waves));
  }
  for (const RoadRail& rail : rails_) {
    if (!(rail.bump_length > 0.0) || !(rail.height >= 0.0)) {
      throw std::invalid_argument(
          fmt::format("RoadRail: bump_length {} m must be > 0 and height {} m >= 0",
                      rail.bump_length, rail.height));
    }
  }
  std::mt19937_64 rng(pavement.seed ^ 0x9a7e3e47ULL);
  std::normal_distribution<double> k_component(0.0, std::sqrt(2.0) / pavement.correlation_length);
  std::uniform_real_distribution<double> phase(0.0, 2.0 * M_PI);
  for (int i = 0; i < pavement.waves; ++i) {
    Wave wave;
    wave.k = Eigen::Vector2d(k_component(rng), k_component(rng));
    wave.phase = phase(rng);
    waves_.push_back(wave);
  }
  wave_amplitude_ = pavement.rms * std::sqrt(2.0 / pavement.waves);
}

double RoadSurface::height(const Eigen::Vector2d& p) const {
  double h = 0.0;
  for (const Wave& wave : waves_) h += std::cos(wave.k.dot(p) + wave.phase);
  h *= wave_amplitude_;
  for (const RoadRail& rail : rails_) {
    double across = 0.0;
    Eigen::Vector2d normal;
    if (acrossRail(rail, p, across, normal))
      h += 0.5 * rail.height * (1.0 + std::cos(2.0 * M_PI * across / rail.bump_length));
  }
  return h;
}

Eigen::Vector2d RoadSurface::gradient(const Eigen::Vector2d& p) const {
  Eigen::Vector2d g = Eigen::Vector2d::Zero();
  for (const Wave& wave : waves_) g -= std::sin(wave.k.dot(p) + wave.phase) * wave.k;
  g *= wave_amplitude_;
  for (const RoadRail& rail : rails_) {
    double across = 0.0;
    Eigen::Vector2d normal;
    if (acrossRail(rail, p, across, normal)) {
      const double w = 2.0 * M_PI / rail.bump_length;
      g -= 0.5 * rail.height * w * std::sin(w * across) * normal;
    }
  }
  return g;
}

}  // namespace duloc::sim
