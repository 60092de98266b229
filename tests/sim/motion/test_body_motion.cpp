// The suspension and the road: steady pitch and roll equal their gains, a rail gives two impulses
// an axle delay apart, the pavement has the configured rms and correlation length, and the body
// motion is absent when it is off.
#include <gtest/gtest.h>

#include <cmath>

#include "duloc/sim/motion/body_motion.hpp"
#include "duloc/sim/motion/vehicle_trajectory.hpp"
#include "motion_test_scenes.hpp"

namespace duloc::sim {
namespace {

constexpr double kRate = 100.0;  // [Hz]

/// Heading +x, starting at x0 with speed v0, longitudinal acceleration a_long after t_step and
/// lateral acceleration a_lat (along +y) after t_step, for `duration` seconds.
TrajectoryChannels straightDrive(double x0, double v0, double a_long, double a_lat, double t_step,
                                 double duration) {
  TrajectoryChannels samples(static_cast<std::size_t>(std::lround(duration * kRate)) + 1);
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const double t = static_cast<double>(i) / kRate;
    const double tau = std::max(0.0, t - t_step);
    const double ax = t >= t_step ? a_long : 0.0;
    const double ay = t >= t_step ? a_lat : 0.0;
    samples[i][VehicleTrajectory::kX] = {x0 + v0 * t + 0.5 * a_long * tau * tau, v0 + a_long * tau,
                                         ax};
    samples[i][VehicleTrajectory::kY] = {0.5 * a_lat * tau * tau, a_lat * tau, ay};
  }
  return samples;
}

BodyMotionParams flatRoad() {
  BodyMotionParams params;
  params.enabled = true;
  PavementParams smooth;
  smooth.rms = 0.0;
  params.road = RoadSurface({}, smooth);
  return params;
}

TEST(BodyMotion, SteadyBrakingPitchAndCorneringRollEqualTheGains) {
  const BodyMotionParams params = flatRoad();
  const double a_long = -1.2;  // braking [m/s^2]
  const double a_lat = 0.8;    // towards the left [m/s^2]
  TrajectoryChannels samples = straightDrive(0.0, 6.0, a_long, a_lat, 1.0, 4.5);
  addBodyMotion(samples, kRate, 9.0, 2.5, params);
  const auto& last = samples.back();
  // Braking pitches the nose down (positive pitch about the body's y axis, z up).
  EXPECT_NEAR(last[VehicleTrajectory::kPitch].value, -params.suspension.pitch_gain * a_long,
              0.01 * params.suspension.pitch_gain * std::abs(a_long));
  // A left turn leans the body out of it: right side down, positive roll.
  EXPECT_NEAR(last[VehicleTrajectory::kRoll].value, params.suspension.roll_gain * a_lat,
              0.01 * params.suspension.roll_gain * a_lat);
  EXPECT_NEAR(last[VehicleTrajectory::kPitch].d1, 0.0, 1e-5);
  EXPECT_NEAR(last[VehicleTrajectory::kZ].value, 0.0, 1e-12);
  // Before the step the body is level.
  EXPECT_NEAR(samples[50][VehicleTrajectory::kPitch].value, 0.0, 1e-12);
}

TEST(BodyMotion, RailCrossingGivesFrontThenRearImpulseAtTheAxleDelay) {
  BodyMotionParams params = flatRoad();
  params.road = RoadSurface({RoadRail{{20.0, -50.0}, {20.0, 50.0}}}, params.road.pavement());
  const double speed = 4.0;       // [m/s]
  const double wheel_base = 9.0;  // [m]
  TrajectoryChannels samples = straightDrive(0.0, speed, 0.0, 0.0, 0.0, 10.0);
  addBodyMotion(samples, kRate, wheel_base, 2.5, params);
  // The vertical acceleration peaks when an axle is on the rail: body x = 20 -+ wheel_base / 2.
  const auto peak = [&](double from, double to) {
    double best = 0.0;
    double when = -1.0;
    for (std::size_t i = 0; i < samples.size(); ++i) {
      const double t = static_cast<double>(i) / kRate;
      const double a = std::abs(samples[i][VehicleTrajectory::kZ].d2);
      if (t >= from && t < to && a > best) {
        best = a;
        when = t;
      }
    }
    return std::make_pair(when, best);
  };
  const double front_t = (20.0 - 0.5 * wheel_base) / speed;
  const double rear_t = (20.0 + 0.5 * wheel_base) / speed;
  const auto [front_when, front_a] = peak(0.0, 0.5 * (front_t + rear_t));
  const auto [rear_when, rear_a] = peak(0.5 * (front_t + rear_t), 10.0);
  std::printf("rail at %.1f m/s: impulses at %.2f s and %.2f s (%.2f, %.2f m/s^2), delay %.2f s\n",
              speed, front_when, rear_when, front_a, rear_a, rear_when - front_when);
  EXPECT_NEAR(front_when, front_t, 0.1);
  EXPECT_NEAR(rear_when, rear_t, 0.1);
  EXPECT_NEAR(rear_when - front_when, wheel_base / speed, 0.05);
  EXPECT_GT(front_a, 0.5);
  EXPECT_NEAR(rear_a, front_a, 0.05 * front_a);
  // The front wheel lifts the nose (pitch < 0), the rear wheel the tail (pitch > 0).
  const auto pitchAt = [&](double t) {
    return samples[static_cast<std::size_t>(std::lround(t * kRate))][VehicleTrajectory::kPitch]
        .value;
  };
  EXPECT_LT(pitchAt(front_t + 0.05), 0.0);
  EXPECT_GT(pitchAt(rear_t + 0.05), 0.0);
  // Quiet before the first and long after the last crossing.
  EXPECT_LT(std::abs(samples[100][VehicleTrajectory::kZ].d2), 1e-9);
}

// Ensemble over seeds (each field is a finite sum of cosines): rms and correlation at one
// correlation length (1/e) along a line.
TEST(BodyMotion, PavementRmsAndCorrelationLengthMatch) {
  PavementParams params;
  params.rms = 0.005;
  params.correlation_length = 3.0;
  double sum_sq = 0.0;
  double sum_lag = 0.0;
  double sum_half = 0.0;
  std::size_t count = 0;
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    params.seed = seed;
    const RoadSurface road({}, params);
    for (double s = 0.0; s < 1000.0; s += 1.0) {
      const Eigen::Vector2d p(0.7 * s, 0.3 * s);
      const Eigen::Vector2d dir = Eigen::Vector2d(0.7, 0.3).normalized();
      const double h = road.height(p);
      sum_sq += h * h;
      sum_lag += h * road.height(p + params.correlation_length * dir);
      sum_half += h * road.height(p + 0.5 * params.correlation_length * dir);
      ++count;
    }
  }
  const double variance = sum_sq / static_cast<double>(count);
  const double rms = std::sqrt(variance);
  const double rho = sum_lag / static_cast<double>(count) / variance;
  const double rho_half = sum_half / static_cast<double>(count) / variance;
  std::printf("pavement: rms %.4f m, correlation %.3f at 1 L, %.3f at L/2\n", rms, rho, rho_half);
  EXPECT_NEAR(rms, params.rms, 0.03 * params.rms);
  EXPECT_NEAR(rho, std::exp(-1.0), 0.03);
  EXPECT_NEAR(rho_half, std::exp(-0.25), 0.03);
}

