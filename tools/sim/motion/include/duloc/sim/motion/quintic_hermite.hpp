// Quintic Hermite interpolation of one scalar channel between two samples of value, first and
// second derivative: C2 across samples, and the derivatives it returns are exactly those of the
// interpolant, so quantities derived from them (IMU, pose) agree with each other.
#pragma once

namespace duloc::sim {

/// Value and first two time derivatives of a channel.
struct Jet {
  double value = 0.0;
  double d1 = 0.0;
  double d2 = 0.0;
};

/// Interpolates at fraction u in [0, 1] of a step of length h between samples a and b.
inline Jet quinticHermite(const Jet& a, const Jet& b, double h, double u) {
  const double dp = b.value - a.value;
  const double v0 = a.d1 * h;
  const double v1 = b.d1 * h;
  const double a0 = a.d2 * h * h;
  const double a1 = b.d2 * h * h;
  const double c2 = 0.5 * a0;
  const double c3 = 10.0 * dp - 6.0 * v0 - 4.0 * v1 - 1.5 * a0 + 0.5 * a1;
  const double c4 = -15.0 * dp + 8.0 * v0 + 7.0 * v1 + 1.5 * a0 - a1;
  const double c5 = 6.0 * dp - 3.0 * (v0 + v1) - 0.5 * (a0 - a1);
  Jet out;
  out.value = a.value + u * (v0 + u * (c2 + u * (c3 + u * (c4 + u * c5))));
  out.d1 = (v0 + u * (2.0 * c2 + u * (3.0 * c3 + u * (4.0 * c4 + u * 5.0 * c5)))) / h;
  out.d2 = (2.0 * c2 + u * (6.0 * c3 + u * (12.0 * c4 + u * 20.0 * c5))) / (h * h);
  return out;
}

/// Value only, for pose-only queries.
inline double quinticHermiteValue(const Jet& a, const Jet& b, double h, double u) {
  const double dp = b.value - a.value;
  const double v0 = a.d1 * h;
  const double v1 = b.d1 * h;
  const double a0 = a.d2 * h * h;
  const double a1 = b.d2 * h * h;
  const double c3 = 10.0 * dp - 6.0 * v0 - 4.0 * v1 - 1.5 * a0 + 0.5 * a1;
  const double c4 = -15.0 * dp + 8.0 * v0 + 7.0 * v1 + 1.5 * a0 - a1;
  const double c5 = 6.0 * dp - 3.0 * (v0 + v1) - 0.5 * (a0 - a1);
  return a.value + u * (v0 + u * (0.5 * a0 + u * (c3 + u * (c4 + u * c5))));
}

}  // namespace duloc::sim
