// Building blocks of the motion: clothoid paths, rounded corners, quintic Hermite interpolation
// and z-y-x Euler kinematics, each against an independent computation.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "duloc/sim/motion/corner.hpp"
#include "duloc/sim/motion/euler_zyx.hpp"
#include "duloc/sim/motion/path.hpp"
#include "duloc/sim/motion/quintic_hermite.hpp"

namespace duloc::sim {
namespace {

// Reference clothoid integration by a fine midpoint rule.
Eigen::Vector2d integrateHeading(double heading0, double k0, double c, double length) {
  const int steps = 200000;
  const double du = length / steps;
  Eigen::Vector2d p = Eigen::Vector2d::Zero();
  for (int i = 0; i < steps; ++i) {
    const double u = (i + 0.5) * du;
    const double h = heading0 + k0 * u + 0.5 * c * u * u;
    p += du * Eigen::Vector2d(std::cos(h), std::sin(h));
  }
  return p;
}

TEST(Path, ClothoidMatchesFineIntegration) {
  Path path(Eigen::Vector2d(3.0, -2.0), 0.4);
  path.appendClothoid(17.0, 0.01, 0.004);
  const Eigen::Vector2d expected =
      Eigen::Vector2d(3.0, -2.0) + integrateHeading(0.4, 0.01, 0.004, 17.0);
  EXPECT_LT((path.end().position - expected).norm(), 1e-7);
  EXPECT_NEAR(path.end().heading, 0.4 + 0.01 * 17.0 + 0.5 * 0.004 * 17.0 * 17.0, 1e-12);
  EXPECT_NEAR(path.end().curvature, 0.01 + 0.004 * 17.0, 1e-12);
}

TEST(Path, ArcClosedFormAndContinuity) {
  Path path(Eigen::Vector2d::Zero(), 0.0);
  path.appendLine(10.0);
  path.appendArc(M_PI / 2.0 * 12.0, 1.0 / 12.0);  // quarter circle of radius 12 to the left
  path.appendLine(5.0);
  EXPECT_NEAR(path.length(), 15.0 + 6.0 * M_PI, 1e-12);
  EXPECT_LT((path.at(10.0 + 6.0 * M_PI).position - Eigen::Vector2d(22.0, 12.0)).norm(), 1e-9);
  EXPECT_LT((path.end().position - Eigen::Vector2d(22.0, 17.0)).norm(), 1e-9);
  for (const PathPiece& piece : path.pieces()) {
    const double s = piece.s_begin;
    EXPECT_LT((path.at(s - 1e-7).position - path.at(s + 1e-7).position).norm(), 1e-6);
    EXPECT_NEAR(path.at(s - 1e-7).heading, path.at(s + 1e-7).heading, 1e-6);
  }
}

TEST(Path, NegativeLengthThrows) {
  Path path;
  EXPECT_THROW(path.appendLine(-1.0), std::invalid_argument);
}

class CornerTest : public ::testing::TestWithParam<double> {};

TEST_P(CornerTest, TurnsExactlyAndRespectsCurvatureLimits) {
  const double turn = GetParam();
  const double radius = 12.0;
  const double rate = 0.01;
  const CornerShape corner = designCorner(turn, radius, rate);
  Path path(Eigen::Vector2d::Zero(), 0.0);
  appendCorner(path, corner);
  EXPECT_NEAR(path.end().heading, turn, 1e-9);
  EXPECT_NEAR(path.end().curvature, 0.0, 1e-12);
  double max_curvature = 0.0;
  double max_rate = 0.0;
  for (int i = 0; i <= 1000; ++i) {
    const PathPoint p = path.at(path.length() * i / 1000.0);
    max_curvature = std::max(max_curvature, std::abs(p.curvature));
    max_rate = std::max(max_rate, std::abs(p.curvature_rate));
  }
  EXPECT_LE(max_curvature, 1.0 / radius + 1e-12);
  EXPECT_LE(max_rate, rate + 1e-12);
  // The curve starts on the incoming line and ends on the outgoing line, tangent_length from the
  // node.
  const Eigen::Vector2d node(corner.tangent_length, 0.0);
  const Eigen::Vector2d expected_end =
      node + corner.tangent_length * Eigen::Vector2d(std::cos(turn), std::sin(turn));
  EXPECT_LT((path.end().position - expected_end).norm(), 1e-7);
  EXPECT_GT(corner.lane_offset, 0.0);
}

INSTANTIATE_TEST_SUITE_P(Turns, CornerTest,
                         ::testing::Values(0.05, -0.3, M_PI / 4.0, M_PI / 2.0, -M_PI / 2.0, 2.0));

TEST(Corner, RightAngleOffsetMatchesArcGeometry) {
  // Without transitions a quarter arc of radius R lies R (1 - sin 45 deg) from the lanes at its
  // middle; the transitions push it out by about their shift Ls^2 / (24 R).
  const double radius = 12.0;
  const CornerShape corner = designCorner(M_PI / 2.0, radius, 0.01);
  const double arc_only = radius * (1.0 - std::sin(M_PI / 4.0));
  const double shift = corner.clothoid_length * corner.clothoid_length / (24.0 * radius);
  EXPECT_NEAR(corner.lane_offset, arc_only + shift, 0.02);
  EXPECT_NEAR(corner.peak_curvature, 1.0 / radius, 1e-12);
  EXPECT_NEAR(corner.clothoid_length, (1.0 / radius) / 0.01, 1e-12);
}

TEST(Corner, StraightAndInvalid) {
  EXPECT_TRUE(designCorner(0.0, 12.0, 0.01).straight());
  EXPECT_EQ(designCorner(0.0, 12.0, 0.01).tangent_length, 0.0);
  EXPECT_THROW(designCorner(M_PI, 12.0, 0.01), std::invalid_argument);
  EXPECT_THROW(designCorner(1.0, 0.0, 0.01), std::invalid_argument);
}

TEST(QuinticHermite, ReproducesQuinticPolynomial) {
  // A quintic is determined by value, d1 and d2 at both ends, so interpolation must be exact.
  const double c[6] = {0.3, -1.2, 0.7, 2.0, -0.9, 0.25};
  const auto jet = [&](double t) {
    Jet j;
    for (int i = 5; i >= 0; --i) j.value = j.value * t + c[i];
    for (int i = 5; i >= 1; --i) j.d1 = j.d1 * t + i * c[i];
    for (int i = 5; i >= 2; --i) j.d2 = j.d2 * t + i * (i - 1) * c[i];
    return j;
  };
  const double t0 = 0.4;
  const double h = 0.7;
  for (double u = 0.0; u <= 1.0; u += 0.05) {
    const Jet expected = jet(t0 + u * h);
    const Jet got = quinticHermite(jet(t0), jet(t0 + h), h, u);
    EXPECT_NEAR(got.value, expected.value, 1e-12);
    EXPECT_NEAR(got.d1, expected.d1, 1e-11);
    EXPECT_NEAR(got.d2, expected.d2, 1e-10);
    EXPECT_NEAR(quinticHermiteValue(jet(t0), jet(t0 + h), h, u), expected.value, 1e-12);
  }
}

Eigen::Vector3d vee(const Eigen::Matrix3d& m) {
  return 0.5 * Eigen::Vector3d(m(2, 1) - m(1, 2), m(0, 2) - m(2, 0), m(1, 0) - m(0, 1));
}

TEST(EulerZyx, BodyRateAndAccelerationMatchNumericDerivatives) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    const double p[3] = {u(rng) * 3.0, u(rng) * 0.3, u(rng) * 0.3};  // yaw, pitch, roll at t = 0
    const double v[3] = {u(rng), u(rng) * 0.2, u(rng) * 0.2};
    const double a[3] = {u(rng), u(rng) * 0.2, u(rng) * 0.2};
    const auto angles = [&](double t) {
      return EulerZyx{p[0] + v[0] * t + 0.5 * a[0] * t * t, p[1] + v[1] * t + 0.5 * a[1] * t * t,
                      p[2] + v[2] * t + 0.5 * a[2] * t * t};
    };
    const auto rates = [&](double t) {
      return EulerZyx{v[0] + a[0] * t, v[1] + a[1] * t, v[2] + a[2] * t};
    };
    const double dt = 1e-5;
    const Eigen::Matrix3d R = rotationZyx(angles(0.0));
    const Eigen::Matrix3d R_dot = (rotationZyx(angles(dt)) - rotationZyx(angles(-dt))) / (2.0 * dt);
    const Eigen::Vector3d w_numeric = vee(R.transpose() * R_dot);
    EXPECT_LT((bodyRateZyx(angles(0.0), rates(0.0)) - w_numeric).norm(), 1e-8);
    const Eigen::Vector3d alpha_numeric =
        (bodyRateZyx(angles(dt), rates(dt)) - bodyRateZyx(angles(-dt), rates(-dt))) / (2.0 * dt);
    const EulerZyx accels{a[0], a[1], a[2]};
    EXPECT_LT((bodyAccelZyx(angles(0.0), rates(0.0), accels) - alpha_numeric).norm(), 1e-7);
  }
}

}  // namespace
}  // namespace duloc::sim
