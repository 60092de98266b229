// RTK-INS pose error: datum + structure scale * first-order Gauss-Markov, with fix losses.
#include "duloc/sim/motion/rtk_ins_model.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

namespace duloc::sim {
namespace {

void require(bool ok, const char* field, double value, const char* rule) {
  if (!ok || !std::isfinite(value)) {
    throw std::invalid_argument(std::string("RtkInsParams.") + field + " must be " + rule +
                                ", got " + std::to_string(value));
  }
}

}  // namespace

/// Six first-order Gauss-Markov axes (dx dy dz, dtheta x y z), started in steady state; the
/// datum and the outage clock draw from the same seeded stream.
class RtkIns::Process {
 public:
  Process(const RtkInsParams& p) : random_(p.seed) {
    const double h = p.horizontal_sigma_m;
    const double a = p.attitude_sigma_rad;
    sigma_ = {h, h, p.vertical_sigma_m, a, a, a};
    datum_ = {p.datum_horizontal_sigma_m * normal_(random_),
              p.datum_horizontal_sigma_m * normal_(random_),
              p.datum_vertical_sigma_m * normal_(random_)};
    for (std::size_t i = 0; i < 6; ++i) state_[i] = sigma_[i] * normal_(random_);
  }

  void advance(double dt_s, double tau_s) {  // x_k+1 = a x_k + sqrt(1 - a^2) sigma w
    const double a = std::exp(-dt_s / tau_s);
    const double b = std::sqrt(1.0 - a * a);
    for (std::size_t i = 0; i < 6; ++i)
      state_[i] = a * state_[i] + b * sigma_[i] * normal_(random_);
  }

  Eigen::Vector3d position() const { return {state_[0], state_[1], state_[2]}; }
  Eigen::Vector3d angle() const { return {state_[3], state_[4], state_[5]}; }
  const Eigen::Vector3d& datum() const { return datum_; }
  double uniform() { return uniform_(random_); }

  bool started = false;
  StampNs previous = 0;
  StampNs outage_end = 0;

 private:
  std::mt19937_64 random_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  std::uniform_real_distribution<double> uniform_{0.0, 1.0};
  std::array<double, 6> sigma_{};
  std::array<double, 6> state_{};
  Eigen::Vector3d datum_ = Eigen::Vector3d::Zero();
};

void RtkInsParams::validate() const {
  require(horizontal_sigma_m >= 0.0, "horizontal_sigma_m", horizontal_sigma_m, ">= 0");
  require(vertical_sigma_m >= 0.0, "vertical_sigma_m", vertical_sigma_m, ">= 0");
  require(attitude_sigma_rad >= 0.0, "attitude_sigma_rad", attitude_sigma_rad, ">= 0");
  require(correlation_time_s > 0.0, "correlation_time_s", correlation_time_s, "> 0");
  require(structure_range_m > 0.0, "structure_range_m", structure_range_m, "> 0");
  require(structure_factor >= 1.0, "structure_factor", structure_factor, ">= 1");
  require(datum_horizontal_sigma_m >= 0.0, "datum_horizontal_sigma_m", datum_horizontal_sigma_m,
          ">= 0");
  require(datum_vertical_sigma_m >= 0.0, "datum_vertical_sigma_m", datum_vertical_sigma_m, ">= 0");
  require(outage_rate_hz >= 0.0, "outage_rate_hz", outage_rate_hz, ">= 0");
  require(outage_min_s > 0.0, "outage_min_s", outage_min_s, "> 0");
  require(outage_max_s >= outage_min_s, "outage_max_s", outage_max_s, ">= outage_min_s");
}

RtkInsParams rtkReferenceParams(std::uint64_t seed) {
  RtkInsParams params;
  params.outage_rate_hz = 0.02;  // one fix loss per ~50 s next to stacks and cranes
  params.seed = seed;
  return params;
}

RtkIns::RtkIns(const RtkInsParams& params) : params_(params) {
  params_.validate();
  process_ = std::make_unique<Process>(params_);
}

RtkIns::~RtkIns() = default;

double RtkIns::structureScale(double structure_distance_m) const {
  const double closeness =
      std::clamp(1.0 - structure_distance_m / params_.structure_range_m, 0.0, 1.0);
  return 1.0 + (params_.structure_factor - 1.0) * closeness;
}

StampedPose RtkIns::measure(const StampedPose& T_map_imu_true, double structure_distance_m) {
  Process& p = *process_;
  const double dt_s = p.started ? toSeconds(T_map_imu_true.stamp - p.previous) : 0.0;
  p.advance(dt_s, params_.correlation_time_s);
  p.started = true;
  p.previous = T_map_imu_true.stamp;
  const bool near = structure_distance_m < params_.structure_range_m;
  // Both draws every step, wherever the vehicle is: the error sequence of a seed then does not
  // depend on the route's proximity to structures (only its scale does).
  const double outage_draw = p.uniform();
  const double length_s =
      params_.outage_min_s + (params_.outage_max_s - params_.outage_min_s) * p.uniform();
  if (T_map_imu_true.stamp >= p.outage_end && near && outage_draw < params_.outage_rate_hz * dt_s) {
    p.outage_end = T_map_imu_true.stamp + fromSeconds(length_s);
  }
  fix_ = T_map_imu_true.stamp >= p.outage_end;
  StampedPose out = T_map_imu_true;
  out.position += p.datum() + structureScale(structure_distance_m) * p.position();
  out.orientation = (attitudeError(p.angle()) * T_map_imu_true.orientation).normalized();
  return out;
}

std::array<double, 6> RtkIns::reportedSigma() const {
  const double h = params_.horizontal_sigma_m;
  const double a = params_.attitude_sigma_rad;
  return {h, h, params_.vertical_sigma_m, a, a, a};
}

Eigen::Vector3d RtkIns::datumOffset() const { return process_->datum(); }

}  // namespace duloc::sim