TEST(BodyMotion, GradientIsTheDerivativeOfTheHeight) {
  const RoadSurface road({RoadRail{{0.0, 5.0}, {100.0, 5.0}}}, PavementParams{});
  for (const Eigen::Vector2d& p :
       {Eigen::Vector2d(3.0, 4.9), Eigen::Vector2d(50.0, 5.2), Eigen::Vector2d(7.0, 11.0)}) {
    const double e = 1e-6;
    const Eigen::Vector2d numeric(
        (road.height(p + Eigen::Vector2d(e, 0)) - road.height(p - Eigen::Vector2d(e, 0))) / (2 * e),
        (road.height(p + Eigen::Vector2d(0, e)) - road.height(p - Eigen::Vector2d(0, e))) /
            (2 * e));
    EXPECT_LT((numeric - road.gradient(p)).norm(), 1e-6);
  }
}

TEST(BodyMotion, OffLeavesThePlannedTrajectoryAsItWas) {
  const LaneGraph graph = testing::gridGraph(4, 4, 60.0);
  const Terrain terrain = testing::portTerrain(3);
  RouteParams off;
  off.body_motion.enabled = false;
  off.body_motion.road = RoadSurface({RoadRail{{-10.0, 30.0}, {250.0, 30.0}}}, PavementParams{});
  const VehicleTrajectory a =
      planVehicleTrajectory(graph, terrain, VehicleRig{}, MotionLimits{}, 60.0, 5, 3);
  const VehicleTrajectory b =
      planVehicleTrajectory(graph, terrain, VehicleRig{}, MotionLimits{}, 60.0, 5, 3, off);
  RouteParams on = off;
  on.body_motion.enabled = true;
  const VehicleTrajectory c =
      planVehicleTrajectory(graph, terrain, VehicleRig{}, MotionLimits{}, 60.0, 5, 3, on);
  double max_on = 0.0;
  for (double t = 0.0; t <= 60.0; t += 0.05) {
    EXPECT_EQ(a.poseAt(t).matrix(), b.poseAt(t).matrix()) << t;
    max_on = std::max(max_on, (a.poseAt(t).matrix() - c.poseAt(t).matrix()).norm());
  }
  EXPECT_GT(max_on, 1e-3);  // and on, it moves the body
}

}  // namespace
}  // namespace duloc::sim
