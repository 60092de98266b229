// Planning a vehicle's drive: route, speed profile and ground contact, sampled into the grid of
// a VehicleTrajectory. x, y and yaw derivatives are analytic (path and speed profile); those of
// z, pitch and roll come from central differences of the ground contact along the drive.
#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "duloc/sim/motion/speed_profile.hpp"
#include "duloc/sim/motion/terrain_contact.hpp"
#include "duloc/sim/motion/vehicle_trajectory.hpp"

namespace duloc::sim {
namespace {

constexpr double kDiffStep = 2e-3;    // [s] central differences of the ground channels
constexpr double kRouteSlack = 50.0;  // [m] of route beyond what the duration can use

struct Drive {
  const Path& path;
  const SpeedProfile& profile;
  const Terrain& terrain;
  const TerrainContact& contact;

  GroundPose ground(double t) const {
    const PathPoint p = path.at(profile.at(t).s);
    return groundPose(terrain, contact, p.position, p.heading);
  }

  VehicleTrajectory::Sample sample(double t) const {
    const SpeedProfile::State st = profile.at(t);
    const PathPoint p = path.at(st.s);
    const double c = std::cos(p.heading);
    const double s = std::sin(p.heading);
    const double v2 = st.v * st.v;
    VehicleTrajectory::Sample out;
    out[VehicleTrajectory::kX] = {p.position.x(), c * st.v, c * st.a - s * p.curvature * v2};
    out[VehicleTrajectory::kY] = {p.position.y(), s * st.v, s * st.a + c * p.curvature * v2};
    out[VehicleTrajectory::kYaw] = {p.heading, p.curvature * st.v,
                                    p.curvature_rate * v2 + p.curvature * st.a};
    const GroundPose before = ground(t - kDiffStep);
    const GroundPose here = groundPose(terrain, contact, p.position, p.heading);
    const GroundPose after = ground(t + kDiffStep);
    const auto jet = [](double b, double h, double a) {
      return Jet{h, (a - b) / (2.0 * kDiffStep), (a - 2.0 * h + b) / (kDiffStep * kDiffStep)};
    };
    out[VehicleTrajectory::kZ] = jet(before.z, here.z, after.z);
    out[VehicleTrajectory::kPitch] =
        jet(before.angles.pitch, here.angles.pitch, after.angles.pitch);
    out[VehicleTrajectory::kRoll] = jet(before.angles.roll, here.angles.roll, after.angles.roll);
    return out;
  }
};

// Rests shrunk by one grid step at each end: the grid cell where the vehicle comes to rest
// interpolates between a moving and a resting sample.
std::vector<TimedStop> timedStops(const SpeedProfile& profile, const Route& route, double duration,
                                  double step) {
  std::vector<TimedStop> stops;
  for (SpeedProfile::Rest rest : profile.rests()) {
    rest.begin_s += step;
    rest.end_s -= step;
    if (rest.end_s <= rest.begin_s) continue;
    if (rest.begin_s > duration) break;
    int node = -1;
    double best = 1e300;
    for (const RouteStop& stop : route.stops) {
      if (std::abs(stop.s - rest.s) < best) {
        best = std::abs(stop.s - rest.s);
        node = stop.node;
      }
    }
    stops.push_back({rest.begin_s, std::min(rest.end_s, duration), node});
  }
  return stops;
}

}  // namespace

VehicleTrajectory planBodyTrajectory(const LaneGraph& graph, const Terrain& terrain,
                                     const VehicleBody& body, const MotionLimits& limits,
                                     double duration_s, std::uint64_t seed, int start_node,
                                     const RouteParams& params, const Logger& logger) {
  validate(limits);
  validate(params);
  if (!(duration_s > 0.0) || !std::isfinite(duration_s)) {
    throw std::invalid_argument(
        fmt::format("planVehicleTrajectory: duration_s must be > 0, got {}", duration_s));
  }
  // The drive cannot cover more than max_speed * duration, so this route outlasts the duration.
  const Route route = planRoute(graph, limits, params, limits.max_speed * duration_s + kRouteSlack,
                                seed, start_node, logger);
  const SpeedProfile profile(route.path, route.stops, limits, params.initial_rest_s);
  const TerrainContact contact{params.footprint_length_ratio * body.length,
                               params.footprint_width_ratio * body.width, body.lidar_height};
  const Drive drive{route.path, profile, terrain, contact};
  const auto count =
      static_cast<std::size_t>(std::ceil(duration_s * params.grid_rate_hz - 1e-9)) + 1;
  std::vector<VehicleTrajectory::Sample> samples(count);
  for (std::size_t i = 0; i < count; ++i) {
    samples[i] = drive.sample(static_cast<double>(i) / params.grid_rate_hz);
  }
  addBodyMotion(samples, params.grid_rate_hz, contact.wheel_base, contact.track,
                params.body_motion);
  VehicleTrajectory trajectory(std::move(samples), params.grid_rate_hz, duration_s);
  trajectory.setRouteInfo(route.nodes,
                          timedStops(profile, route, duration_s, 1.0 / params.grid_rate_hz),
                          route.path.length());
  logger.debug("planned {:.0f} s from node {}: {} nodes, {:.0f} m of route, {} stops", duration_s,
               start_node, route.nodes.size(), route.path.length(), trajectory.stops().size());
  return trajectory;
}

VehicleTrajectory planVehicleTrajectory(const LaneGraph& graph, const Terrain& terrain,
                                        const VehicleRig& rig, const MotionLimits& limits,
                                        double duration_s, std::uint64_t seed, int start_node,
                                        const RouteParams& params, const Logger& logger) {
  return planBodyTrajectory(graph, terrain, rig.body, limits, duration_s, seed, start_node, params,
                            logger);
}

}  // namespace duloc::sim
