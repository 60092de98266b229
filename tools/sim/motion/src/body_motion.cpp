// The suspension ODE integrated by RK4 along the planned (rigid) motion, whose Hermite
// interpolant gives the accelerations and the wheel positions between grid samples.
#include "duloc/sim/motion/body_motion.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

#include "duloc/sim/motion/vehicle_trajectory.hpp"

namespace duloc::sim {
namespace {

constexpr int kBody = 3;  // z, pitch, roll
using Vec = std::array<double, kBody>;

/// Spring inputs (accelerations and road) and damper inputs (road rates) at one time.
struct Inputs {
  Vec spring{};
  Vec damper{};
};

struct Excitation {
  const VehicleTrajectory& rigid;
  double wheel_base;
  double track;
  const BodyMotionParams& params;

  Inputs at(double t) const {
    const BodyState s = rigid.at(std::min(t, rigid.duration()));
    const Eigen::Matrix3d& R = s.T_map_body.linear();
    const double yaw = std::atan2(R(1, 0), R(0, 0));
    const Eigen::Vector2d forward(std::cos(yaw), std::sin(yaw));
    const Eigen::Vector2d left(-forward.y(), forward.x());
    const Eigen::Vector2d p = s.T_map_body.translation().head<2>();
    const Eigen::Vector2d v = s.v_map.head<2>();
    const double yaw_rate = s.w_body.z();
    const auto wheel = [&](double along, double across, double& rate) {
      const Eigen::Vector2d r = along * forward + across * left;
      const Eigen::Vector2d v_wheel = v + yaw_rate * Eigen::Vector2d(-r.y(), r.x());
      rate = params.road.gradient(p + r).dot(v_wheel);
      return params.road.height(p + r);
    };
    Inputs in;
    const SuspensionParams& sp = params.suspension;
    in.spring[1] = -sp.pitch_gain * s.a_map.head<2>().dot(forward);
    in.spring[2] = sp.roll_gain * s.a_map.head<2>().dot(left);
    if (wheel_base <= 0.0 || track <= 0.0) {
      const double h = wheel(0.0, 0.0, in.damper[0]);
      in.spring[0] += h;
      return in;
    }
    std::array<double, 4> h{};
    std::array<double, 4> dh{};
    const double a = 0.5 * wheel_base;
    const double b = 0.5 * track;
    h[0] = wheel(a, b, dh[0]);    // front left
    h[1] = wheel(a, -b, dh[1]);   // front right
    h[2] = wheel(-a, b, dh[2]);   // rear left
    h[3] = wheel(-a, -b, dh[3]);  // rear right
    const auto combine = [&](const std::array<double, 4>& x) {
      return Vec{0.25 * (x[0] + x[1] + x[2] + x[3]),
                 -(x[0] + x[1] - x[2] - x[3]) / (2.0 * wheel_base),
                 (x[0] + x[2] - x[1] - x[3]) / (2.0 * track)};
    };
    const Vec road = combine(h);
    in.damper = combine(dh);
    for (int c = 0; c < kBody; ++c) in.spring[c] += road[c];
    return in;
  }
};

struct State {
  Vec x{};
  Vec v{};
};

/// x'' of each channel for state and inputs.
Vec accel(const State& s, const Inputs& in, double wn, double zeta) {
  Vec a{};
  for (int c = 0; c < kBody; ++c) {
    a[c] = wn * wn * (in.spring[c] - s.x[c]) + 2.0 * zeta * wn * (in.damper[c] - s.v[c]);
  }
  return a;
}

State advance(const State& s, const Vec& dx, const Vec& dv, double h) {
  State out;
  for (int c = 0; c < kBody; ++c) {
    out.x[c] = s.x[c] + h * dx[c];
    out.v[c] = s.v[c] + h * dv[c];
  }
  return out;
}

/// One RK4 step of length h from t, inputs at t, t + h/2, t + h.
State rk4(const State& s, const Inputs& i0, const Inputs& ih, const Inputs& i1, double h, double wn,
          double zeta) {
  const Vec a1 = accel(s, i0, wn, zeta);
  const State s2 = advance(s, s.v, a1, 0.5 * h);
  const Vec a2 = accel(s2, ih, wn, zeta);
  const State s3 = advance(s, s2.v, a2, 0.5 * h);
  const Vec a3 = accel(s3, ih, wn, zeta);
  const State s4 = advance(s, s3.v, a3, h);
  const Vec a4 = accel(s4, i1, wn, zeta);
  State out;
  for (int c = 0; c < kBody; ++c) {
    out.x[c] = s.x[c] + h / 6.0 * (s.v[c] + 2.0 * s2.v[c] + 2.0 * s3.v[c] + s4.v[c]);
    out.v[c] = s.v[c] + h / 6.0 * (a1[c] + 2.0 * a2[c] + 2.0 * a3[c] + a4[c]);
  }
  return out;
}

}  // namespace

void validate(const SuspensionParams& p) {
  const auto fail = [](const char* field, double value) {
    throw std::invalid_argument(
        fmt::format("SuspensionParams: {} = {} is out of range", field, value));
  };
  if (!(p.pitch_gain >= 0.0)) fail("pitch_gain", p.pitch_gain);
  if (!(p.roll_gain >= 0.0)) fail("roll_gain", p.roll_gain);
  if (!(p.natural_frequency_hz > 0.0)) fail("natural_frequency_hz", p.natural_frequency_hz);
  if (!(p.damping_ratio > 0.0)) fail("damping_ratio", p.damping_ratio);
  if (p.substeps < 1) fail("substeps", p.substeps);
}

void addBodyMotion(TrajectoryChannels& samples, double rate_hz, double wheel_base, double track,
                   const BodyMotionParams& params) {
  if (!params.enabled || samples.size() < 2) return;
  validate(params.suspension);
  const double step = 1.0 / rate_hz;
  const VehicleTrajectory rigid(samples, rate_hz, static_cast<double>(samples.size() - 1) * step);
  const Excitation excitation{rigid, wheel_base, track, params};
  const double wn = 2.0 * M_PI * params.suspension.natural_frequency_hz;
  const double zeta = params.suspension.damping_ratio;
  const int n = params.suspension.substeps;
  const double h = step / n;
  State state;
  Inputs in = excitation.at(0.0);
  state.x = in.spring;  // at rest in equilibrium
  constexpr std::array<int, kBody> kChannel = {VehicleTrajectory::kZ, VehicleTrajectory::kPitch,
                                               VehicleTrajectory::kRoll};
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const Vec a = accel(state, in, wn, zeta);
    for (int c = 0; c < kBody; ++c) {
      Jet& jet = samples[i][static_cast<std::size_t>(kChannel[static_cast<std::size_t>(c)])];
      jet.value += state.x[c];
      jet.d1 += state.v[c];
      jet.d2 += a[c];
    }
    if (i + 1 == samples.size()) break;
    const double t0 = static_cast<double>(i) * step;
    for (int k = 0; k < n; ++k) {
      const Inputs mid = excitation.at(t0 + (k + 0.5) * h);
      const Inputs end = excitation.at(t0 + (k + 1) * h);
      state = rk4(state, in, mid, end, h, wn, zeta);
      in = end;
    }
  }
}

}  // namespace duloc::sim
