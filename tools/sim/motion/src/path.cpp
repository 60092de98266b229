// Clothoid evaluation: closed forms for lines and arcs, Gauss-Legendre quadrature of the
// Fresnel-type integral otherwise (the pieces here turn well under a radian, so 8 nodes per
// 4 m chunk are accurate to far below a micrometre).
#include "duloc/sim/motion/path.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

namespace duloc::sim {
namespace {

constexpr double kChunkLength = 4.0;  // [m] quadrature chunk

// 8-point Gauss-Legendre nodes and weights on [-1, 1].
constexpr std::array<double, 8> kGaussNodes = {
    -0.9602898564975363, -0.7966664774136267, -0.5255324099163290, -0.1834346424956498,
    0.1834346424956498,  0.5255324099163290,  0.7966664774136267,  0.9602898564975363};
constexpr std::array<double, 8> kGaussWeights = {
    0.1012285362903763, 0.2223810344533745, 0.3137066458778873, 0.3626837833783620,
    0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763};

double headingAt(const PathPiece& piece, double u) {
  return piece.heading0 + piece.curvature0 * u + 0.5 * piece.sharpness * u * u;
}

// Displacement from the piece's start to u, integrating (cos, sin) of the heading.
Eigen::Vector2d clothoidDisplacement(const PathPiece& piece, double u) {
  if (piece.sharpness == 0.0) {
    const double turn = piece.curvature0 * u;
    if (std::abs(turn) < 1e-9) {
      return u * Eigen::Vector2d(std::cos(piece.heading0), std::sin(piece.heading0));
    }
    const double h0 = piece.heading0;
    return Eigen::Vector2d(std::sin(h0 + turn) - std::sin(h0), std::cos(h0) - std::cos(h0 + turn)) /
           piece.curvature0;
  }
  const int chunks = std::max(1, static_cast<int>(std::ceil(u / kChunkLength)));
  const double chunk = u / chunks;
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  for (int c = 0; c < chunks; ++c) {
    const double mid = (c + 0.5) * chunk;
    for (std::size_t i = 0; i < kGaussNodes.size(); ++i) {
      const double heading = headingAt(piece, mid + 0.5 * chunk * kGaussNodes[i]);
      sum += kGaussWeights[i] * Eigen::Vector2d(std::cos(heading), std::sin(heading));
    }
  }
  return 0.5 * chunk * sum;
}

}  // namespace

PathPoint PathPiece::at(double u) const {
  u = std::clamp(u, 0.0, length);
  PathPoint point;
  point.position = start + clothoidDisplacement(*this, u);
  point.heading = headingAt(*this, u);
  point.curvature = curvature0 + sharpness * u;
  point.curvature_rate = sharpness;
  return point;
}

Path::Path(const Eigen::Vector2d& start, double heading) {
  end_.position = start;
  end_.heading = heading;
}

void Path::appendClothoid(double length, double curvature0, double sharpness) {
  if (!(length >= 0.0) || !std::isfinite(length)) {
    throw std::invalid_argument(fmt::format("Path piece length must be >= 0, got {}", length));
  }
  if (length == 0.0) return;
  PathPiece piece;
  piece.s_begin = length_;
  piece.length = length;
  piece.start = end_.position;
  piece.heading0 = end_.heading;
  piece.curvature0 = curvature0;
  piece.sharpness = sharpness;
  end_ = piece.at(length);
  length_ += length;
  pieces_.push_back(piece);
}

PathPoint Path::at(double s) const {
  if (pieces_.empty()) return end_;
  const auto after =
      std::upper_bound(pieces_.begin(), pieces_.end(), s,
                       [](double value, const PathPiece& piece) { return value < piece.s_begin; });
  const PathPiece& piece = after == pieces_.begin() ? pieces_.front() : *std::prev(after);
  return piece.at(s - piece.s_begin);
}

}  // namespace duloc::sim
