// Evaluation of the sampled vehicle motion: cell lookup and quintic Hermite per channel.
#include "duloc/sim/motion/vehicle_trajectory.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "duloc/sim/motion/euler_zyx.hpp"

namespace duloc::sim {

VehicleTrajectory::VehicleTrajectory(std::vector<Sample> samples, double rate_hz, double duration_s)
    : samples_(std::move(samples)), rate_hz_(rate_hz), step_(1.0 / rate_hz), duration_(duration_s) {
  if (!(rate_hz > 0.0) || samples_.size() < 2 || !(duration_s >= 0.0)) {
    throw std::invalid_argument(
        fmt::format("VehicleTrajectory needs >= 2 samples, rate > 0 and duration >= 0; got {} "
                    "samples, {} Hz, {} s",
                    samples_.size(), rate_hz, duration_s));
  }
  const double covered = static_cast<double>(samples_.size() - 1) * step_;
  if (covered < duration_s - 1e-9) {
    throw std::invalid_argument(fmt::format(
        "VehicleTrajectory samples cover {} s, less than the duration {} s", covered, duration_s));
  }
}

void VehicleTrajectory::setRouteInfo(std::vector<int> nodes, std::vector<TimedStop> stops,
                                     double length) {
  route_nodes_ = std::move(nodes);
  stops_ = std::move(stops);
  route_length_ = length;
}

std::size_t VehicleTrajectory::cell(double t_s, double& u) const {
  if (!(t_s >= -1e-9 && t_s <= duration_ + 1e-9)) {
    throw std::out_of_range(
        fmt::format("VehicleTrajectory: t = {} s is outside [0, {}] s", t_s, duration_));
  }
  const double x = std::max(0.0, t_s) * rate_hz_;
  const std::size_t k = std::min(static_cast<std::size_t>(x), samples_.size() - 2);
  u = x - static_cast<double>(k);
  return k;
}

BodyState VehicleTrajectory::at(double t_s) const {
  double u = 0.0;
  const std::size_t k = cell(t_s, u);
  std::array<Jet, kChannels> jets;
  for (std::size_t c = 0; c < kChannels; ++c) {
    jets[c] = quinticHermite(samples_[k][c], samples_[k + 1][c], step_, u);
  }
  const EulerZyx angles{jets[kYaw].value, jets[kPitch].value, jets[kRoll].value};
  const EulerZyx rates{jets[kYaw].d1, jets[kPitch].d1, jets[kRoll].d1};
  const EulerZyx accels{jets[kYaw].d2, jets[kPitch].d2, jets[kRoll].d2};
  BodyState state;
  state.T_map_body.linear() = rotationZyx(angles);
  state.T_map_body.translation() = Eigen::Vector3d(jets[kX].value, jets[kY].value, jets[kZ].value);
  state.v_map = Eigen::Vector3d(jets[kX].d1, jets[kY].d1, jets[kZ].d1);
  state.a_map = Eigen::Vector3d(jets[kX].d2, jets[kY].d2, jets[kZ].d2);
  state.w_body = bodyRateZyx(angles, rates);
  state.alpha_body = bodyAccelZyx(angles, rates, accels);
  return state;
}

Eigen::Isometry3d VehicleTrajectory::poseAt(double t_s) const {
  double u = 0.0;
  const std::size_t k = cell(t_s, u);
  std::array<double, kChannels> values;
  for (std::size_t c = 0; c < kChannels; ++c) {
    values[c] = quinticHermiteValue(samples_[k][c], samples_[k + 1][c], step_, u);
  }
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = rotationZyx({values[kYaw], values[kPitch], values[kRoll]});
  T.translation() = Eigen::Vector3d(values[kX], values[kY], values[kZ]);
  return T;
}

}  // namespace duloc::sim
