// The body's motion on its suspension: pitch under braking and acceleration, roll in corners, and
// the heave, pitch and roll the road (rails, rough pavement) puts in through the wheels. Added to
// the rigid ground contact of a planned trajectory, so truth, IMU and LiDAR all carry it.
//
// Model (one second-order spring-damper per channel c in {z, pitch, roll}):
//   x_c'' = wn^2 (u_c + r_c - x_c) + 2 zeta wn (r_c' - x_c')
// with u_pitch = -pitch_gain * a_long (nose down when braking), u_roll = roll_gain * a_lat (body
// leans out of the turn), u_z = 0, and r_c the road height under the four wheels: r_z their mean,
// r_pitch = -(front - rear) / wheel_base, r_roll = (left - right) / track. The road enters through
// spring and damper (a rigid wheel on a quarter-car), the accelerations through the spring only,
// so a steady acceleration a gives exactly pitch_gain * a.
#pragma once

#include <array>
#include <cmath>
#include <vector>

#include "duloc/common/angles.hpp"
#include "duloc/sim/motion/quintic_hermite.hpp"
#include "duloc/sim/motion/road_surface.hpp"

namespace duloc::sim {

/// A heavy port vehicle (loaded IGV, ~60-90 t on air or hydro-pneumatic suspension).
struct SuspensionParams {
  double pitch_gain = degToRad(0.4);  ///< steady pitch per longitudinal acceleration [rad/(m/s^2)]
  double roll_gain = degToRad(0.5);   ///< steady roll per lateral acceleration [rad/(m/s^2)]
  double natural_frequency_hz = 1.8;  ///< body mode (heave, pitch, roll alike) [Hz]
  double damping_ratio = 0.35;        ///< [-]
  int substeps = 4;                   ///< RK4 steps per trajectory grid step
};

struct BodyMotionParams {
  bool enabled = false;  ///< false: the rigid ground contact only (the ideal world)
  SuspensionParams suspension;
  RoadSurface road;  ///< rails and pavement the wheels roll over
};

/// Throws std::invalid_argument naming the first field out of range.
void validate(const SuspensionParams& params);

/// Grid samples of a trajectory (channel order of VehicleTrajectory::Sample, 6 jets each).
using TrajectoryChannels = std::vector<std::array<Jet, 6>>;

/// Adds the suspension's z, pitch and roll (value, rate and acceleration) to `samples`, taken at
/// t = i / rate_hz, for wheels at +-wheel_base / 2 along and +-track / 2 across the body origin
/// (0: road at the centre). Starts at rest in equilibrium.
void addBodyMotion(TrajectoryChannels& samples, double rate_hz, double wheel_base, double track,
                   const BodyMotionParams& params);

}  // namespace duloc::sim
